#include "tools/make_assets/mesh_files.h"

#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace opensim::assets {
namespace {

// Four decimals, as 3ds Max writes them; "-0.0000" becomes "0.0000" so the text does not
// depend on the sign of a zero that rounding produced.
std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", x);
  std::string s = buf;
  if (s == "-0.0000") s = "0.0000";
  return s;
}

std::string triple(const std::array<double, 3>& v) {
  return num(v[0]) + "\t" + num(v[1]) + "\t" + num(v[2]);
}

void checkConsistent(const TriMesh& mesh) {
  const auto bad = [&](const std::string& what) {
    throw std::invalid_argument("mesh '" + mesh.name + "': " + what);
  };
  if (mesh.texFaces.size() != mesh.faces.size() || mesh.edgeVisible.size() != mesh.faces.size()) {
    bad("faces, texture faces and edge flags differ in count");
  }
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.faces[f][k] < 0 || mesh.faces[f][k] >= static_cast<int>(mesh.vertices.size()))
        bad("face " + std::to_string(f) + " indexes a missing vertex");
      if (mesh.texFaces[f][k] < 0 || mesh.texFaces[f][k] >= static_cast<int>(mesh.texCoords.size()))
        bad("texture face " + std::to_string(f) + " indexes a missing texture vertex");
    }
  }
}

}  // namespace

std::string toAse(const TriMesh& mesh, const MeshMaterial& material, const std::string& comment) {
  checkConsistent(mesh);
  std::string s;
  s += "*3DSMAX_ASCIIEXPORT\t200\n";
  s += "*COMMENT \"" + comment + "\"\n";
  s += "*SCENE {\n\t*SCENE_FILENAME \"" + mesh.name + ".max\"\n";
  s += "\t*SCENE_FIRSTFRAME 0\n\t*SCENE_LASTFRAME 0\n\t*SCENE_FRAMESPEED 30\n";
  s += "\t*SCENE_TICKSPERFRAME 160\n\t*SCENE_BACKGROUND_STATIC 0.0000\t0.0000\t0.0000\n";
  s += "\t*SCENE_AMBIENT_STATIC 0.0000\t0.0000\t0.0000\n}\n";
  s += "*MATERIAL_LIST {\n\t*MATERIAL_COUNT 1\n\t*MATERIAL 0 {\n";
  s += "\t\t*MATERIAL_NAME \"" + material.name + "\"\n\t\t*MATERIAL_CLASS \"Standard\"\n";
  s += "\t\t*MATERIAL_AMBIENT 0.2000\t0.2000\t0.2000\n";
  s += "\t\t*MATERIAL_DIFFUSE 1.0000\t1.0000\t1.0000\n";
  s += "\t\t*MATERIAL_SPECULAR 0.5000\t0.5000\t0.5000\n";
  s += "\t\t*MATERIAL_SHINE 0.2500\n\t\t*MATERIAL_SHINESTRENGTH 0.5000\n";
  s += "\t\t*MATERIAL_TRANSPARENCY 0.0000\n\t\t*MATERIAL_SHADING Blinn\n";
  if (!material.diffuseBitmap.empty()) {
    s += "\t\t*MAP_DIFFUSE {\n\t\t\t*MAP_NAME \"" + material.name + "\"\n";
    s += "\t\t\t*MAP_CLASS \"Bitmap\"\n\t\t\t*MAP_SUBNO 1\n\t\t\t*MAP_AMOUNT 1.0000\n";
    s += "\t\t\t*BITMAP \"" + material.diffuseBitmap + "\"\n\t\t\t*MAP_TYPE Screen\n";
    s += "\t\t\t*UVW_U_OFFSET 0.0000\n\t\t\t*UVW_V_OFFSET 0.0000\n";
    s += "\t\t\t*UVW_U_TILING 1.0000\n\t\t\t*UVW_V_TILING 1.0000\n";
    s += "\t\t\t*UVW_ANGLE 0.0000\n\t\t\t*BITMAP_FILTER Pyramidal\n\t\t}\n";
  }
  s += "\t}\n}\n";
  s += "*GEOMOBJECT {\n\t*NODE_NAME \"" + mesh.name + "\"\n";
  s += "\t*NODE_TM {\n\t\t*NODE_NAME \"" + mesh.name + "\"\n";
  s += "\t\t*INHERIT_POS 0 0 0\n\t\t*INHERIT_ROT 0 0 0\n\t\t*INHERIT_SCL 0 0 0\n";
  s += "\t\t*TM_ROW0 1.0000\t0.0000\t0.0000\n\t\t*TM_ROW1 0.0000\t1.0000\t0.0000\n";
  s += "\t\t*TM_ROW2 0.0000\t0.0000\t1.0000\n\t\t*TM_ROW3 0.0000\t0.0000\t0.0000\n";
  s += "\t\t*TM_POS 0.0000\t0.0000\t0.0000\n\t\t*TM_ROTAXIS 0.0000\t0.0000\t0.0000\n";
  s += "\t\t*TM_ROTANGLE 0.0000\n\t\t*TM_SCALE 1.0000\t1.0000\t1.0000\n";
  s += "\t\t*TM_SCALEAXIS 0.0000\t0.0000\t0.0000\n\t\t*TM_SCALEAXISANG 0.0000\n\t}\n";
  s += "\t*MESH {\n\t\t*TIMEVALUE 0\n";
  s += "\t\t*MESH_NUMVERTEX " + std::to_string(mesh.vertices.size()) + "\n";
  s += "\t\t*MESH_NUMFACES " + std::to_string(mesh.faces.size()) + "\n";
  s += "\t\t*MESH_VERTEX_LIST {\n";
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    s += "\t\t\t*MESH_VERTEX " + std::to_string(i) + "\t" + triple(mesh.vertices[i]) + "\n";
  }
  s += "\t\t}\n\t\t*MESH_FACE_LIST {\n";
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& v = mesh.faces[f];
    const auto& e = mesh.edgeVisible[f];
    s += "\t\t\t*MESH_FACE " + std::to_string(f) + ":\tA: " + std::to_string(v[0]) +
         " B: " + std::to_string(v[1]) + " C: " + std::to_string(v[2]) +
         " AB: " + std::to_string(e[0] ? 1 : 0) + " BC: " + std::to_string(e[1] ? 1 : 0) +
         " CA: " + std::to_string(e[2] ? 1 : 0) + "\t*MESH_SMOOTHING 1\t*MESH_MTLID 0\n";
  }
  s += "\t\t}\n";
  s += "\t\t*MESH_NUMTVERTEX " + std::to_string(mesh.texCoords.size()) + "\n";
  s += "\t\t*MESH_TVERTLIST {\n";
  for (size_t i = 0; i < mesh.texCoords.size(); ++i) {
    s += "\t\t\t*MESH_TVERT " + std::to_string(i) + "\t" + num(mesh.texCoords[i][0]) + "\t" +
         num(mesh.texCoords[i][1]) + "\t0.0000\n";
  }
  s += "\t\t}\n";
  s += "\t\t*MESH_NUMTVFACES " + std::to_string(mesh.texFaces.size()) + "\n";
  s += "\t\t*MESH_TFACELIST {\n";
  for (size_t f = 0; f < mesh.texFaces.size(); ++f) {
    const auto& t = mesh.texFaces[f];
    s += "\t\t\t*MESH_TFACE " + std::to_string(f) + "\t" + std::to_string(t[0]) + "\t" +
         std::to_string(t[1]) + "\t" + std::to_string(t[2]) + "\n";
  }
  s += "\t\t}\n\t\t*MESH_NUMCVERTEX 0\n\t}\n";
  s += "\t*PROP_MOTIONBLUR 0\n\t*PROP_CASTSHADOW 1\n\t*PROP_RECVSHADOW 1\n\t*MATERIAL_REF 0\n}\n";
  return s;
}

std::string toObj(const TriMesh& mesh, const std::string& comment) {
  checkConsistent(mesh);
  std::string s = "# " + comment + "\no " + mesh.name + "\n";
  for (const auto& v : mesh.vertices)
    s += "v " + num(v[0]) + " " + num(v[1]) + " " + num(v[2]) + "\n";
  for (const auto& t : mesh.texCoords) s += "vt " + num(t[0]) + " " + num(t[1]) + "\n";
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    s += "f";
    for (int k = 0; k < 3; ++k) {
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on " " + std::to_string(...).
      s += ' ';
      s += std::to_string(mesh.faces[f][k] + 1);
      s += '/';
      s += std::to_string(mesh.texFaces[f][k] + 1);
    }
    s += "\n";
  }
  return s;
}

}  // namespace opensim::assets
