#include "sim/mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace opensim::sim {

std::vector<Eigen::Vector3d> Mesh::flatNormals() const {
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(triangles.size());
  for (const auto& t : triangles) {
    const Eigen::Vector3d n =
        (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    const double length = n.norm();
    normals.push_back(length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero());
  }
  return normals;
}

std::vector<Eigen::Vector3d> Mesh::smoothNormals() const {
  std::vector<Eigen::Vector3d> normals(vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : triangles) {
    // The unnormalised cross product is twice the area times the unit normal.
    const Eigen::Vector3d n =
        (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    for (int c = 0; c < 3; ++c) normals[t[c]] += n;
  }
  for (auto& n : normals) {
    const double length = n.norm();
    if (length > 0.0) n /= length;
  }
  return normals;
}

std::vector<std::array<int, 2>> Mesh::uniqueEdges() const {
  std::vector<std::array<int, 2>> edges;
  edges.reserve(triangles.size() * 3);
  for (const auto& t : triangles) {
    for (int c = 0; c < 3; ++c) {
      const int a = t[c], b = t[(c + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

void Mesh::transform(const Eigen::Affine3d& m) {
  for (auto& v : vertices) v = m * v;
}

void Mesh::validate() const {
  const int n = vertexCount();
  if (!uvs.empty() && static_cast<int>(uvs.size()) != n) {
    std::ostringstream msg;
    msg << "Mesh: " << uvs.size() << " texture coordinates for " << n
        << " vertices (need none or one per vertex)";
    throw std::invalid_argument(msg.str());
  }
  for (int t = 0; t < triangleCount(); ++t) {
    const auto& tri = triangles[t];
    for (int c = 0; c < 3; ++c) {
      if (tri[c] < 0 || tri[c] >= n) {
        std::ostringstream msg;
        msg << "Mesh: triangle " << t << " uses vertex " << tri[c] << ", but the mesh has " << n
            << " vertices";
        throw std::invalid_argument(msg.str());
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      std::ostringstream msg;
      msg << "Mesh: triangle " << t << " repeats a vertex (" << tri[0] << ", " << tri[1] << ", "
          << tri[2] << ")";
      throw std::invalid_argument(msg.str());
    }
  }
}

Mesh gridMesh(int columns, int rows, double spacing) {
  if (columns < 2 || rows < 2 || !(std::isfinite(spacing) && spacing > 0.0)) {
    std::ostringstream msg;
    msg << "gridMesh: needs at least 2 columns and 2 rows and a finite spacing > 0; got " << columns
        << " x " << rows << ", spacing " << spacing;
    throw std::invalid_argument(msg.str());
  }
  Mesh mesh;
  mesh.vertices.reserve(static_cast<size_t>(columns) * rows);
  mesh.uvs.reserve(mesh.vertices.capacity());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      mesh.vertices.emplace_back(c * spacing, 0.0, r * spacing);
      mesh.uvs.emplace_back(double(c) / (columns - 1), double(r) / (rows - 1));
    }
  }
  // Counter-clockwise seen from +y: normals point up.
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < columns; ++c) {
      const int a = r * columns + c, b = a + 1, d = a + columns, e = d + 1;
      mesh.triangles.push_back({a, d, b});
      mesh.triangles.push_back({b, d, e});
    }
  }
  return mesh;
}

}  // namespace opensim::sim
