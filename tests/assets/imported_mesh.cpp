#include "tests/assets/imported_mesh.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <map>
#include <stdexcept>
#include <tuple>

namespace opensim::assets::testing {
namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             ImportedMesh& out) {
  const aiMatrix4x4 global = node == scene->mRootNode ? parent : parent * node->mTransformation;
  aiMatrix3x3 rotation(global);
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out.positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      out.rawPositions.push_back(mesh->mVertices[v]);
      out.positions.push_back(global * mesh->mVertices[v]);
      if (mesh->HasNormals()) out.normals.push_back(rotation * mesh->mNormals[v]);
      out.uvs.push_back(mesh->HasTextureCoords(0) ? mesh->mTextureCoords[0][v] : aiVector3D());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not triangles
      out.faces.push_back({base + static_cast<int>(face.mIndices[0]),
                           base + static_cast<int>(face.mIndices[1]),
                           base + static_cast<int>(face.mIndices[2])});
    }
    ++out.meshCount;
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], global, out);
}

}  // namespace

ImportedMesh importWithAssimp(const std::filesystem::path& path) {
  const aiScene* scene =
      aiImportFile(path.c_str(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) {
    throw std::runtime_error(path.string() + ": assimp cannot import it: " + aiGetErrorString());
  }
  ImportedMesh out;
  out.rootTransform = scene->mRootNode->mTransformation;
  collect(scene, scene->mRootNode, aiMatrix4x4(), out);
  aiReleaseImport(scene);
  return out;
}

ImportedMesh weldByPosition(const ImportedMesh& mesh) {
  ImportedMesh out;
  out.meshCount = mesh.meshCount;
  out.rootTransform = mesh.rootTransform;
  std::map<std::tuple<float, float, float>, int> indexOf;  // -0 and +0 compare equal here
  std::vector<int> remap(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const aiVector3D& p = mesh.positions[i];
    const auto [it, inserted] =
        indexOf.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<int>(out.positions.size()));
    if (inserted) {
      out.positions.push_back(p);
      out.rawPositions.push_back(mesh.rawPositions[i]);
      out.uvs.push_back(mesh.uvs[i]);
      if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[i]);
    }
    remap[i] = it->second;
  }
  for (const auto& f : mesh.faces) out.faces.push_back({remap[f[0]], remap[f[1]], remap[f[2]]});
  return out;
}

aiVector3D faceNormal(const ImportedMesh& mesh, int f) {
  const auto& idx = mesh.faces[f];
  const aiVector3D a = mesh.positions[idx[0]], b = mesh.positions[idx[1]],
                   c = mesh.positions[idx[2]];
  return (b - a) ^ (c - a);
}

aiVector3D faceCentroid(const ImportedMesh& mesh, int f) {
  const auto& idx = mesh.faces[f];
  return (mesh.positions[idx[0]] + mesh.positions[idx[1]] + mesh.positions[idx[2]]) / 3.0f;
}

}  // namespace opensim::assets::testing
