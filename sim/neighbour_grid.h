// A uniform grid of cubic cells for short-range interactions (boids, gas contacts): built in
// O(n) by a counting sort of the particles by cell, queried in O(neighbours) by visiting the
// 27 cells about a point. Cells are hashed into ~2n buckets, so memory stays O(n) however far
// the particles spread. Each query visits the particles in one fixed order (by cell, then by
// index), so sums over neighbours are the same bits on every run and thread count.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace opensim::sim {

class NeighbourGrid {
 public:
  // Sorts the columns of x into cells of side `cellSize` (> 0; a query radius <= cellSize
  // finds every neighbour). x must stay alive and unchanged while the grid is queried.
  void build(const Eigen::Matrix3Xd& x, double cellSize);

  double cellSize() const { return h_; }

  // Calls visit(j, squaredDistance) for every particle j with |x_j - p| <= radius
  // (radius <= cellSize), including a particle at p itself.
  template <class Visit>
  void forEachNear(const Eigen::Vector3d& p, double radius, Visit&& visit) const {
    const double r2 = radius * radius;
    const std::int64_t cx = cell(p.x()), cy = cell(p.y()), cz = cell(p.z());
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::uint64_t key = cellKey(cx + dx, cy + dy, cz + dz);
          const std::uint32_t bucket = std::uint32_t(key & mask_);
          for (std::uint32_t k = start_[bucket]; k < start_[bucket + 1]; ++k) {
            if (keys_[k] != key) continue;  // another cell in the same bucket
            const int j = order_[k];
            const double ex = (*x_)(0, j) - p.x(), ey = (*x_)(1, j) - p.y(),
                         ez = (*x_)(2, j) - p.z();
            const double d2 = ex * ex + ey * ey + ez * ez;
            if (d2 <= r2) visit(j, d2);
          }
        }
  }

 private:
  std::int64_t cell(double c) const { return std::int64_t(std::floor(c / h_)); }
  static std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
    // 21 bits a coordinate, mixed (SplitMix64's finaliser) so buckets fill evenly.
    std::uint64_t k = (std::uint64_t(x) & 0x1fffff) | (std::uint64_t(y) & 0x1fffff) << 21 |
                      (std::uint64_t(z) & 0x1fffff) << 42;
    k = (k ^ (k >> 30)) * 0xbf58476d1ce4e5b9ull;
    k = (k ^ (k >> 27)) * 0x94d049bb133111ebull;
    return k ^ (k >> 31);
  }

  const Eigen::Matrix3Xd* x_ = nullptr;
  double h_ = 1;
  std::uint64_t mask_ = 0;
  std::vector<std::uint32_t> start_;  // bucket b holds sorted slots [start_[b], start_[b + 1])
  std::vector<std::uint64_t> keys_;   // per sorted slot: its particle's cell key
  std::vector<int> order_;            // per sorted slot: the particle
};

}  // namespace opensim::sim
