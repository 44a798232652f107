// A regular 3D grid of cells, each holding a value (in the demos a force vector), with a
// null value for every point outside (thesis 3.7, SPEC 2.6).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace opensim::sim {

// Eigen vectors default-construct uninitialised, so the default null value is Zero().
template <class T>
T defaultNullValue() {
  if constexpr (requires { T::Zero(); }) {
    return T::Zero();
  } else {
    return T{};
  }
}

template <class T>
class VoxelGrid {
 public:
  // Cells (i, j, k) cover origin + [i, i+1) x cellSize(0), and likewise in y and z.
  // Throws std::invalid_argument for a count < 1 or a cell size that is not finite and > 0.
  VoxelGrid(const Eigen::Vector3d& origin, const Eigen::Vector3d& cellSize,
            const Eigen::Vector3i& counts, const T& nullValue = defaultNullValue<T>())
      : origin_(origin), cellSize_(cellSize), counts_(counts), null_(nullValue) {
    for (int a = 0; a < 3; ++a) {
      if (counts[a] < 1 || !(std::isfinite(cellSize[a]) && cellSize[a] > 0.0) ||
          !std::isfinite(origin[a])) {
        std::ostringstream msg;
        msg << "VoxelGrid: axis "
            << "xyz"[a] << " needs a cell count >= 1 and a finite cell size"
            << " > 0 and a finite origin; got count " << counts[a] << ", size " << cellSize[a]
            << ", origin " << origin[a];
        throw std::invalid_argument(msg.str());
      }
    }
    cells_.assign(static_cast<size_t>(counts.prod()), nullValue);
  }

  const Eigen::Vector3d& origin() const { return origin_; }
  const Eigen::Vector3d& cellSize() const { return cellSize_; }
  const Eigen::Vector3i& counts() const { return counts_; }
  const T& nullValue() const { return null_; }
  // The grid's extent and centre (the point the thesis's fields refer to).
  Eigen::Vector3d extent() const { return cellSize_.cwiseProduct(counts_.cast<double>()); }
  Eigen::Vector3d centre() const { return origin_ + 0.5 * extent(); }
  Eigen::Vector3d cellCentre(int i, int j, int k) const {
    return origin_ + cellSize_.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
  }

  // The cell holding p, or nullopt when p is outside: inside means
  // 0 <= p - origin < count * cellSize on every axis, so the upper faces are outside.
  std::optional<Eigen::Vector3i> cellOf(const Eigen::Vector3d& p) const {
    Eigen::Vector3i cell;
    for (int a = 0; a < 3; ++a) {
      const double offset = p[a] - origin_[a];
      // Written so that NaN fails the test too.
      if (!(offset >= 0.0 && offset < counts_[a] * cellSize_[a])) return std::nullopt;
      const int index = static_cast<int>(std::floor(offset / cellSize_[a]));
      // offset / size can round up to the count just below the upper face.
      cell[a] = index < counts_[a] ? index : counts_[a] - 1;
    }
    return cell;
  }

  // The value of the cell holding p, or the null value outside.
  const T& at(const Eigen::Vector3d& p) const {
    const auto cell = cellOf(p);
    return cell ? (*this)(cell->x(), cell->y(), cell->z()) : null_;
  }

  T& operator()(int i, int j, int k) { return cells_[index(i, j, k)]; }
  const T& operator()(int i, int j, int k) const { return cells_[index(i, j, k)]; }

  // Sets every cell to fn(i, j, k, cellCentre(i, j, k)).
  template <class Fn>
  void fill(Fn&& fn) {
    for (int k = 0; k < counts_.z(); ++k)
      for (int j = 0; j < counts_.y(); ++j)
        for (int i = 0; i < counts_.x(); ++i) (*this)(i, j, k) = fn(i, j, k, cellCentre(i, j, k));
  }

 private:
  size_t index(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= counts_.x() || j >= counts_.y() || k >= counts_.z()) {
      std::ostringstream msg;
      msg << "VoxelGrid: cell (" << i << ", " << j << ", " << k << ") is outside the "
          << counts_.x() << " x " << counts_.y() << " x " << counts_.z() << " grid";
      throw std::out_of_range(msg.str());
    }
    return (static_cast<size_t>(k) * counts_.y() + j) * counts_.x() + i;
  }

  Eigen::Vector3d origin_, cellSize_;
  Eigen::Vector3i counts_;
  T null_;
  std::vector<T> cells_;
};

using VectorField = VoxelGrid<Eigen::Vector3d>;

// Builders of the thesis's force fields. Each takes a grid for its geometry, fills every
// cell and returns it. A cell whose centre is the grid's centre gets the zero vector.
// Fireball (5.2.2): every cell holds a vector of length `magnitude` towards the centre.
VectorField centrePointingField(VectorField grid, double magnitude);
// Explosion: length `magnitude`, away from the centre.
VectorField outwardField(VectorField grid, double magnitude);
// Reconstruction (5.3): f = (C - Cijk)/|C - Cijk| * (|C - Cijk| - radius) * gain, which
// points towards the sphere of `radius` about `centre` from both sides.
VectorField sphereSurfaceField(VectorField grid, const Eigen::Vector3d& centre, double radius,
                               double gain);

}  // namespace opensim::sim
