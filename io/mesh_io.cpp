#include "io/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <fstream>
#include <map>
#include <string>

#include "io/ase_structure.h"
#include "io/vertex_order.h"

namespace opensim::io {
namespace {

std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  return out;
}

// Welds by exact position: one vertex (one particle) per distinct position, numbered by
// first use of the faces, keeping the uv of that first use.
class Welder {
 public:
  explicit Welder(sim::Mesh& mesh) : mesh_(mesh) {}
  void addMesh(const aiMesh& in, const Eigen::Matrix4d& toWorld) {
    const bool hasUv = in.HasTextureCoords(0);
    if (hasUv) anyUv_ = true;
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not triangles
      std::array<int, 3> tri{};
      for (int c = 0; c < 3; ++c) {
        const unsigned k = face.mIndices[c];
        const aiVector3D& p = in.mVertices[k];
        const Eigen::Vector4d world = toWorld * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
        const Eigen::Vector2d uv =
            hasUv ? Eigen::Vector2d(in.mTextureCoords[0][k].x, in.mTextureCoords[0][k].y)
                  : Eigen::Vector2d::Zero();
        tri[c] = index(world.head<3>(), uv);
      }
      // Welding can collapse a sliver's corners into one vertex: not a triangle any more.
      if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) mesh_.triangles.push_back(tri);
    }
  }
  void finish() {
    if (!anyUv_) mesh_.uvs.clear();
  }

 private:
  int index(const Eigen::Vector3d& p, const Eigen::Vector2d& uv) {
    const auto [it, inserted] = ids_.try_emplace({p.x(), p.y(), p.z()}, mesh_.vertexCount());
    if (inserted) {
      mesh_.vertices.push_back(p);
      mesh_.uvs.push_back(uv);
    }
    return it->second;
  }
  sim::Mesh& mesh_;
  std::map<std::array<double, 3>, int> ids_;
  bool anyUv_ = false;
};

void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             Welder& welder, bool skipThisTransform = false) {
  const Eigen::Matrix4d toWorld =
      skipThisTransform ? parent : Eigen::Matrix4d(parent * toEigen(node.mTransformation));
  for (unsigned m = 0; m < node.mNumMeshes; ++m)
    welder.addMesh(*scene.mMeshes[node.mMeshes[m]], toWorld);
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect(scene, *node.mChildren[c], toWorld, welder);
}

}  // namespace

sim::Mesh loadMesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw MeshLoadError("mesh file " + quoted(path) + " does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw MeshLoadError("mesh file " + quoted(path) + " is a directory, not a file");

  const std::string ext = lowerExtension(path);
  if (ext == ".ase") {  // assimp's ASE importer trusts counts and indices (ase_structure.h)
    std::ifstream in(path);
    detail::checkAseStructure(in, path);
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw MeshLoadError("cannot read mesh file " + quoted(path) +
                        ": assimp says: " + importer.GetErrorString());
  }
  sim::Mesh mesh;
  Welder welder(mesh);
  // Assimp's ASE root node turns 3ds Max's Z-up into Y-up. The thesis used the file's
  // coordinates as they are (and so do the demos' assets): drop that rotation only.
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), welder, ext == ".ase");
  welder.finish();
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite())
      throw MeshLoadError("mesh file " + quoted(path) + ": vertex " + std::to_string(i) +
                          " has a coordinate that is not a finite number");
  }
  if (static_cast<long>(mesh.vertices.size()) > detail::kMaxMeshVertices)
    throw MeshLoadError("mesh file " + quoted(path) + ": more than " +
                        std::to_string(detail::kMaxMeshVertices) + " vertices");
  if (mesh.triangles.empty()) {
    throw MeshLoadError("mesh file " + quoted(path) + " is not a triangle mesh: assimp read " +
                        std::to_string(scene->mNumMeshes) +
                        " mesh(es) but no face with three distinct vertices");
  }

  const bool listed = ext == ".ase" || ext == ".obj";
  const VertexOrder order =
      options.order.value_or(listed ? VertexOrder::File : VertexOrder::FirstUse);
  switch (order) {
    case VertexOrder::File:
      if (!listed) {
        throw MeshLoadError("mesh file " + quoted(path) +
                            ": VertexOrder::File reads the vertex list of .ase and .obj files "
                            "only; use FirstUse or RowMajorZX");
      }
      detail::applyFileOrder(mesh, detail::fileVertexList(path), path);
      break;
    case VertexOrder::RowMajorZX:
      detail::applyRowMajorZX(mesh);
      break;
    case VertexOrder::FirstUse:
      break;
  }
  mesh.validate();
  return mesh;
}

}  // namespace opensim::io
