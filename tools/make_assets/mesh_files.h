// Writes TriMesh as 3ds Max ASCII export (ASE, the thesis's mesh format) and as Wavefront OBJ.
#pragma once

#include <filesystem>
#include <string>

#include "tools/make_assets/meshes.h"

namespace opensim::assets {

// The texture a mesh's material names, relative to the mesh file (assimp reports it as the
// material's diffuse texture; the demos choose their textures themselves).
struct MeshMaterial {
  std::string name;
  std::string diffuseBitmap;  // e.g. "../textures/water.png"
};

// ASE text: one GEOMOBJECT with an identity NODE_TM, its vertex, face, texture-vertex and
// texture-face lists, smoothing group 1 everywhere and material 0. Vertices are written in
// OpenSIM's axes (y up), as the thesis used its files' coordinates. Assimp's ASE importer puts
// a 3ds Max z-up to y-up rotation on the scene's root node; loaders must skip that one node
// transform (io::loadMesh does) to get these coordinates back.
std::string toAse(const TriMesh& mesh, const MeshMaterial& material, const std::string& comment);

// OBJ text: v, vt and f v/vt lines, 1-based, the same vertex order as the TriMesh.
std::string toObj(const TriMesh& mesh, const std::string& comment);

}  // namespace opensim::assets
