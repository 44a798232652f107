#include "sim/barnes_hut.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/task_pool.h"

namespace opensim::sim {
namespace {
constexpr int kLeafSize = 8, kMaxDepth = 32;
}

BarnesHutForce::BarnesHutForce(Law l, double c, double openingAngle, double eps)
    : law(l), constant(c), theta(openingAngle), softening(eps) {
  if (!std::isfinite(c) || !(theta >= 0 && theta < 2) || !(eps >= 0) || !std::isfinite(eps))
    throw std::invalid_argument(
        "BarnesHutForce: need a finite constant, 0 <= theta < 2 and finite softening >= 0");
}

int BarnesHutForce::build(const Eigen::Matrix3Xd& x, const double* s, const Eigen::Vector3d& centre,
                          double half, int first, int count, int depth) const {
  const int index = int(nodes_.size());
  nodes_.push_back({});
  Node node;
  node.centre = centre;
  node.half = half;
  node.first = first;
  node.count = count;
  std::fill(std::begin(node.child), std::end(node.child), -1);
  double weight = 0;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  for (int k = first; k < first + count; ++k) {
    const int j = order_[size_t(k)];
    node.source += s[j];
    weight += std::abs(s[j]);
    at += std::abs(s[j]) * x.col(j);
  }
  node.at = weight > 0 ? Eigen::Vector3d(at / weight) : centre;
  if (count > kLeafSize && depth < kMaxDepth) {
    // Partition this range into octants (stable, so the order is fixed by the positions).
    auto octant = [&](int j) {
      return int(x(0, j) >= centre.x()) | int(x(1, j) >= centre.y()) << 1 |
             int(x(2, j) >= centre.z()) << 2;
    };
    const auto begin = order_.begin() + first, end = begin + count;
    std::stable_sort(begin, end, [&](int a, int b) { return octant(a) < octant(b); });
    int start = first;
    for (int o = 0; o < 8; ++o) {
      int stop = start;
      while (stop < first + count && octant(order_[size_t(stop)]) == o) ++stop;
      if (stop > start) {
        const Eigen::Vector3d offset((o & 1) ? 0.5 : -0.5, (o & 2) ? 0.5 : -0.5,
                                     (o & 4) ? 0.5 : -0.5);
        node.child[o] =
            build(x, s, centre + half * offset, half / 2, start, stop - start, depth + 1);
      }
      start = stop;
    }
  }
  nodes_[size_t(index)] = node;
  return index;
}

void BarnesHutForce::accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& f) const {
  const int n = int(x.cols());
  if (n < 2) return;
  const bool coulomb = law == Law::Coulomb;
  const double* s = coulomb ? system.charges().data() : system.masses().data();
  const double k = coulomb ? constant : -constant;  // f_i = k s_i s_j (x_i - x_j) / r^3
  const Eigen::Vector3d lo = x.rowwise().minCoeff(), hi = x.rowwise().maxCoeff();
  nodes_.clear();
  order_.resize(size_t(n));
  for (int i = 0; i < n; ++i) order_[size_t(i)] = i;
  build(x, s, (lo + hi) / 2, std::max(0.5 * (hi - lo).maxCoeff(), 1e-300), 0, n, 0);
  const double eps2 = softening * softening, theta2 = theta * theta;
  constexpr int kParts = 64;
  taskPool().run(kParts, [&](int part) {
    std::vector<int> stack;
    for (int i = n * part / kParts; i < n * (part + 1) / kParts; ++i) {
      const Eigen::Vector3d xi = x.col(i);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      stack.assign(1, 0);
      while (!stack.empty()) {
        const Node& node = nodes_[size_t(stack.back())];
        stack.pop_back();
        const Eigen::Vector3d d = xi - node.at;
        const double side = 2 * node.half;
        const bool leaf =
            std::all_of(std::begin(node.child), std::end(node.child), [](int c) { return c < 0; });
        const bool inside = ((xi - node.centre).array().abs() <= node.half).all();
        if (!leaf && !inside && side * side < theta2 * d.squaredNorm()) {
          const double r2 = d.squaredNorm() + eps2;
          sum += node.source / (r2 * std::sqrt(r2)) * d;
        } else if (leaf) {
          for (int q = node.first; q < node.first + node.count; ++q) {
            const int j = order_[size_t(q)];
            if (j == i) continue;
            const Eigen::Vector3d e = xi - x.col(j);
            const double r2 = e.squaredNorm() + eps2;
            sum += s[j] / (r2 * std::sqrt(r2)) * e;
          }
        } else {
          for (int c = 7; c >= 0; --c)
            if (node.child[c] >= 0) stack.push_back(node.child[c]);
        }
      }
      f.col(i) += k * s[i] * sum;
    }
  });
}

}  // namespace opensim::sim
