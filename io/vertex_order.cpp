#include "io/vertex_order.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>

#include "io/mesh_io.h"

namespace opensim::io::detail {

void failAt(const std::filesystem::path& path, long line, const std::string& what) {
  throw MeshLoadError("mesh file '" + path.string() + "' line " + std::to_string(line) + ": " +
                      what);
}

namespace {

void requireFinite(const std::filesystem::path& path, long line, const Eigen::Vector3d& p) {
  if (!p.allFinite()) failAt(path, line, "vertex coordinates must be finite numbers");
}

// Each object's *MESH_NUMVERTEX bounds its *MESH_VERTEX indices, and kMaxMeshVertices bounds
// the count, so a bad index costs an error, not gigabytes.
std::vector<Eigen::Vector3d> aseVertices(std::istream& in, const std::filesystem::path& path) {
  std::vector<Eigen::Vector3d> all, object;
  long declared = -1, lineNumber = 0;
  const auto flush = [&] {
    all.insert(all.end(), object.begin(), object.end());
    object.clear();
    declared = -1;
  };
  std::string line, token;
  while (std::getline(in, line)) {
    ++lineNumber;
    std::istringstream words(line);
    if (!(words >> token)) continue;
    if (token == "*GEOMOBJECT") {
      flush();
    } else if (token == "*MESH_NUMVERTEX") {
      long n = -1;
      if (!(words >> n) || n < 0 || n > kMaxMeshVertices ||
          static_cast<long>(all.size()) + n > kMaxMeshVertices)
        failAt(path, lineNumber,
               "*MESH_NUMVERTEX must be a count from 0 to " + std::to_string(kMaxMeshVertices) +
                   " in all");
      declared = n;
    } else if (token == "*MESH_VERTEX") {  // "*MESH_VERTEX i x y z", i within its object
      long index = -1;
      double x = 0, y = 0, z = 0;
      if (!(words >> index >> x >> y >> z) || index < 0)
        failAt(path, lineNumber,
               "expected '*MESH_VERTEX index x y z' with an index >= 0 and "
               "finite numbers");
      const long bound = declared >= 0 ? declared : kMaxMeshVertices;
      if (index >= bound)
        failAt(
            path, lineNumber,
            "*MESH_VERTEX index " + std::to_string(index) +
                (declared >= 0 ? " is past the object's *MESH_NUMVERTEX " + std::to_string(declared)
                               : " is over the limit of " + std::to_string(kMaxMeshVertices)));
      requireFinite(path, lineNumber, Eigen::Vector3d(x, y, z));
      if (static_cast<size_t>(index) >= object.size())
        object.resize(static_cast<size_t>(index) + 1, Eigen::Vector3d::Constant(NAN));
      object[static_cast<size_t>(index)] = Eigen::Vector3d(x, y, z);
    }
  }
  flush();
  return all;
}

std::vector<Eigen::Vector3d> objVertices(std::istream& in, const std::filesystem::path& path) {
  std::vector<Eigen::Vector3d> all;
  std::string line, token;
  long lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    std::istringstream words(line);
    double x = 0, y = 0, z = 0;
    if ((words >> token) && token == "v" && (words >> x >> y >> z)) {
      requireFinite(path, lineNumber, Eigen::Vector3d(x, y, z));
      if (static_cast<long>(all.size()) >= kMaxMeshVertices)
        failAt(path, lineNumber, "more than " + std::to_string(kMaxMeshVertices) + " vertices");
      all.emplace_back(x, y, z);
    }
  }
  return all;
}

double meshSize(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return points.empty() ? 0.0 : (hi - lo).norm();
}

}  // namespace

std::vector<Eigen::Vector3d> fileVertexList(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw MeshLoadError("cannot open mesh file '" + path.string() + "' to read its vertex list");
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ase") return aseVertices(in, path);
  if (ext == ".obj") return objVertices(in, path);
  return {};
}

void renumber(sim::Mesh& mesh, const std::vector<int>& newIndex, int count) {
  std::vector<Eigen::Vector3d> vertices(static_cast<size_t>(count), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector2d> uvs(mesh.uvs.empty() ? 0 : static_cast<size_t>(count),
                                   Eigen::Vector2d::Zero());
  for (size_t old = 0; old < newIndex.size(); ++old) {
    vertices[newIndex[old]] = mesh.vertices[old];
    if (!uvs.empty()) uvs[newIndex[old]] = mesh.uvs[old];
  }
  for (auto& tri : mesh.triangles)
    for (int& v : tri) v = newIndex[v];
  mesh.vertices = std::move(vertices);
  mesh.uvs = std::move(uvs);
}

void applyFileOrder(sim::Mesh& mesh, const std::vector<Eigen::Vector3d>& fileVertices,
                    const std::filesystem::path& path) {
  // assimp keeps positions as float and re-applies node transforms: match within a
  // tolerance well above float rounding and far below any vertex spacing.
  const double tolerance = 1e-5 * std::max(1.0, meshSize(fileVertices));
  std::vector<int> byX(fileVertices.size());
  std::iota(byX.begin(), byX.end(), 0);
  std::erase_if(byX, [&](int f) { return !fileVertices[f].allFinite(); });
  std::sort(byX.begin(), byX.end(), [&](int a, int b) {
    return fileVertices[a].x() < fileVertices[b].x() ||
           (fileVertices[a].x() == fileVertices[b].x() && a < b);
  });
  std::vector<int> newIndex(mesh.vertices.size());
  std::vector<char> used(fileVertices.size(), 0);
  for (size_t w = 0; w < mesh.vertices.size(); ++w) {
    const Eigen::Vector3d& p = mesh.vertices[w];
    auto it = std::lower_bound(byX.begin(), byX.end(), p.x() - tolerance,
                               [&](int f, double x) { return fileVertices[f].x() < x; });
    int best = -1;
    for (; it != byX.end() && fileVertices[*it].x() <= p.x() + tolerance; ++it) {
      if ((fileVertices[*it] - p).cwiseAbs().maxCoeff() <= tolerance && (best < 0 || *it < best))
        best = *it;
    }
    if (best < 0 || used[best]) {
      std::ostringstream msg;
      msg << "mesh file '" << path.string() << "': vertex (" << p.transpose()
          << ") that assimp read "
          << (best < 0 ? "matches no entry" : "matches an entry already used")
          << " of the file's vertex list; load it with VertexOrder::FirstUse or RowMajorZX";
      throw MeshLoadError(msg.str());
    }
    used[best] = 1;
    newIndex[w] = best;
  }
  const int count = static_cast<int>(fileVertices.size());
  renumber(mesh, newIndex, count);
  // Vertices no face uses keep their file position (as unconnected vertices).
  for (int f = 0; f < count; ++f)
    if (!used[f] && fileVertices[f].allFinite()) mesh.vertices[f] = fileVertices[f];
  // Matched vertices take the file's exact (double) coordinates rather than assimp's floats.
  for (int f = 0; f < count; ++f)
    if (used[f]) mesh.vertices[f] = fileVertices[f];
}

void applyRowMajorZX(sim::Mesh& mesh) {
  const int n = mesh.vertexCount();
  const double tolerance = 1e-6 * meshSize(mesh.vertices);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto& v = mesh.vertices;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return v[a].z() < v[b].z(); });
  // Rows: runs whose z stays within tolerance of the run's first z; each sorted by x.
  for (size_t start = 0; start < order.size();) {
    size_t end = start + 1;
    while (end < order.size() && v[order[end]].z() - v[order[start]].z() <= tolerance) ++end;
    std::stable_sort(order.begin() + static_cast<long>(start),
                     order.begin() + static_cast<long>(end),
                     [&](int a, int b) { return v[a].x() < v[b].x(); });
    start = end;
  }
  std::vector<int> newIndex(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) newIndex[order[i]] = i;
  renumber(mesh, newIndex, n);
}

}  // namespace opensim::io::detail
