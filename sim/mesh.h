// A triangle mesh: vertices, one texture coordinate per vertex, triangles as vertex
// indices (thesis 4, Mesh / MeshFace). Files are read by io/ (assimp); sim/ has no I/O.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace opensim::sim {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector2d> uvs;  // empty, or one per vertex
  std::vector<std::array<int, 3>> triangles;

  int vertexCount() const { return static_cast<int>(vertices.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }

  // One unit normal per triangle, (v1 - v0) x (v2 - v0) normalised (zero if degenerate).
  std::vector<Eigen::Vector3d> flatNormals() const;
  // One unit normal per vertex: the area-weighted mean of its triangles' normals.
  std::vector<Eigen::Vector3d> smoothNormals() const;
  // Each undirected edge once, as (a, b) with a < b, sorted.
  std::vector<std::array<int, 2>> uniqueEdges() const;

  // Applies m to every vertex (the thesis's mesh *= matrix).
  void transform(const Eigen::Affine3d& m);
  Mesh& operator*=(const Eigen::Affine3d& m) {
    transform(m);
    return *this;
  }

  // Throws std::invalid_argument naming the first bad triangle (index out of range or
  // repeated) or a uv count that is neither 0 nor the vertex count.
  void validate() const;
};

// A flat grid in the xz plane (y = 0) of columns x rows vertices, spacing `spacing`,
// numbered row-major: vertex (row, col) = row * columns + col at (col, 0, row) * spacing,
// uv = (col/(columns-1), row/(rows-1)); two triangles per cell. Throws for fewer than 2
// columns or rows or a spacing that is not finite and > 0.
Mesh gridMesh(int columns, int rows, double spacing);

}  // namespace opensim::sim
