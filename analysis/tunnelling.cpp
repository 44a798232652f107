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

double bump(double x, double z) {
  return 0.5 * std::sin(x / 3.0) * std::cos(z / 4.0);
}

sim::Mesh bumpyGrid() {
  sim::Mesh mesh = sim::gridMesh(11, 11, 4.0);
  for (auto& v : mesh.vertices) {
    v.x() -= 20.0, v.z() -= 20.0;
    v.y() = bump(v.x(), v.z());
  }
  return mesh;
}

// The grid's piecewise-linear surface over (x, z), inside its square; gridMesh splits each
// cell along the diagonal u + w = 1.
double gridHeight(double x, double z) {
  const double x0 = std::floor((x + 20.0) / 4.0) * 4.0 - 20.0;
  const double z0 = std::floor((z + 20.0) / 4.0) * 4.0 - 20.0;
  const double u = (x - x0) / 4.0, w = (z - z0) / 4.0;
  const double h00 = bump(x0, z0), h10 = bump(x0 + 4, z0), h01 = bump(x0, z0 + 4),
               h11 = bump(x0 + 4, z0 + 4);
  return u + w <= 1.0 ? h00 + u * (h10 - h00) + w * (h01 - h00)
                      : h11 + (1 - u) * (h01 - h11) + (1 - w) * (h10 - h11);
}

bool belowGrid(const Eigen::Vector3d& p, double rounding) {
  if (std::abs(p.x()) >= 20.0 || std::abs(p.z()) >= 20.0) return false;
  return p.y() < gridHeight(p.x(), p.z()) - rounding;
}

sim::Mesh boxMesh() {
  sim::Mesh mesh;
  for (int c = 0; c < 8; ++c)
    mesh.vertices.emplace_back(c & 1 ? 10.0 : -10.0, c & 2 ? 0.0 : -20.0, c & 4 ? 10.0 : -10.0);
  mesh.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                    {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return mesh;
}

bool insideBox(const Eigen::Vector3d& p, double rounding) {
  return std::abs(p.x()) < 10.0 - rounding && std::abs(p.z()) < 10.0 - rounding &&
         p.y() < -rounding && p.y() > -20.0 + rounding;
}

}  // namespace

const char* targetName(Target target) {
  switch (target) {
    case Target::Triangle:
      return "triangle";
    case Target::Plane:
      return "plane";
    case Target::Box:
      return "box";
    case Target::Mesh:
      return "mesh";
  }
  return "?";
}

TunnellingResult shootAt(Target target, sim::Integrator method, int shots, std::uint32_t seed,
                         double dt, int steps) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  sim::Simulation sim(method);
  const sim::Plane plane =
      target == Target::Triangle ? thesisTriangle().plane() : sim::Plane({0, 1, 0}, 0.0);
  if (target == Target::Plane)
    sim.colliders().add<sim::PlaneCollider>(plane, 0.8);
  else if (target == Target::Triangle)
    sim.colliders().add<sim::TriangleCollider>(thesisTriangle(), 0.4, 0.0);
  else
    sim.colliders().add<sim::MeshCollider>(target == Target::Box ? boxMesh() : bumpyGrid(), 0.8);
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
    } else if (target == Target::Box) {
      aim = {18.0 * unit(rng) - 9.0, 0.0, 18.0 * unit(rng) - 9.0};
    } else if (target == Target::Mesh) {
      aim = {28.0 * unit(rng) - 14.0, 0.0, 28.0 * unit(rng) - 14.0};
      aim.y() = gridHeight(aim.x(), aim.z());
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
      if (target == Target::Box) {
        if (insideBox(x1, rounding)) ++result.signFlips;
        continue;
      }
      if (target == Target::Mesh) {
        if (belowGrid(x1, rounding)) ++result.signFlips;
        continue;
      }
      const bool behind = d0 >= 0.0 ? d1 < -rounding : d1 > rounding;
      if (behind && crossesInside(target, x0, x1)) ++result.signFlips;
    }
  }
  return result;
}

}  // namespace opensim::analysis
