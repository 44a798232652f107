// The committed meshes as assimp 5.2 reads them (Triangulate | JoinIdenticalVertices, the
// root node's transform skipped as io::loadMesh does): counts, welding, orientation, texture
// coordinates and the vertex order a loader must undo to get the thesis's row-major numbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>

#include "tests/assets/imported_mesh.h"

namespace {

namespace fs = std::filesystem;
using opensim::assets::testing::faceCentroid;
using opensim::assets::testing::faceNormal;
using opensim::assets::testing::ImportedMesh;
using opensim::assets::testing::importWithAssimp;
using opensim::assets::testing::weldByPosition;

const fs::path kMeshes = fs::path(OPENSIM_COMMITTED_ASSETS_DIR) / "meshes";
// Files hold 4 decimals: positions and uvs are within 5e-5 of their exact values.
constexpr double kFileRounding = 1e-4;

// The order assimp gives a 16x16 grid whose faces run cell by cell, row-major, as
// (r,c)(r+1,c)(r+1,c+1) and (r,c)(r+1,c+1)(r,c+1): first use of each file vertex, which is
// 0, 16, then (16+c, c) for c = 1..15, then 32, 33, ..., 255 unchanged.
std::vector<int> documentedGridImportOrder() {
  std::vector<int> order = {0, 16};
  for (int c = 1; c < 16; ++c) {
    order.push_back(16 + c);
    order.push_back(c);
  }
  for (int i = 32; i < 256; ++i) order.push_back(i);
  return order;
}

// Undirected edge -> number of faces using it; directed edges must be unique when the
// surface is consistently oriented.
struct EdgeCounts {
  std::map<std::pair<int, int>, int> undirected;
  bool directedUnique = true;
};
EdgeCounts countEdges(const ImportedMesh& m) {
  EdgeCounts out;
  std::set<std::pair<int, int>> directed;
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      ++out.undirected[std::minmax(a, b)];
      if (!directed.insert({a, b}).second) out.directedUnique = false;
    }
  }
  return out;
}

void expectClosedOrientedSurface(const ImportedMesh& welded) {
  const EdgeCounts edges = countEdges(welded);
  for (const auto& [edge, count] : edges.undirected) {
    ASSERT_EQ(count, 2) << "edge " << edge.first << "-" << edge.second
                        << " is not shared by exactly two faces (a seam tore)";
  }
  EXPECT_TRUE(edges.directedUnique) << "faces are not consistently oriented";
  const long euler = static_cast<long>(welded.positions.size()) -
                     static_cast<long>(edges.undirected.size()) +
                     static_cast<long>(welded.faces.size());
  EXPECT_EQ(euler, 2) << "a closed surface of genus 0 has V - E + F = 2";
  for (int f = 0; f < static_cast<int>(welded.faces.size()); ++f) {
    ASSERT_GT(faceNormal(welded, f) * faceCentroid(welded, f), 0.0f)
        << "face " << f << " faces inwards";
  }
}

// The grid's positions sorted by (z, x): the thesis's numbering, vertex 16*row + col.
std::vector<aiVector3D> rowMajor(const ImportedMesh& m) {
  std::vector<aiVector3D> sorted = m.positions;
  std::sort(sorted.begin(), sorted.end(), [](const aiVector3D& p, const aiVector3D& q) {
    return std::make_pair(p.z, p.x) < std::make_pair(q.z, q.x);
  });
  return sorted;
}

struct GridCase {
  const char* file;
  double spacing;
};

class GridMesh : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridMesh, ImportsAs16x16WithTheDocumentedOrder) {
  const GridCase grid = GetParam();
  const ImportedMesh m = importWithAssimp(kMeshes / grid.file);
  ASSERT_EQ(m.meshCount, 1);
  ASSERT_EQ(m.positions.size(), 256u);
  ASSERT_EQ(m.faces.size(), 2u * 15 * 15);
  const double half = 7.5 * grid.spacing;
  const std::vector<int> order = documentedGridImportOrder();
  for (int a = 0; a < 256; ++a) {
    const int row = order[a] / 16, col = order[a] % 16;
    EXPECT_NEAR(m.positions[a].x, -half + col * grid.spacing, kFileRounding)
        << "assimp vertex " << a;
    EXPECT_EQ(m.positions[a].y, 0.0f) << "assimp vertex " << a;
    EXPECT_NEAR(m.positions[a].z, -half + row * grid.spacing, kFileRounding)
        << "assimp vertex " << a;
    // uv survive unflipped: u along the columns, v = 1 on row 0 (the far edge, z < 0).
    EXPECT_NEAR(m.uvs[a].x, col / 15.0, kFileRounding) << "assimp vertex " << a;
    EXPECT_NEAR(m.uvs[a].y, 1.0 - row / 15.0, kFileRounding) << "assimp vertex " << a;
  }
}

TEST_P(GridMesh, SortingByZThenXGivesRowMajorNumbering) {
  const GridCase grid = GetParam();
  const std::vector<aiVector3D> sorted = rowMajor(importWithAssimp(kMeshes / grid.file));
  const double half = 7.5 * grid.spacing;
  for (int i = 0; i < 256; ++i) {
    EXPECT_NEAR(sorted[i].x, -half + (i % 16) * grid.spacing, kFileRounding) << "vertex " << i;
    EXPECT_NEAR(sorted[i].z, -half + (i / 16) * grid.spacing, kFileRounding) << "vertex " << i;
  }
}

TEST_P(GridMesh, FacesAndNormalsPointUp) {
  const ImportedMesh m = importWithAssimp(kMeshes / GetParam().file);
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    ASSERT_GT(faceNormal(m, f).y, 0.0f) << "face " << f << " winds clockwise seen from +y";
  }
  if (fs::path(GetParam().file).extension() == ".ase") {  // assimp makes ASE normals, not OBJ's
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (const aiVector3D& n : m.normals) EXPECT_NEAR(n.y, 1.0, 1e-5);
  }
  // A grid has one spring per edge: 15*16 rows + 15*16 columns + 15*15 diagonals.
  EXPECT_EQ(countEdges(m).undirected.size(), 2u * 15 * 16 + 15 * 15);
}

INSTANTIATE_TEST_SUITE_P(Grids, GridMesh,
                         ::testing::Values(GridCase{"water_grid.ase", 10.0},
                                           GridCase{"cloth_grid.ase", 100.0 / 15.0},
                                           GridCase{"water_grid.obj", 10.0}));

TEST(GridMesh, ThesisBlockedIndicesAreTheBorderAndTheEdge) {
  const std::vector<aiVector3D> water = rowMajor(importWithAssimp(kMeshes / "water_grid.ase"));
  std::set<int> border;
  for (int i = 0; i < 16; ++i) border.insert({i, 16 * i, 16 * i + 15, i + 240});
  for (int i = 0; i < 256; ++i) {
    const bool onBorder = std::fabs(water[i].x) > 74.9f || std::fabs(water[i].z) > 74.9f;
    EXPECT_EQ(border.count(i) == 1, onBorder) << "water vertex " << i;
  }
  // Particle 135, which the water demo pulls up, is next to the centre.
  EXPECT_EQ(water[135], aiVector3D(-5, 0, 5));
  // Cloth particles 1..14 are the edge z = -50 without its two corners.
  const std::vector<aiVector3D> cloth = rowMajor(importWithAssimp(kMeshes / "cloth_grid.ase"));
  for (int i = 0; i < 256; ++i) {
    const bool pinned = i >= 1 && i <= 14;
    const bool onEdgeInside = cloth[i].z < -49.9f && std::fabs(cloth[i].x) < 49.9f;
    EXPECT_EQ(pinned, onEdgeInside) << "cloth vertex " << i;
  }
}

TEST(AseImport, FileHoldsYUpCoordinatesAndAssimpAddsARootRotation) {
  // The files hold OpenSIM's y-up coordinates, as the thesis used them. Assimp's ASE importer
  // still puts 3ds Max's z-up to y-up turn, (x, y, z) -> (x, z, -y), on the root node: a loader
  // that applied it would stand the grids up in the plane z = 0, so it must skip it.
  const ImportedMesh m = importWithAssimp(kMeshes / "water_grid.ase");
  EXPECT_EQ(m.rootTransform, aiMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1));
  for (const aiVector3D& p : m.rawPositions) EXPECT_EQ(p.y, 0.0f);
  const ImportedMesh obj = importWithAssimp(kMeshes / "water_grid.obj");
  EXPECT_TRUE(obj.rootTransform.IsIdentity());
}

TEST(GeosphereMesh, IsAClosedIcosphereOfRadius50) {
  const ImportedMesh m = importWithAssimp(kMeshes / "geosphere.ase");
  ASSERT_EQ(m.meshCount, 1);
  EXPECT_EQ(m.faces.size(), 320u);
  // Texture seams split some vertices on import; welding by position restores 10*4^2 + 2.
  EXPECT_GT(m.positions.size(), 162u);
  const ImportedMesh welded = weldByPosition(m);
  ASSERT_EQ(welded.positions.size(), 162u);
  for (const aiVector3D& p : welded.positions) EXPECT_NEAR(p.Length(), 50.0, 2 * kFileRounding);
  expectClosedOrientedSurface(welded);
}

TEST(GeosphereMesh, SphericalUvWithoutSmearedSeamFaces) {
  const ImportedMesh m = importWithAssimp(kMeshes / "geosphere.ase");
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const aiVector3D p = m.positions[i] / 50.0f;
    EXPECT_NEAR(m.uvs[i].y, 0.5 + std::asin(std::clamp(p.y, -1.0f, 1.0f)) / std::numbers::pi, 1e-3)
        << "vertex " << i;
    if (std::fabs(p.y) > 0.9999f) continue;  // a pole has no longitude
    const double u = 0.5 + std::atan2(p.x, p.z) / (2 * std::numbers::pi);
    const double du = m.uvs[i].x - u;
    EXPECT_NEAR(du - std::round(du), 0.0, 1e-3) << "vertex " << i << ": u off modulo 1";
  }
  // Neighbouring corners are at most a fifth of a turn apart (the pole's five neighbours are
  // 72 degrees apart); a face whose u span is larger was smeared across the seam.
  for (const auto& f : m.faces) {
    const auto [lo, hi] = std::minmax({m.uvs[f[0]].x, m.uvs[f[1]].x, m.uvs[f[2]].x});
    EXPECT_LE(hi - lo, 0.2f + 1e-3f) << "a face spans the texture across the seam";
  }
}

TEST(CubeMesh, IsAWeldedSubdividedCubeOfEdge100) {
  const ImportedMesh m = importWithAssimp(kMeshes / "cube.ase");
  ASSERT_EQ(m.meshCount, 1);
  constexpr int n = 16;
  EXPECT_EQ(m.faces.size(), 6u * n * n * 2);
  const ImportedMesh welded = weldByPosition(m);
  ASSERT_EQ(welded.positions.size(), 6u * n * n + 2);
  for (const aiVector3D& p : welded.positions) {
    const double extent = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    EXPECT_NEAR(extent, 50.0, kFileRounding) << "a vertex is off the cube's surface";
    for (float c : {p.x, p.y, p.z}) {
      const double cells = (c + 50.0) / (100.0 / n);
      EXPECT_NEAR(cells, std::round(cells), 1e-4) << "a vertex is off the 16x16 lattice";
    }
  }
  expectClosedOrientedSurface(welded);
  // One spring per unique edge: E = 3F/2 on a closed triangle mesh.
  EXPECT_EQ(countEdges(welded).undirected.size(), 6u * n * n * 3);
}

TEST(CubeMesh, EachFaceHasItsOwnUnitUvSquare) {
  const ImportedMesh m = importWithAssimp(kMeshes / "cube.ase");
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      const aiVector3D& uv = m.uvs[f[k]];
      ASSERT_GE(uv.x, -1e-6f);
      ASSERT_LE(uv.x, 1 + 1e-6f);
      ASSERT_GE(uv.y, -1e-6f);
      ASSERT_LE(uv.y, 1 + 1e-6f);
    }
    // Each triangle is half a cell: its uv spans exactly one 1/16 step each way.
    const auto [ulo, uhi] = std::minmax({m.uvs[f[0]].x, m.uvs[f[1]].x, m.uvs[f[2]].x});
    const auto [vlo, vhi] = std::minmax({m.uvs[f[0]].y, m.uvs[f[1]].y, m.uvs[f[2]].y});
    EXPECT_NEAR(uhi - ulo, 1.0 / 16, kFileRounding);
    EXPECT_NEAR(vhi - vlo, 1.0 / 16, kFileRounding);
  }
}

}  // namespace
