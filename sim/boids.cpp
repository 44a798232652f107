#include "sim/boids.h"

#include <stdexcept>

#include "sim/task_pool.h"

namespace opensim::sim {

BoidsForce::BoidsForce(const BoidRules& r) : rules(r) {
  if (!(r.radius > 0) || !(r.separation >= 0) || r.separation > r.radius)
    throw std::invalid_argument("BoidsForce: need radius > 0 and 0 <= separation <= radius");
  if (!(r.reach >= 0) || !(r.homeRate >= 0) || !r.home.allFinite())
    throw std::invalid_argument("BoidsForce: need reach >= 0, homeRate >= 0 and a finite home");
}

void BoidsForce::accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                            const Eigen::Matrix3Xd& v, double, Eigen::Matrix3Xd& f) const {
  const Eigen::Index n = x.cols();
  if (n == 0) return;
  grid_.build(x, rules.radius);
  const BoidRules r = rules;
  const double sep2 = r.separation * r.separation;
  constexpr int kParts = 64;  // fixed by the rules, never by the thread count
  const std::vector<int>& order = grid_.order();
  sortedVelocities_.resize(3, n);  // in the grid's order, so a query reads in sequence
  for (Eigen::Index s = 0; s < n; ++s) sortedVelocities_.col(s) = v.col(order[size_t(s)]);
  taskPool().run(kParts, [&](int part) {  // targets in the grid's order too, for the cache
    for (Eigen::Index s = n * part / kParts; s < n * (part + 1) / kParts; ++s) {
      const Eigen::Index i = order[size_t(s)];
      const Eigen::Vector3d xi = x.col(i), vi = v.col(i);
      Eigen::Vector3d push = Eigen::Vector3d::Zero(), meanV = Eigen::Vector3d::Zero(),
                      centre = Eigen::Vector3d::Zero();
      int count = 0;
      grid_.forEachSlotNear(xi, r.radius, [&](std::uint32_t slot, double d2) {
        if (Eigen::Index(slot) == s) return;
        const Eigen::Vector3d xj = grid_.sortedPosition(slot);
        ++count;
        meanV += sortedVelocities_.col(slot);
        centre += xj;
        if (d2 < sep2 && d2 > 0) push += (xi - xj) * (r.separation / d2);
      });
      Eigen::Vector3d a = r.separate * push;
      if (count > 0) a += r.align * (meanV / count - vi) + r.cohere * (centre / count - xi);
      const double speed = vi.norm();
      if (speed > 0) a += r.speedRate * (r.cruise - speed) * vi / speed;
      const Eigen::Vector3d out = xi - r.home;
      if (r.homeRate > 0 && out.norm() > r.reach)
        a -= r.homeRate * (1 - r.reach / out.norm()) * out;
      f.col(i) += system.masses()[i] * a;
    }
  });
}

double flockOrder(const Eigen::Matrix3Xd& v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < v.cols(); ++i) {
    const double s = v.col(i).norm();
    if (s > 0) sum += v.col(i) / s;
  }
  return v.cols() == 0 ? 0 : sum.norm() / double(v.cols());
}

}  // namespace opensim::sim
