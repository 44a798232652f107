// The neighbour grid finds exactly the particles brute force finds, in a fixed order.
#include "sim/neighbour_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sim/random.h"

namespace opensim::sim {
namespace {

std::vector<int> bruteForce(const Eigen::Matrix3Xd& x, const Eigen::Vector3d& p, double r) {
  std::vector<int> near;
  for (int j = 0; j < int(x.cols()); ++j)
    if ((x.col(j) - p).squaredNorm() <= r * r) near.push_back(j);
  return near;
}

// A dense cluster, a sparse halo and a few particles a million cells away (they share hash
// buckets with near cells and must still not be reported).
Eigen::Matrix3Xd testPoints() {
  Random rng(8);
  Eigen::Matrix3Xd x(3, 4000);
  for (int i = 0; i < 4000; ++i) {
    if (i < 3000)
      x.col(i) = rng.inBox({0, 0, 0}, {5, 5, 5});
    else if (i < 3990)
      x.col(i) = 40 * rng.inSphere();
    else
      x.col(i) = Eigen::Vector3d(1e6 * (i - 3994), -3e5, 2.5);
  }
  return x;
}

// Both layouts: with the halo and far particles the cells are hashed, the cluster alone dense.
TEST(NeighbourGrid, SameNeighboursAsBruteForce) {
  const Eigen::Matrix3Xd spread = testPoints(), packed = spread.leftCols(3000);
  NeighbourGrid grid;
  for (const Eigen::Matrix3Xd* points : {&spread, &packed})
    for (double cell : {0.5, 1.3}) {
      const Eigen::Matrix3Xd& x = *points;
      grid.build(x, cell);
      EXPECT_EQ(grid.dense(), points == &packed);
      for (double radius : {cell, 0.4 * cell}) {
        for (int i = 0; i < int(x.cols()); i += 7) {
          std::vector<int> found;
          grid.forEachNear(x.col(i), radius, [&](int j, double d2) {
            EXPECT_DOUBLE_EQ(d2, (x.col(j) - x.col(i)).squaredNorm());
            found.push_back(j);
          });
          std::vector<int> sorted = found;
          std::sort(sorted.begin(), sorted.end());
          ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
              << "a particle visited twice";
          ASSERT_EQ(sorted, bruteForce(x, x.col(i), radius)) << "particle " << i;
          // And a point off every particle, outside the packed box too.
          const Eigen::Vector3d p = x.col(i) * 1.37 + Eigen::Vector3d(0.3, -9, 0.1);
          found.clear();
          grid.forEachNear(p, radius, [&](int j, double) { found.push_back(j); });
          std::sort(found.begin(), found.end());
          ASSERT_EQ(found, bruteForce(x, p, radius)) << "point " << i;
        }
      }
    }
}

TEST(NeighbourGrid, RefusesBadInput) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 4);
  NeighbourGrid grid;
  EXPECT_THROW(grid.build(x, 0), std::invalid_argument);
  x(1, 2) = std::nan("");
  EXPECT_THROW(grid.build(x, 1), std::invalid_argument);
}

}  // namespace
}  // namespace opensim::sim
