// A uniform grid of cubic cells for short-range interactions (boids, gas contacts): built in
// O(n) by a counting sort of the particles by cell, queried in O(neighbours) by visiting the
// 27 cells about a point. Particles packed in a box get a dense row-major grid (a query reads
// nine runs of three adjacent cells, contiguous in memory); spread ones (more than 4n + 64
// cells in their bounding box) get cells hashed into ~2n buckets, so memory stays O(n). Each
// query visits the particles in one fixed order (by cell, then by index), so sums over
// neighbours are the same bits on every run and thread count.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace opensim::sim {

class NeighbourGrid {
 public:
  // Sorts the columns of x (finite) into cells of side `cellSize` (> 0; a query radius <=
  // cellSize finds every neighbour). The grid keeps its own copy of the positions.
  void build(const Eigen::Matrix3Xd& x, double cellSize);

  double cellSize() const { return h_; }
  bool dense() const { return dense_; }
  // The particles in the grid's order (by cell, then index): visiting targets in this order
  // keeps neighbouring queries in cache.
  const std::vector<int>& order() const { return order_; }
  Eigen::Vector3d sortedPosition(std::uint32_t slot) const {
    return {sorted_[3 * size_t(slot)], sorted_[3 * size_t(slot) + 1],
            sorted_[3 * size_t(slot) + 2]};
  }

  // Calls visit(j, squaredDistance) for every particle j with |x_j - p| <= radius
  // (radius <= cellSize), including a particle at p itself.
  template <class Visit>
  void forEachNear(const Eigen::Vector3d& p, double radius, Visit&& visit) const {
    forEachSlotNear(p, radius, [&](std::uint32_t slot, double d2) { visit(order_[slot], d2); });
  }
  // The same by slot (the particle is order()[slot]): for callers that keep their own
  // per-particle data in the grid's order, so a query reads memory in sequence.
  template <class Visit>
  void forEachSlotNear(const Eigen::Vector3d& p, double radius, Visit&& visit) const {
    const double r2 = radius * radius;
    auto visitSlots = [&](std::uint32_t begin, std::uint32_t end, std::uint64_t key, bool check) {
      for (std::uint32_t k = begin; k < end; ++k) {
        if (check && keys_[k] != key) continue;  // another cell in the same bucket
        const double* q = &sorted_[3 * size_t(k)];
        const double ex = q[0] - p.x(), ey = q[1] - p.y(), ez = q[2] - p.z();
        const double d2 = ex * ex + ey * ey + ez * ez;
        if (d2 <= r2) visit(k, d2);
      }
    };
    const std::int64_t c[3] = {cell(p.x()), cell(p.y()), cell(p.z())};
    if (dense_) {
      const std::int64_t x0 = std::max<std::int64_t>(c[0] - base_[0] - 1, 0),
                         x1 = std::min<std::int64_t>(c[0] - base_[0] + 1, dims_[0] - 1);
      if (x0 > x1) return;
      for (std::int64_t z = c[2] - base_[2] - 1; z <= c[2] - base_[2] + 1; ++z)
        for (std::int64_t y = c[1] - base_[1] - 1; y <= c[1] - base_[1] + 1; ++y) {
          if (z < 0 || z >= dims_[2] || y < 0 || y >= dims_[1]) continue;
          const std::int64_t row = (z * dims_[1] + y) * dims_[0];
          visitSlots(start_[size_t(row + x0)], start_[size_t(row + x1 + 1)], 0, false);
        }
      return;
    }
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::uint64_t key = cellKey(c[0] + dx, c[1] + dy, c[2] + dz);
          const auto bucket = size_t(key & mask_);
          visitSlots(start_[bucket], start_[bucket + 1], key, true);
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

  double h_ = 1;
  bool dense_ = false;
  std::array<std::int64_t, 3> base_{}, dims_{};  // dense: the first cell and the counts
  std::uint64_t mask_ = 0;                       // hashed: buckets - 1
  std::vector<std::uint32_t> start_;  // cell/bucket b holds slots [start_[b], start_[b + 1])
  std::vector<std::uint64_t> keys_;   // per slot: its cell key (dense: its cell index)
  std::vector<int> order_;            // per slot: the particle
  std::vector<double> sorted_;        // per slot: its position (x, y, z)
};

}  // namespace opensim::sim
