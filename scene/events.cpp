#include "scene/events.h"

namespace opensim::scene {
namespace {

// The particles an event acts on: `particles` of `set` (none listed: all of it); every
// particle when the set is "" and `all` is allowed.
std::vector<int> chosen(Reader& r, Build& b, bool all) {
  const auto picks = r.integers("particles");
  std::vector<int> out;
  if (all && r.text("set").empty()) {
    for (int i = 0; i < b.sim.particles().size(); ++i) out.push_back(i);
    return out;
  }
  const SetRange* set = b.set(r, "set");
  if (!set) return out;
  if (picks.empty())
    for (int i = 0; i < set->count; ++i) out.push_back(set->first + i);
  for (int i : picks) {
    if (i < 0 || i >= set->count) {
      r.error("particles", "particle " + std::to_string(i) + " is not in the set (0.." +
                               std::to_string(set->count - 1) + ")");
      return {};
    }
    out.push_back(set->first + i);
  }
  return out;
}

void add(Reader& r, Build& b, std::function<void(sim::ParticleSystem&)> fire) {
  if (b.events) b.events->push_back({r.number("time"), std::move(fire)});
}

// Every free particle within `radius` of `centre` gains `speed` away from it, falling
// linearly to nothing at `radius` (a particle exactly at the centre has no way out).
void explosion(Reader& r, Build& b) {
  const Eigen::Vector3d centre = r.vec3("centre");
  const double radius = r.number("radius"), speed = r.number("speed");
  add(r, b, [particles = chosen(r, b, true), centre, radius, speed](sim::ParticleSystem& ps) {
    for (int i : particles) {
      const Eigen::Vector3d away = ps.position(i) - centre;
      const double d = away.norm();
      if (ps.isBlocked(i) || d == 0 || d >= radius) continue;
      ps.setVelocity(i, ps.velocity(i) + speed * (1 - d / radius) * away / d);
    }
  });
}

void impulse(Reader& r, Build& b) {
  const Eigen::Vector3d dv = r.vec3("velocity");
  add(r, b, [particles = chosen(r, b, false), dv](sim::ParticleSystem& ps) {
    for (int i : particles)
      if (!ps.isBlocked(i)) ps.setVelocity(i, ps.velocity(i) + dv);
  });
}

void hold(Reader& r, Build& b) {
  add(r, b, [particles = chosen(r, b, false)](sim::ParticleSystem& ps) {
    for (int i : particles) ps.block(i);
  });
}

void release(Reader& r, Build& b) {
  add(r, b, [particles = chosen(r, b, false)](sim::ParticleSystem& ps) {
    for (int i : particles) ps.unblock(i);
  });
}

KeySpec setKey(const std::string& help) {
  return keyOf("set", Type::String, kRequired, help);
}
KeySpec particlesKey() {
  return keyOf("particles", Type::Integers, "[]", "indices in the set (none: all of it)");
}

}  // namespace

const Keys& eventKeys() {
  static const Keys keys{number("time", kRequired, 0, kInf, "s",
                                "when it happens (the first solver step that ends there)")};
  return keys;
}

const std::vector<KindEntry>& eventKinds() {
  static const std::vector<KindEntry> kinds{
      {{"explosion",
        "free particles near `centre` gain speed away from it, linearly less to 0 at `radius`",
        {keyOf("centre", Type::Vec3, "[0, 0, 0]", "where it bursts"),
         number("radius", "1e300", 0, kInf, "length", "how far it reaches"),
         number("speed", kRequired, 0, kInf, "length/s", "speed gained at the centre"),
         keyOf("set", Type::String, "", "only this set's particles (\"\": every particle)"),
         particlesKey()}},
       explosion},
      {{"impulse",
        "particles of a set gain a velocity (a kick)",
        {setKey("the set kicked"), particlesKey(),
         keyOf("velocity", Type::Vec3, kRequired, "velocity added")}},
       impulse},
      {{"hold",
        "particles are pinned where they are (blocked)",
        {setKey("the set"), particlesKey()}},
       hold},
      {{"release", "held particles move again (unblocked)", {setKey("the set"), particlesKey()}},
       release},
  };
  return kinds;
}

}  // namespace opensim::scene
