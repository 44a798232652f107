// Procedural versions of the meshes the thesis loaded from 3ds Max ASE files: the water and
// cloth grids (plane.ase, planoRopa.ase), the fireball's geosphere (geoesfera.ase) and the
// subdivided cube of the reconstruction demo (cube.ase).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace opensim::assets {

// A triangle mesh as 3ds Max stores it: positions and texture vertices are separate lists, and
// each face indexes both (so a welded position can carry a different uv on each side of a seam).
struct TriMesh {
  std::string name;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<double, 2>> texCoords;  // (u, v), v up (OpenGL / 3ds Max convention)
  std::vector<std::array<int, 3>> faces;         // counter-clockwise seen from the outside
  std::vector<std::array<int, 3>> texFaces;      // one per face, into texCoords
  std::vector<std::array<bool, 3>> edgeVisible;  // AB, BC, CA; false for a quad's diagonal
};

// side x side vertices in the plane y = 0, centred at the origin, numbered row-major:
// vertex 16*row + col (for side 16) sits at (x0 + col*spacing, 0, z0 + row*spacing), so rows run
// along +z and columns along +x. Two triangles a cell, normals +y, uv = (col, side-1-row)/(side-1).
TriMesh makeGrid(const std::string& name, int side, double spacing);

// An icosahedron subdivided `subdivisions` times (each edge split in two every time), on a sphere
// of `radius` centred at the origin: 10*4^s + 2 vertices. Spherical uv (u from longitude, v from
// latitude), with seam-crossing faces given texture vertices past u = 1 so nothing smears.
TriMesh makeGeosphere(int subdivisions, double radius);

// A closed cube of edge `edge` centred at the origin, each face an n x n grid of quads split in two
// triangles. Vertices on the cube's edges and corners are shared between faces (6n^2 + 2 in all),
// so the surface is welded; each face has its own uv square (0..1), so the texture vertices are
// not.
TriMesh makeSubdividedCube(int n, double edge);

}  // namespace opensim::assets
