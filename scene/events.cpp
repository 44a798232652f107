#include "scene/events.h"

#include <array>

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

TimedEvent& add(Reader& r, Build& b, std::function<void(sim::ParticleSystem&)> fire) {
  static TimedEvent unused;  // a check without a scene to add to
  TimedEvent e;
  e.time = r.number("time");
  e.every = r.number("every");
  e.kind = r.table()["kind"].value_or(std::string());  // read (and checked) by the caller
  e.fire = std::move(fire);
  if (!b.events) return unused = std::move(e);
  return b.events->emplace_back(std::move(e));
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

// explode(ps, amplitude) (thesis 5.2.3): every chosen free particle to `centre`, with a
// velocity drawn uniform in the box [velocity_min, velocity_max] from the event's own stream.
void scatter(Reader& r, Build& b) {
  const Eigen::Vector3d centre = r.vec3("centre"), lo = r.vec3("velocity_min"),
                        hi = r.vec3("velocity_max");
  if ((hi - lo).minCoeff() < 0) r.error("velocity_max", "below velocity_min in some component");
  auto random = std::make_shared<sim::Random>(std::uint64_t(r.integer("seed")));
  auto fire = [particles = chosen(r, b, true), centre, lo, hi, random](sim::ParticleSystem& ps) {
    for (int i : particles) {
      if (ps.isBlocked(i)) continue;
      ps.setPosition(i, centre);
      ps.setVelocity(i, random->inBox(lo, hi));
    }
  };
  TimedEvent& e = add(r, b, std::move(fire));
  e.random = random;
  e.velocityMax = hi;
}

// ps.getParticle(135)->getPosition().setValueAt(SIM_Y, 30) (thesis 5.2.1): the chosen
// particles' coordinates that are given (x, y, z) take those values. A pinned particle is
// refused: it would stay where it is put, away from its springs' rest.
void place(Reader& r, Build& b) {
  std::array<double, 3> to{};
  std::array<bool, 3> given{};
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if ((given[size_t(a)] = r.has(axes[a]))) to[size_t(a)] = r.number(axes[a]);
  const auto particles = chosen(r, b, false);
  const auto& ps = b.sim.particles();
  for (int i : particles) {
    if (!ps.isBlocked(i)) continue;
    const auto named = b.sets.find(r.table()["set"].value_or(std::string()));
    const int first = named == b.sets.end() ? 0 : named->second.first;
    r.error("particles", "particle " + std::to_string(i - first) +
                             " is pinned (blocked, or on the set's pinned border); choose one "
                             "that moves");
    return;
  }
  add(r, b, [particles, to, given](sim::ParticleSystem& p) {
    for (int i : particles) {
      Eigen::Vector3d x = p.position(i);
      for (int a = 0; a < 3; ++a)
        if (given[size_t(a)]) x[a] = to[size_t(a)];
      p.setPosition(i, x);
    }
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
  static const Keys keys{
      number("time", kRequired, 0, kInf, "s",
             "when it happens (the first solver step that ends there)"),
      number("every", "0", 0, kInf, "s", "then again every this many seconds (0: once)"),
  };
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
      {{"scatter",
        "free particles are put at `centre`, each with a random velocity uniform in "
        "[velocity_min, velocity_max] (the thesis's explode, 5.2.3; a fresh draw each time)",
        {keyOf("centre", Type::Vec3, "[0, 0, 0]", "where they are put"),
         keyOf("velocity_min", Type::Vec3, kRequired, "lowest velocity"),
         keyOf("velocity_max", Type::Vec3, kRequired, "highest velocity"),
         integer("seed", "1", 0, 2147483647, "random seed (same seed, same velocities)"),
         keyOf("set", Type::String, "", "only this set's particles (\"\": every particle)"),
         particlesKey()}},
       scatter},
      {{"place",
        "particles of a set are moved: the coordinates given (x, y, z) replace theirs; pinned "
        "particles are refused",
        {setKey("the set"), particlesKey(),
         number("x", "unchanged", -kInf, kInf, "length", "new x"),
         number("y", "unchanged", -kInf, kInf, "length", "new y"),
         number("z", "unchanged", -kInf, kInf, "length", "new z")}},
       place},
  };
  return kinds;
}

}  // namespace opensim::scene
