// Renumbering the welded vertices of a loaded mesh (see VertexOrder in io/mesh_io.h).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/mesh.h"

namespace opensim::io::detail {

// The most vertices a mesh file may list (a 4096 x 4096 grid), so a bad count or index is an
// error, not an allocation of gigabytes.
inline constexpr long kMaxMeshVertices = 1L << 24;

// Throws MeshLoadError "mesh file 'PATH' line LINE: WHAT".
[[noreturn]] void failAt(const std::filesystem::path& path, long line, const std::string& what);

// The positions of the file's own vertex list, in file order: ASE *MESH_VERTEX lines
// (objects concatenated in file order) or OBJ "v" lines. Empty for other formats. Throws
// MeshLoadError naming the file and line for a non-finite coordinate, an index past its
// object's *MESH_NUMVERTEX, or more than kMaxMeshVertices vertices.
std::vector<Eigen::Vector3d> fileVertexList(const std::filesystem::path& path);

// Renumbers `mesh` so that vertex i is file vertex i: every welded vertex is matched to the
// first file vertex within `tolerance`; file vertices no face uses are added unconnected.
// Throws MeshLoadError (naming `path`) when a vertex matches none.
void applyFileOrder(sim::Mesh& mesh, const std::vector<Eigen::Vector3d>& fileVertices,
                    const std::filesystem::path& path);

// Renumbers `mesh` row-major over (z, x); rows of equal z within 1e-6 of the mesh's size.
void applyRowMajorZX(sim::Mesh& mesh);

// Renumbers by newIndex[old] (a permutation of 0..n-1 into 0..count-1, count >= n).
void renumber(sim::Mesh& mesh, const std::vector<int>& newIndex, int count);

}  // namespace opensim::io::detail
