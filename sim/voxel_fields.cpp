// The thesis's voxel force fields (5.2.2, 5.2.3, 5.3).
#include <cmath>
#include <stdexcept>

#include "sim/voxel_grid.h"

namespace opensim::sim {
namespace {

// `magnitude` along +-(centre - cell), zero at the centre itself.
VectorField radialField(VectorField grid, double magnitude, double sign) {
  if (!std::isfinite(magnitude))
    throw std::invalid_argument("voxel field: magnitude must be finite");
  const Eigen::Vector3d centre = grid.centre();
  grid.fill([&](int, int, int, const Eigen::Vector3d& cell) -> Eigen::Vector3d {
    const Eigen::Vector3d towards = centre - cell;
    const double distance = towards.norm();
    if (distance == 0.0) return Eigen::Vector3d::Zero();
    return (sign * magnitude / distance) * towards;
  });
  return grid;
}

}  // namespace

VectorField centrePointingField(VectorField grid, double magnitude) {
  return radialField(std::move(grid), magnitude, 1.0);
}

VectorField outwardField(VectorField grid, double magnitude) {
  return radialField(std::move(grid), magnitude, -1.0);
}

VectorField sphereSurfaceField(VectorField grid, const Eigen::Vector3d& centre, double radius,
                               double gain) {
  if (!(std::isfinite(radius) && radius >= 0.0) || !std::isfinite(gain) || !centre.allFinite())
    throw std::invalid_argument(
        "sphereSurfaceField: centre and gain must be finite and radius finite and >= 0");
  grid.fill([&](int, int, int, const Eigen::Vector3d& cell) -> Eigen::Vector3d {
    const Eigen::Vector3d towards = centre - cell;
    const double distance = towards.norm();
    if (distance == 0.0) return Eigen::Vector3d::Zero();
    // f = (C - Cijk)/|C - Cijk| * (|C - Cijk| - r) * gain: inwards outside the sphere,
    // outwards inside it.
    return (gain * (distance - radius) / distance) * towards;
  });
  return grid;
}

}  // namespace opensim::sim
