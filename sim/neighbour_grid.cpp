#include "sim/neighbour_grid.h"

#include <stdexcept>
#include <string>

namespace opensim::sim {

void NeighbourGrid::build(const Eigen::Matrix3Xd& x, double cellSize) {
  if (!(cellSize > 0) || !std::isfinite(cellSize))
    throw std::invalid_argument("NeighbourGrid: cell size must be finite and > 0, got " +
                                std::to_string(cellSize));
  if (!x.allFinite()) throw std::invalid_argument("NeighbourGrid: a position is not finite");
  x_ = &x;
  h_ = cellSize;
  const auto n = std::size_t(x.cols());
  std::size_t buckets = 1;
  while (buckets < 2 * n) buckets *= 2;
  mask_ = buckets - 1;
  std::vector<std::uint64_t> keyOf(n);
  start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    keyOf[i] = cellKey(cell(x(0, Eigen::Index(i))), cell(x(1, Eigen::Index(i))),
                       cell(x(2, Eigen::Index(i))));
    ++start_[(keyOf[i] & mask_) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  keys_.resize(n);
  order_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {  // stable: each bucket in particle order
    const std::uint32_t slot = fill[keyOf[i] & mask_]++;
    keys_[slot] = keyOf[i];
    order_[slot] = int(i);
  }
}

}  // namespace opensim::sim
