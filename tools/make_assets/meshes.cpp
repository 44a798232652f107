#include "tools/make_assets/meshes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace opensim::assets {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 scaled(const Vec3& v, double s) {
  return {v[0] * s, v[1] * s, v[2] * s};
}

Vec3 normalized(const Vec3& v) {
  return scaled(v, 1.0 / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
}

// Adds a texture vertex once: faces that share a (u, v) share its index, as 3ds Max does.
int addTexCoord(TriMesh& mesh, std::map<std::pair<double, double>, int>& known, double u,
                double v) {
  const auto [it, inserted] = known.emplace(std::make_pair(u, v), 0);
  if (inserted) {
    it->second = static_cast<int>(mesh.texCoords.size());
    mesh.texCoords.push_back({u, v});
  }
  return it->second;
}

}  // namespace

TriMesh makeGrid(const std::string& name, int side, double spacing) {
  if (side < 2 || !(spacing > 0)) {
    throw std::invalid_argument("makeGrid: need side >= 2 and spacing > 0, got side " +
                                std::to_string(side) + ", spacing " + std::to_string(spacing));
  }
  TriMesh mesh;
  mesh.name = name;
  const double half = 0.5 * spacing * (side - 1);
  const double last = side - 1;
  for (int row = 0; row < side; ++row) {
    for (int col = 0; col < side; ++col) {
      mesh.vertices.push_back({col * spacing - half, 0.0, row * spacing - half});
      // Row 0 (the far edge, z < 0) gets v = 1, the top of the image, seen from +z.
      mesh.texCoords.push_back({col / last, (last - row) / last});
    }
  }
  // Cell (row, col): (r,c) (r+1,c) (r+1,c+1) and (r,c) (r+1,c+1) (r,c+1); both turn
  // counter-clockwise seen from +y. The shared diagonal is the hidden edge.
  for (int row = 0; row + 1 < side; ++row) {
    for (int col = 0; col + 1 < side; ++col) {
      const int a = row * side + col, b = a + side, c = b + 1, d = a + 1;
      mesh.faces.push_back({a, b, c});
      mesh.edgeVisible.push_back({true, true, false});
      mesh.faces.push_back({a, c, d});
      mesh.edgeVisible.push_back({false, true, true});
    }
  }
  mesh.texFaces = mesh.faces;  // one texture vertex per position
  return mesh;
}

TriMesh makeGeosphere(int subdivisions, double radius) {
  if (subdivisions < 0 || subdivisions > 5 || !(radius > 0)) {
    throw std::invalid_argument("makeGeosphere: need 0 <= subdivisions <= 5 and radius > 0, got " +
                                std::to_string(subdivisions) + ", " + std::to_string(radius));
  }
  const double phi = std::numbers::phi;
  std::vector<Vec3> unit = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                            {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                            {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  // Turn the icosahedron about x so that vertices 5 and 6, (0, +-1, +-phi), sit on the poles
  // (as 3ds Max's geosphere has them): then no face straddles a pole, where spherical uv would
  // smear, and the pole faces get a clean u from their other two corners.
  const double tilt = std::atan2(phi, 1.0);
  for (Vec3& v : unit) {
    v = normalized(v);
    v = {v[0], v[1] * std::cos(tilt) + v[2] * std::sin(tilt),
         -v[1] * std::sin(tilt) + v[2] * std::cos(tilt)};
  }
  unit[5] = {0, 1, 0};  // exactly, not 1 - 1e-16: the uv code below tests for the poles
  unit[6] = {0, -1, 0};
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoints;  // keyed by (lower, higher) vertex index
    auto midpoint = [&](int i, int j) {
      const auto key = std::minmax(i, j);
      const auto [it, inserted] = midpoints.emplace(key, 0);
      if (inserted) {
        it->second = static_cast<int>(unit.size());
        const Vec3& p = unit[i];
        const Vec3& q = unit[j];
        unit.push_back(normalized({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      }
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }

  TriMesh mesh;
  mesh.name = "geosphere";
  for (const Vec3& v : unit) mesh.vertices.push_back(scaled(v, radius));
  mesh.faces = faces;
  std::map<std::pair<double, double>, int> known;
  for (const auto& f : faces) {
    std::array<double, 3> u{}, v{};
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = unit[f[k]];
      u[k] = 0.5 + std::atan2(p[0], p[2]) / (2 * std::numbers::pi);  // 0..1 around the y axis
      v[k] = 0.5 + std::asin(p[1]) / std::numbers::pi;               // 0 south pole, 1 north
    }
    // A face straddling the seam (u jumps from ~1 to ~0) takes its low corners past 1 instead;
    // the texture repeats, so they land on the same texels without a band of squeezed texture.
    const auto atPole = [&](int k) { return std::fabs(unit[f[k]][1]) == 1.0; };
    double lo = 2, hi = -1;
    for (int k = 0; k < 3; ++k) {
      if (!atPole(k)) lo = std::min(lo, u[k]), hi = std::max(hi, u[k]);
    }
    if (hi - lo > 0.5) {
      for (double& uk : u) uk += (uk < 0.5) ? 1.0 : 0.0;
    }
    // A pole has no longitude: give it the mean u of the face's other corners.
    for (int k = 0; k < 3; ++k) {
      if (atPole(k)) u[k] = 0.5 * (u[(k + 1) % 3] + u[(k + 2) % 3]);
    }
    std::array<int, 3> tf{};
    for (int k = 0; k < 3; ++k) tf[k] = addTexCoord(mesh, known, u[k], v[k]);
    mesh.texFaces.push_back(tf);
    mesh.edgeVisible.push_back({true, true, true});
  }
  return mesh;
}

TriMesh makeSubdividedCube(int n, double edge) {
  if (n < 1 || n % 2 != 0 || !(edge > 0)) {
    throw std::invalid_argument("makeSubdividedCube: need an even n >= 2 and edge > 0, got n " +
                                std::to_string(n) + ", edge " + std::to_string(edge));
  }
  // Each face: outward normal, and tangents t, b with t x b = normal (so cells built
  // counter-clockwise in (t, b) face outwards). uv follows (t, b): upright seen from outside.
  struct Face {
    std::array<int, 3> normal, t, b;
  };
  const std::array<Face, 6> cubeFaces = {{{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
                                          {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                          {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
                                          {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                          {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
                                          {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}}};
  TriMesh mesh;
  mesh.name = "cube";
  const int h = n / 2;
  const double step = edge / n;
  // Integer lattice points (each coordinate in -h..h) weld the faces exactly: a point on an edge
  // of the cube gets the same key from both faces that meet there.
  std::map<std::array<int, 3>, int> vertexAt;
  for (const Face& face : cubeFaces) {
    std::vector<int> index((n + 1) * (n + 1));
    std::vector<int> texIndex((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        std::array<int, 3> key{};
        for (int c = 0; c < 3; ++c) {
          key[c] = face.normal[c] * h + face.t[c] * (i - h) + face.b[c] * (j - h);
        }
        const auto [it, inserted] = vertexAt.emplace(key, static_cast<int>(mesh.vertices.size()));
        if (inserted) mesh.vertices.push_back({key[0] * step, key[1] * step, key[2] * step});
        index[j * (n + 1) + i] = it->second;
        texIndex[j * (n + 1) + i] = static_cast<int>(mesh.texCoords.size());
        mesh.texCoords.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n});
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int c00 = j * (n + 1) + i, c10 = c00 + 1, c01 = c00 + n + 1, c11 = c01 + 1;
        mesh.faces.push_back({index[c00], index[c10], index[c11]});
        mesh.texFaces.push_back({texIndex[c00], texIndex[c10], texIndex[c11]});
        mesh.edgeVisible.push_back({true, true, false});
        mesh.faces.push_back({index[c00], index[c11], index[c01]});
        mesh.texFaces.push_back({texIndex[c00], texIndex[c11], texIndex[c01]});
        mesh.edgeVisible.push_back({false, true, true});
      }
    }
  }
  return mesh;
}

}  // namespace opensim::assets
