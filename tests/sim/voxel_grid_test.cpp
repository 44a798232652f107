#include "sim/voxel_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace opensim::sim {
namespace {

// The fireball's grid: 10 x 10 x 10 cells of 20 from (-100, -100, -100).
VectorField fireballGrid() {
  return VectorField({-100, -100, -100}, {20, 20, 20}, {10, 10, 10});
}

TEST(VoxelGrid, CellBoundariesLowerFaceInUpperFaceOut) {
  const VectorField g = fireballGrid();
  EXPECT_EQ(*g.cellOf({-100, -100, -100}), Eigen::Vector3i(0, 0, 0));
  EXPECT_EQ(*g.cellOf({-80, -100, -100}), Eigen::Vector3i(1, 0, 0));  // a cell's lower face
  EXPECT_EQ(*g.cellOf({-80.000001, 0, 99.99}), Eigen::Vector3i(0, 5, 9));
  EXPECT_FALSE(g.cellOf({100, 0, 0}));  // the grid's upper face is outside
  EXPECT_FALSE(g.cellOf({0, 100, 0}));
  EXPECT_FALSE(g.cellOf({0, 0, 100}));
  // Just below the upper face, where offset / size rounds up to the count: the last cell.
  const VectorField unit({0, 0, 0}, {0.1, 0.1, 0.1}, {10, 10, 10});
  const double below = std::nextafter(10 * 0.1, 0.0);
  ASSERT_TRUE(unit.cellOf({below, 0, 0}));
  EXPECT_EQ(unit.cellOf({below, 0, 0})->x(), 9);
  EXPECT_FALSE(g.cellOf({-100.000001, 0, 0}));
  EXPECT_FALSE(g.cellOf({NAN, 0, 0}));
}

TEST(VoxelGrid, NullValueOutsideAndStoredValuesInside) {
  VoxelGrid<int> g({0, 0, 0}, {1, 2, 3}, {2, 3, 4}, -1);
  g(1, 2, 3) = 42;
  EXPECT_EQ(g.at({1.5, 5.9, 11.9}), 42);
  EXPECT_EQ(g.at({1.5, 6.0, 11.9}), -1);
  EXPECT_EQ(g.at({0.5, 0.5, 0.5}), -1);  // filled with the null value
  EXPECT_EQ(g.nullValue(), -1);
  EXPECT_EQ(fireballGrid().at({500, 0, 0}), Eigen::Vector3d::Zero());
  EXPECT_THROW(g(2, 0, 0), std::out_of_range);
}

TEST(VoxelGrid, GeometryHelpers) {
  const VectorField g = fireballGrid();
  EXPECT_EQ(g.centre(), Eigen::Vector3d::Zero());
  EXPECT_EQ(g.cellCentre(0, 9, 4), Eigen::Vector3d(-90, 90, -10));
}

TEST(VoxelGrid, RefusesZeroCountsAndSizes) {
  try {
    VectorField({0, 0, 0}, {1, 1, 1}, {4, 0, 4});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "VoxelGrid: axis y needs a cell count >= 1 and a finite cell size > 0 and a "
                 "finite origin; got count 0, size 1, origin 0");
  }
  try {
    VectorField({0, 0, 0}, {1, 1, 0}, {4, 4, 4});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("axis z needs a cell count >= 1 and a finite cell size > 0"),
        std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("size 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VectorField({0, 0, 0}, {1, 1, -2}, {4, 4, 4}), std::invalid_argument);
  EXPECT_THROW(VectorField({0, 0, 0}, {NAN, 1, 1}, {4, 4, 4}), std::invalid_argument);
}

TEST(VoxelFields, CentrePointingAndOutward) {
  const VectorField in = centrePointingField(fireballGrid(), 10.0);
  const VectorField out = outwardField(fireballGrid(), 10.0);
  for (const auto& [i, j, k] : {std::array<int, 3>{0, 0, 0}, {3, 7, 5}, {9, 4, 2}}) {
    const Eigen::Vector3d towards = -in.cellCentre(i, j, k);  // the centre is the origin
    EXPECT_NEAR(in(i, j, k).norm(), 10.0, 1e-12);
    EXPECT_NEAR(in(i, j, k).normalized().dot(towards.normalized()), 1.0, 1e-12);
    EXPECT_LE((out(i, j, k) + in(i, j, k)).norm(), 1e-12);
  }
  // An odd count puts a cell centre on the grid centre: no direction, zero force.
  const VectorField odd = centrePointingField(VectorField({-1, -1, -1}, {2, 2, 2}, {1, 1, 1}), 5.0);
  EXPECT_EQ(odd(0, 0, 0), Eigen::Vector3d::Zero());
}

TEST(VoxelFields, SphereSurfaceIsTheThesisFormula) {
  // Demo 10: 100^3 cells of 2 from -100, r = 50, gain 0.02.
  const VectorField f =
      sphereSurfaceField(VectorField({-100, -100, -100}, {2, 2, 2}, {100, 100, 100}),
                         Eigen::Vector3d::Zero(), 50.0, 0.02);
  // Cell (0, 50, 50) is centred at (-99, 1, 1): |C - Cijk| = sqrt(99^2 + 2).
  const double d = std::sqrt(99.0 * 99.0 + 2.0);
  const Eigen::Vector3d expected = Eigen::Vector3d(99, -1, -1) / d * (d - 50.0) * 0.02;
  EXPECT_LE((f(0, 50, 50) - expected).norm(), 1e-13);
  // Inside the sphere it points outwards, outside inwards.
  EXPECT_GT(f(60, 50, 50).x(), 0.0);
  EXPECT_LT(f(90, 50, 50).x(), 0.0);
}

}  // namespace
}  // namespace opensim::sim
