#include "analysis/tunnelling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "sim/collision.h"
#include "sim/forces.h"
#include "sim/simulation.h"

namespace opensim::analysis {
namespace {

const sim::Triangle& thesisTriangle() {
  static const sim::Triangle t({0, 60, -10}, {20, 55, 40}, {-20, 55, 40});
  return t;
}

// Where the straight segment x0 -> x1 crosses the plane (either way), if it does.
bool crossesInside(Target target, const Eigen::Vector3d& x0, const Eigen::Vector3d& x1) {
  const sim::Plane plane =
      target == Target::Plane ? sim::Plane({0, 1, 0}, 0.0) : thesisTriangle().plane();
  const double d0 = plane.signedDistance(x0), d1 = plane.signedDistance(x1);
  if (d0 * d1 > 0.0 || d0 == d1) return false;
  if (target == Target::Plane) return true;
  const Eigen::Vector3d p = x0 + d0 / (d0 - d1) * (x1 - x0);
  return thesisTriangle().contains(p);
}

}  // namespace

TunnellingResult shootAt(Target target, sim::Integrator method, int shots, std::uint32_t seed,
                         double dt, int steps) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  sim::Simulation sim(method);
  const sim::Plane plane =
      target == Target::Plane ? sim::Plane({0, 1, 0}, 0.0) : thesisTriangle().plane();
  if (target == Target::Plane)
    sim.colliders().add<sim::PlaneCollider>(plane, 0.8);
  else
    sim.colliders().add<sim::TriangleCollider>(thesisTriangle(), 0.4, 0.0);
  sim.forces().add<sim::Weight>(Eigen::Vector3d(0, -9, 0));

  TunnellingResult result;
  result.shots = shots;
  result.minStepOverDistance = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d n = plane.n;
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  for (int s = 0; s < shots; ++s) {
    Eigen::Vector3d aim;
    if (target == Target::Plane) {
      aim = {200.0 * unit(rng) - 100.0, 0.0, 200.0 * unit(rng) - 100.0};
    } else {  // barycentric, each weight >= 0.05
      double a = unit(rng), b = unit(rng);
      if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
      a = 0.05 + 0.85 * a, b = 0.05 + 0.85 * b;
      const auto& T = thesisTriangle();
      aim = T.p1() + a * (T.p2() - T.p1()) + b * (T.p3() - T.p1());
    }
    const double distance = 0.01 * std::pow(500.0, unit(rng));          // 0.01 .. 5
    const double stepOverDistance = 10.0 * std::pow(100.0, unit(rng));  // 10 .. 1000
    const double tilt = unit(rng) * 80.0 * std::numbers::pi / 180.0;
    const double around = unit(rng) * 2.0 * std::numbers::pi;
    const Eigen::Vector3d along =
        -std::cos(tilt) * n + std::sin(tilt) * (std::cos(around) * t1 + std::sin(around) * t2);
    const Eigen::Vector3d start = aim - along * (distance / std::cos(tilt));
    const double speed = stepOverDistance * distance / dt;
    sim.particles().add(start, speed * along);
    result.minStepOverDistance = std::min(result.minStepOverDistance, stepOverDistance);
    result.maxStepOverDistance = std::max(result.maxStepOverDistance, stepOverDistance);
  }
  for (int k = 0; k < steps; ++k) {
    const Eigen::Matrix3Xd before = sim.particles().positions();
    sim.step(dt);
    result.responses += sim.lastCollisions();
    const Eigen::Matrix3Xd& after = sim.particles().positions();
    for (int i = 0; i < shots; ++i) {
      const Eigen::Vector3d x0 = before.col(i), x1 = after.col(i);
      const double d0 = plane.signedDistance(x0), d1 = plane.signedDistance(x1);
      const double rounding = 1e-9 * (1.0 + x0.norm() + x1.norm());
      const bool behind = d0 >= 0.0 ? d1 < -rounding : d1 > rounding;
      if (behind && crossesInside(target, x0, x1)) ++result.signFlips;
    }
  }
  return result;
}

}  // namespace opensim::analysis
