// A scene's own state in checkpoints (demos/checkpoint.h), after the particle system that
// ParticleDemo writes: each emitter (its random stream, pool, birth records, births owed),
// each event (its next time, whether it is done, when it last happened, its random stream)
// and the frames the trails draw. A restored scene steps and draws as the saved one would.
#include <string>

#include "demos/checkpoint.h"
#include "demos/scene_demo.h"

namespace opensim::demos {
namespace {

void writeRandom(StateWriter& out, const sim::Random::State& s) {
  for (std::uint64_t word : s) out.u64(word);
}

sim::Random::State readRandom(StateReader& in) {
  sim::Random::State s;
  for (auto& word : s) word = in.u64();
  return s;
}

void writePoints(StateWriter& out, const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> flat;
  for (const auto& p : points) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  out.vector(flat);
}

std::vector<Eigen::Vector3d> readPoints(StateReader& in, size_t n, const char* field) {
  const auto flat = in.doubles(3 * n, field);
  std::vector<Eigen::Vector3d> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

void writeEmitter(StateWriter& out, const sim::EmitterState& s) {
  writeRandom(out, s.random);
  out.text(std::string(s.alive.begin(), s.alive.end()));
  out.vector(s.life);
  out.vector(s.bornAt);
  writePoints(out, s.bornPosition);
  writePoints(out, s.bornVelocity);
  out.vector(std::vector<double>(s.free.begin(), s.free.end()));
  out.f64(s.owed);
  out.boolean(s.burstDone);
  out.u64(std::uint64_t(s.born));
}

sim::EmitterState readEmitter(StateReader& in, size_t pool) {
  sim::EmitterState s;
  s.random = readRandom(in);
  const std::string alive = in.text();
  if (alive.size() != pool) in.fail("an emitter of " + std::to_string(alive.size()) + " slots");
  s.alive.assign(alive.begin(), alive.end());
  s.life = in.doubles(pool, "emitter lifetimes");
  s.bornAt = in.doubles(pool, "emitter birth times");
  s.bornPosition = readPoints(in, pool, "emitter birth positions");
  s.bornVelocity = readPoints(in, pool, "emitter birth velocities");
  for (double k : in.doubles()) {
    if (k < 0 || k >= double(pool)) in.fail("an emitter's free slot " + std::to_string(k));
    s.free.push_back(int(k));
  }
  s.owed = in.f64();
  s.burstDone = in.boolean();
  s.born = static_cast<long long>(in.u64());
  return s;
}

}  // namespace

void SceneDemo::saveExtra(StateWriter& out) const {
  out.u64(scene_.emitters.size());
  for (const auto& e : scene_.emitters) writeEmitter(out, e->state());
  out.u64(scene_.events.size());
  for (const auto& e : scene_.events) {
    out.f64(e.time);
    out.boolean(e.done);
    out.f64(e.last);
    out.boolean(e.random != nullptr);
    if (e.random) writeRandom(out, e.random->state());
  }
  out.u64(history_.size());
  for (const auto& frame : history_) out.matrix(frame.cast<double>());  // floats: exact
  for (const auto& merge : scene_.merges) out.vector(merge->times);
}

void SceneDemo::restoreExtra(StateReader& in) {
  if (in.u64() != scene_.emitters.size()) in.fail("another number of emitters");
  for (const auto& e : scene_.emitters) e->setState(readEmitter(in, size_t(e->capacity())));
  if (in.u64() != scene_.events.size()) in.fail("another number of events");
  for (auto& e : scene_.events) {
    e.time = in.f64();
    e.done = in.boolean();
    e.last = in.f64();
    if (in.boolean() != (e.random != nullptr)) in.fail("an event's random stream");
    if (e.random) e.random->setState(readRandom(in));
  }
  const std::uint64_t frames = in.u64();
  if (frames > historyFrames_) in.fail(std::to_string(frames) + " trail frames");
  history_.clear();
  for (std::uint64_t f = 0; f < frames; ++f) {
    Eigen::Matrix3Xd frame = sim_.particles().positions();
    in.matrix(frame, "trail frame");
    history_.push_back(frame.cast<float>());
  }
  for (const auto& merge : scene_.merges)
    merge->times = in.doubles(merge->times.size(), "merge times");
}

}  // namespace opensim::demos
