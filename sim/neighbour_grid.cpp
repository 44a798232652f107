#include "sim/neighbour_grid.h"

#include <stdexcept>
#include <string>

namespace opensim::sim {

void NeighbourGrid::build(const Eigen::Matrix3Xd& x, double cellSize) {
  if (!(cellSize > 0) || !std::isfinite(cellSize))
    throw std::invalid_argument("NeighbourGrid: cell size must be finite and > 0, got " +
                                std::to_string(cellSize));
  if (!x.allFinite()) throw std::invalid_argument("NeighbourGrid: a position is not finite");
  h_ = cellSize;
  const auto n = std::size_t(x.cols());
  // Dense when the bounding box holds few enough cells.
  std::size_t cells = 0;
  dense_ = false;
  if (n > 0) {
    double volume = 1;
    for (int a = 0; a < 3; ++a) {
      base_[size_t(a)] = cell(x.row(a).minCoeff());
      dims_[size_t(a)] = cell(x.row(a).maxCoeff()) - base_[size_t(a)] + 1;
      volume *= double(dims_[size_t(a)]);
    }
    dense_ = volume <= 4.0 * double(n) + 64;
    if (dense_) cells = std::size_t(volume);
  }
  if (!dense_) {
    cells = 1;
    while (cells < 2 * n) cells *= 2;
    mask_ = cells - 1;
  }
  std::vector<std::uint64_t> keyOf(n);
  std::vector<std::uint32_t> bucketOf(n);
  start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto col = Eigen::Index(i);
    const std::int64_t cx = cell(x(0, col)), cy = cell(x(1, col)), cz = cell(x(2, col));
    if (dense_) {
      keyOf[i] = std::uint64_t(((cz - base_[2]) * dims_[1] + (cy - base_[1])) * dims_[0] +
                               (cx - base_[0]));
      bucketOf[i] = std::uint32_t(keyOf[i]);
    } else {
      keyOf[i] = cellKey(cx, cy, cz);
      bucketOf[i] = std::uint32_t(keyOf[i] & mask_);
    }
    ++start_[bucketOf[i] + 1];
  }
  for (std::size_t b = 0; b < cells; ++b) start_[b + 1] += start_[b];
  keys_.resize(n);
  order_.resize(n);
  sorted_.resize(3 * n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {  // stable: each cell in particle order
    const std::uint32_t slot = fill[bucketOf[i]]++;
    keys_[slot] = keyOf[i];
    order_[slot] = int(i);
    for (int a = 0; a < 3; ++a) sorted_[3 * size_t(slot) + size_t(a)] = x(a, Eigen::Index(i));
  }
}

}  // namespace opensim::sim
