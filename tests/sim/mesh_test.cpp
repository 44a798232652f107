#include "sim/mesh.h"

#include <gtest/gtest.h>

#include <set>

#include "sim/spring_system.h"

namespace opensim::sim {
namespace {

// The grid's own edges, enumerated by hand: horizontal, vertical and one diagonal a cell.
std::set<std::array<int, 2>> gridEdges(int n) {
  std::set<std::array<int, 2>> edges;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const int a = r * n + c;
      if (c + 1 < n) edges.insert({a, a + 1});
      if (r + 1 < n) edges.insert({a, a + n});
      if (c + 1 < n && r + 1 < n) edges.insert({a + 1, a + n});
    }
  }
  return edges;
}

TEST(Mesh, GridCountsNumberingAndNormals) {
  const Mesh m = gridMesh(16, 16, 10.0);
  EXPECT_EQ(m.vertexCount(), 256);
  EXPECT_EQ(m.triangleCount(), 2 * 15 * 15);
  EXPECT_EQ(m.vertices[135], Eigen::Vector3d(70, 0, 80));  // row 8, column 7
  EXPECT_EQ(m.uvs[255], Eigen::Vector2d(1, 1));
  for (const auto& n : m.flatNormals()) EXPECT_EQ(n, Eigen::Vector3d(0, 1, 0));
  for (const auto& n : m.smoothNormals()) EXPECT_LE((n - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  m.validate();
}

TEST(Mesh, SmoothNormalsAverageTheFacesByArea) {
  // Two triangles folded 90 degrees along the x axis, equal areas.
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}};  // normals +y and +z
  const auto flat = m.flatNormals();
  EXPECT_EQ(flat[0], Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(flat[1], Eigen::Vector3d(0, 0, 1));
  const auto smooth = m.smoothNormals();
  EXPECT_LE((smooth[0] - Eigen::Vector3d(0, 1, 1).normalized()).norm(), 1e-15);
  EXPECT_LE((smooth[2] - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
}

TEST(Mesh, TransformIsTheThesisMeshTimesMatrix) {
  Mesh m = gridMesh(2, 2, 100.0);
  m *= Eigen::Affine3d(Eigen::Scaling(0.4));
  EXPECT_EQ(m.vertices[3], Eigen::Vector3d(40, 0, 40));
  m.transform(Eigen::Affine3d(Eigen::Translation3d(1, 2, 3)));
  EXPECT_EQ(m.vertices[3], Eigen::Vector3d(41, 2, 43));
}

TEST(Mesh, ValidateNamesTheBadTriangle) {
  Mesh m = gridMesh(2, 2, 1.0);
  m.triangles[1] = {1, 2, 7};
  try {
    m.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Mesh: triangle 1 uses vertex 7, but the mesh has 4 vertices");
  }
  EXPECT_THROW(gridMesh(1, 5, 1.0), std::invalid_argument);
}

TEST(SpringSystem, A16x16GridHasExactlyItsUniqueEdges) {
  const Mesh m = gridMesh(16, 16, 10.0);
  const SpringList springs = springsFromMesh(m, RestLength::edgeLength(), 10.0, 0.0);
  const auto expected = gridEdges(16);
  EXPECT_EQ(springs.size(), 15 * 16 * 2 + 15 * 15);
  std::set<std::array<int, 2>> got;
  for (const Spring& s : springs.springs()) {
    EXPECT_TRUE(got.insert({std::min(s.i, s.j), std::max(s.i, s.j)}).second) << "duplicate";
    EXPECT_DOUBLE_EQ(s.rest, (m.vertices[s.j] - m.vertices[s.i]).norm());
    EXPECT_EQ(s.ks, 10.0);
    EXPECT_EQ(s.kd, 0.0);
  }
  EXPECT_EQ(got, expected);
  const SpringList fixed = springsFromMesh(m, RestLength::fixed(0.0), 0.002, 0.001);
  for (const Spring& s : fixed.springs()) EXPECT_EQ(s.rest, 0.0);
  EXPECT_THROW(RestLength::fixed(-1.0), std::invalid_argument);
}

TEST(SpringSystem, MeshFollowsItsParticles) {
  Mesh m = gridMesh(3, 3, 1.0);
  ParticleSystem system;
  system.add({9, 9, 9});  // something before the mesh's particles
  const MeshBinding binding = addParticlesFromMesh(system, m, 0.5);
  EXPECT_EQ(binding.first, 1);
  EXPECT_EQ(binding.count, 9);
  EXPECT_EQ(system.size(), 10);
  EXPECT_EQ(system.position(1 + 4), m.vertices[4]);
  EXPECT_EQ(system.mass(3), 0.5);
  system.setPosition(1 + 4, {1, 5, 1});
  updateMeshFromParticles(m, system, binding);
  EXPECT_EQ(m.vertices[4], Eigen::Vector3d(1, 5, 1));
  const SpringList springs = springsFromMesh(m, RestLength::edgeLength(), 1.0, 0.0, binding.first);
  for (const Spring& s : springs.springs()) EXPECT_GE(std::min(s.i, s.j), 1);
  EXPECT_THROW(updateMeshFromParticles(m, ParticleSystem()), std::invalid_argument);
}

}  // namespace
}  // namespace opensim::sim
