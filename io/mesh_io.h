// Mesh files through assimp (ASE as the thesis used, OBJ, and whatever else assimp reads).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "sim/mesh.h"

namespace opensim::io {

// The file is missing, unreadable, or holds no triangles; what() names the file and, where
// there is one, assimp's reason.
class MeshLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How the welded vertices are numbered. Assimp splits ASE files into 3 vertices per face
// and renumbers OBJ vertices by first use, so the thesis's indices (water demo: border
// i, 16i, 16i+15, i+240; particle 135) need one of the orders below.
enum class VertexOrder {
  // The order of the file's own vertex list (ASE *MESH_VERTEX, OBJ "v" lines): vertex i
  // of the mesh is vertex i of the file (vertices no face uses are kept). Falls back to
  // nothing: a file whose list cannot be matched throws MeshLoadError. ASE and OBJ only.
  File,
  // Whatever order assimp gives after welding (first use by the faces).
  FirstUse,
  // Row-major over (z, x): vertices sorted into rows of equal z (within 1e-6 of the mesh's
  // size), rows by increasing z, each row by increasing x. For a grid in the xz plane this
  // gives i = row * columns + col regardless of the file's order.
  RowMajorZX,
};

struct MeshLoadOptions {
  // File for .ase and .obj, FirstUse for other formats.
  std::optional<VertexOrder> order;
};

// Loads every triangle of every mesh in the file (node transforms applied; for ASE in the
// file's own axes, without the Z-up to Y-up rotation assimp adds at the root), welded by
// position so that each position is one vertex (one particle); a welded vertex keeps the
// texture coordinate of its first use. uvs are empty when the file has none.
sim::Mesh loadMesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});

}  // namespace opensim::io
