// A mesh as assimp hands it to a loader: aiImportFile with Triangulate | JoinIdenticalVertices,
// the transforms of the nodes below the root applied (not the root's own: for ASE it is
// assimp's 3ds Max z-up to y-up rotation, which io::loadMesh skips too, since the files hold
// OpenSIM's y-up coordinates), meshes concatenated; and the same welded by position.
#pragma once

#include <assimp/matrix4x4.h>
#include <assimp/vector3.h>

#include <array>
#include <assimp/matrix4x4.inl>  // the operators (dot as *, / by a scalar) live in the .inl files
#include <assimp/vector3.inl>
#include <filesystem>
#include <vector>

namespace opensim::assets::testing {

struct ImportedMesh {
  std::vector<aiVector3D> positions;     // node transforms applied
  std::vector<aiVector3D> normals;       // rotated with the nodes; empty when assimp made none
  std::vector<aiVector3D> uvs;           // channel 0, (u, v, 0)
  std::vector<aiVector3D> rawPositions;  // as stored in the aiMesh, before any node transform
  std::vector<std::array<int, 3>> faces;
  int meshCount = 0;
  aiMatrix4x4 rootTransform;  // reported, not applied
};

// Throws std::runtime_error with assimp's reason when the file does not import.
ImportedMesh importWithAssimp(const std::filesystem::path& path);

// Merges vertices with bit-identical positions (first use keeps its index and uv); faces are
// rewritten to the welded indices.
ImportedMesh weldByPosition(const ImportedMesh& mesh);

// Face normal (unnormalised) and centroid of face f.
aiVector3D faceNormal(const ImportedMesh& mesh, int f);
aiVector3D faceCentroid(const ImportedMesh& mesh, int f);

}  // namespace opensim::assets::testing
