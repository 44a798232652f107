#include "scene/emitters.h"

#include <cmath>

#include "scene/kinds.h"

namespace opensim::scene {

const Keys& emitterKeys() {
  static const Keys keys = [] {
    Keys k{
        animated(number("rate", "100", 0, 1e8, "particles/s", "births per second")),
        integer("burst", "0", 0, 1e7, "particles born at once at `start`"),
        integer("max", "1000", 0, 1e7,
                "most particles alive at once (the pool; births beyond it are dropped)"),
        number("start", "0", 0, kInf, "s", "emission starts"),
        number("stop", "1e300", 0, kInf, "s", "emission stops"),
        keyOf("respawn", Type::Bool, "false",
              "a particle that dies is born again at once (while emitting), whatever the rate"),
        number("lifetime", "2", 0, kInf, "s", "each particle's life (the mean when spread)"),
        number("lifetime_spread", "0", 0, kInf, "s",
               "uniform: lifetime +- this; normal: standard deviation"),
        choiceOf("lifetime_distribution", {"uniform", "normal"}, "how lifetimes spread"),
        number("aging", "1", 1e-9, kInf, "1/s",
               "life lost per second: 1 counts lifetimes in seconds; otherwise they are in "
               "'life units', e.g. the thesis's fireworks: lifetimes in [0, 1], 0.3 lost a "
               "second (0.01 a frame at 30 fps)"),
        animated(keyOf("position", Type::Vec3, "[0, 0, 0]", "where the emitter is")),
        choiceOf("shape", {"point", "sphere", "box", "disc"},
                 "where about `position` particles are born (disc: in the xz plane)"),
        number("radius", "1", 0, kInf, "length", "sphere and disc radius"),
        keyOf("size", Type::Vec3, "[1, 1, 1]", "box side lengths"),
        choiceOf("velocity", {"cone", "sphere", "box"},
                 "start velocities: within `angle` of `direction`, any direction, or uniform "
                 "in [velocity_min, velocity_max]"),
        keyOf("direction", Type::Vec3, "[0, 1, 0]", "cone axis"),
        number("angle", "30", 0, 180, "degrees", "cone half-angle"),
        number("speed", "10", 0, kInf, "length/s", "cone and sphere: speed (the mean when spread)"),
        number("speed_spread", "0", 0, kInf, "length/s",
               "uniform: speed +- this; normal: standard deviation (negative draws are 0)"),
        choiceOf("speed_distribution", {"uniform", "normal"}, "how speeds spread"),
        keyOf("velocity_min", Type::Vec3, "[-1, -1, -1]", "box: lowest velocity"),
        keyOf("velocity_max", Type::Vec3, "[1, 1, 1]", "box: highest velocity"),
        keyOf("velocity_integers", Type::Bool, "false",
              "box: whole-number components, uniform over the integers in [velocity_min, "
              "velocity_max] (both whole), as the thesis's rand() % n - n/2"),
        number("mass", "1", 1e-12, kInf, "", "mass of every particle"),
        number("charge", "0", -kInf, kInf, "", "charge of every particle"),
        integer("seed", "1", 0, 2147483647, "random seed (same seed, same particles)"),
    };
    for (auto& s : styleKeys("sprites")) k.push_back(s);
    k.push_back(keyOf("colors", Type::Colors, "[]",
                      "colour over life: evenly spaced from birth to death, joined linearly "
                      "(none: style_color)"));
    k.push_back(keyOf("sizes", Type::Numbers, "[]",
                      "size over life: factors of style_size/style_radius, evenly spaced"));
    return k;
  }();
  return keys;
}

namespace {
sim::Spread spreadOf(const std::string& name) {
  return name == "normal" ? sim::Spread::Normal : sim::Spread::Uniform;
}
}  // namespace

sim::EmitterSpec readEmitter(Reader& r, std::uint64_t stream) {
  sim::EmitterSpec s;
  s.rate = r.track("rate");
  s.burst = r.integer("burst");
  s.capacity = r.integer("max");
  s.start = r.number("start");
  s.stop = r.number("stop");
  if (s.stop < s.start) r.error("stop", "before `start`");
  s.respawn = r.flag("respawn");
  s.lifetime = r.number("lifetime");
  s.lifetimeSpread = r.number("lifetime_spread");
  s.lifetimeDistribution = spreadOf(r.text("lifetime_distribution"));
  s.aging = r.number("aging");
  s.position = r.vec3Track("position");
  const std::string shape = r.text("shape");
  s.shape = shape == "sphere" ? sim::EmitterSpec::Shape::Sphere
            : shape == "box"  ? sim::EmitterSpec::Shape::Box
            : shape == "disc" ? sim::EmitterSpec::Shape::Disc
                              : sim::EmitterSpec::Shape::Point;
  s.radius = r.number("radius");
  s.size = r.vec3("size");
  const std::string velocity = r.text("velocity");
  s.velocity = velocity == "sphere" ? sim::EmitterSpec::Velocity::Sphere
               : velocity == "box"  ? sim::EmitterSpec::Velocity::Box
                                    : sim::EmitterSpec::Velocity::Cone;
  s.direction = r.vec3("direction");
  if (s.direction.norm() == 0) r.error("direction", "a zero direction");
  s.angle = r.number("angle") * M_PI / 180;
  s.speed = r.number("speed");
  s.speedSpread = r.number("speed_spread");
  s.speedDistribution = spreadOf(r.text("speed_distribution"));
  s.velocityMin = r.vec3("velocity_min");
  s.velocityMax = r.vec3("velocity_max");
  if ((s.velocityMax - s.velocityMin).minCoeff() < 0)
    r.error("velocity_max", "below velocity_min in some component");
  s.integerVelocity = r.flag("velocity_integers");
  const auto whole = [](const Eigen::Vector3d& v) {
    return (v.array() == v.array().floor()).all() && v.cwiseAbs().maxCoeff() < 1e15;
  };
  if (s.integerVelocity && !whole(s.velocityMin))
    r.error("velocity_min", "velocity_integers needs whole numbers (below 1e15)");
  if (s.integerVelocity && !whole(s.velocityMax))
    r.error("velocity_max", "velocity_integers needs whole numbers (below 1e15)");
  s.mass = r.number("mass");
  s.charge = r.number("charge");
  s.seed = std::uint64_t(r.integer("seed"));
  s.stream = stream;
  return s;
}

}  // namespace opensim::scene
