// Loading meshes through assimp, the vertex numbering the thesis's indices rely on, and
// the loader's errors.
#include "io/mesh_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "sim/spring_system.h"

namespace opensim::io {
namespace {

namespace fs = std::filesystem;
const fs::path kData = OPENSIM_SIM_TEST_DATA;

// A side x side grid in the xz plane as 3ds Max writes ASE. `vertexOrder` says which grid
// vertex (row-major index) each line of the vertex list holds; faces are written in a
// shuffled order so that assimp's first-use order is not the grid's.
std::string gridAse(int side, double spacing, const std::vector<int>& vertexOrder) {
  std::vector<int> line(vertexOrder.size());  // grid index -> line in the file
  for (size_t l = 0; l < vertexOrder.size(); ++l) line[vertexOrder[l]] = static_cast<int>(l);
  std::vector<std::array<int, 3>> faces;
  for (int r = 0; r + 1 < side; ++r) {
    for (int c = 0; c + 1 < side; ++c) {
      const int a = r * side + c, b = a + 1, d = a + side, e = d + 1;
      faces.push_back({line[a], line[d], line[b]});
      faces.push_back({line[b], line[d], line[e]});
    }
  }
  std::shuffle(faces.begin(), faces.end(), std::mt19937(1));
  std::ostringstream s;
  s << "*3DSMAX_ASCIIEXPORT\t200\n*GEOMOBJECT {\n\t*NODE_NAME \"Grid\"\n\t*NODE_TM {\n"
    << "\t\t*NODE_NAME \"Grid\"\n\t\t*TM_ROW0 1.0000\t0.0000\t0.0000\n"
    << "\t\t*TM_ROW1 0.0000\t1.0000\t0.0000\n\t\t*TM_ROW2 0.0000\t0.0000\t1.0000\n"
    << "\t\t*TM_ROW3 0.0000\t0.0000\t0.0000\n\t}\n\t*MESH {\n\t\t*MESH_NUMVERTEX " << side * side
    << "\n\t\t*MESH_NUMFACES " << faces.size() << "\n\t\t*MESH_VERTEX_LIST {\n";
  s.setf(std::ios::fixed);
  s.precision(4);
  for (size_t l = 0; l < vertexOrder.size(); ++l) {
    const int g = vertexOrder[l];
    s << "\t\t\t*MESH_VERTEX " << l << "\t" << (g % side) * spacing << "\t0.0000\t"
      << (g / side) * spacing << "\n";
  }
  s << "\t\t}\n\t\t*MESH_FACE_LIST {\n";
  for (size_t f = 0; f < faces.size(); ++f) {
    s << "\t\t\t*MESH_FACE " << f << ":    A: " << faces[f][0] << " B: " << faces[f][1]
      << " C: " << faces[f][2]
      << " AB:    1 BC:    1 CA:    0\t *MESH_SMOOTHING 1 \t*MESH_MTLID 0\n";
  }
  s << "\t\t}\n\t}\n}\n";
  return s.str();
}

class MeshIo : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("opensim_mesh_io_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  static std::vector<int> identity(int n) {
    std::vector<int> v(static_cast<size_t>(n));
    std::iota(v.begin(), v.end(), 0);
    return v;
  }
};

TEST_F(MeshIo, HandWrittenAseGivesItsCountsInWorldCoordinates) {
  const sim::Mesh m = loadMesh(kData / "quad.ase");
  EXPECT_EQ(m.vertexCount(), 4);
  EXPECT_EQ(m.triangleCount(), 2);
  ASSERT_EQ(m.uvs.size(), 4u);
  // File order, the file's (world) coordinates, the uv of each vertex.
  EXPECT_EQ(m.vertices[1], Eigen::Vector3d(15, 1, -5));
  EXPECT_EQ(m.vertices[2], Eigen::Vector3d(-5, 1, 5));
  EXPECT_LE((m.uvs[1] - Eigen::Vector2d(1, 0)).norm(), 1e-6);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{3, 1, 0}));
}

TEST_F(MeshIo, HandWrittenObjGivesItsCountsAndKeepsUnusedVertices) {
  const sim::Mesh m = loadMesh(kData / "pyramid.obj");
  EXPECT_EQ(m.vertexCount(), 6);    // the unused vertex keeps its file index
  EXPECT_EQ(m.triangleCount(), 6);  // 4 sides + the quad base as 2
  EXPECT_EQ(m.vertices[4], Eigen::Vector3d(0, 2, 0));
  EXPECT_EQ(m.vertices[5], Eigen::Vector3d(9, 9, 9));
  EXPECT_EQ(m.uniqueEdges().size(), 9u);  // 8 pyramid edges + the base's diagonal
  const sim::Mesh firstUse = loadMesh(kData / "pyramid.obj", {VertexOrder::FirstUse});
  EXPECT_EQ(firstUse.vertexCount(), 5);
  EXPECT_EQ(firstUse.vertices[0], Eigen::Vector3d(0, 2, 0));  // assimp: order of first use
}

// The water demo's indices: border i, 16i, 16i+15, i+240 and particle 135 = row 8, col 7.
TEST_F(MeshIo, A16x16GridKeepsTheRowMajorNumberingTheThesisUses) {
  const fs::path file = write("grid.ase", gridAse(16, 10.0, identity(256)));
  const sim::Mesh m = loadMesh(file);
  ASSERT_EQ(m.vertexCount(), 256);
  EXPECT_EQ(m.triangleCount(), 450);
  for (int i = 0; i < 256; ++i)
    ASSERT_EQ(m.vertices[i], Eigen::Vector3d((i % 16) * 10.0, 0, (i / 16) * 10.0)) << i;
  const sim::SpringList springs = sim::springsFromMesh(m, sim::RestLength::edgeLength(), 10, 0);
  EXPECT_EQ(springs.size(), 705);  // 2 * 15 * 16 sides + 15 * 15 diagonals
  // Assimp's own numbering is not the grid's: the reason VertexOrder exists.
  const sim::Mesh raw = loadMesh(file, {VertexOrder::FirstUse});
  int same = 0;
  for (int i = 0; i < 256; ++i) same += raw.vertices[i] == m.vertices[i];
  EXPECT_LT(same, 256);
}

TEST_F(MeshIo, RowMajorOrderRenumbersAShuffledVertexList) {
  std::vector<int> shuffled = identity(256);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(4));
  const fs::path file = write("shuffled.ase", gridAse(16, 10.0, shuffled));
  const sim::Mesh fileOrder = loadMesh(file);
  EXPECT_EQ(fileOrder.vertices[0],
            Eigen::Vector3d((shuffled[0] % 16) * 10.0, 0, (shuffled[0] / 16) * 10.0));
  const sim::Mesh m = loadMesh(file, {VertexOrder::RowMajorZX});
  for (int i = 0; i < 256; ++i)
    ASSERT_LE((m.vertices[i] - Eigen::Vector3d((i % 16) * 10.0, 0, (i / 16) * 10.0)).norm(), 1e-4)
        << i;
  // The triangles still describe the same grid.
  const sim::Mesh grid = sim::gridMesh(16, 16, 10.0);
  EXPECT_EQ(m.uniqueEdges(), grid.uniqueEdges());
}

TEST_F(MeshIo, ErrorsNameTheFileAndTheReason) {
  const auto message = [](const fs::path& p) -> std::string {
    try {
      loadMesh(p);
    } catch (const MeshLoadError& e) {
      return e.what();
    }
    return "no error";
  };
  const fs::path missing = dir / "missing.ase";
  EXPECT_EQ(message(missing), "mesh file '" + missing.string() + "' does not exist");
  const std::string unreadable = message(kData / "garbage.xyz");
  EXPECT_NE(unreadable.find("cannot read mesh file '" + (kData / "garbage.xyz").string() +
                            "': assimp says: "),
            std::string::npos)
      << unreadable;
  EXPECT_GT(unreadable.size(), unreadable.find("assimp says: ") + 14) << "assimp's reason";
  EXPECT_EQ(message(kData / "lines.obj"),
            "mesh file '" + (kData / "lines.obj").string() +
                "' is not a triangle mesh: assimp read 1 mesh(es) but no face with three "
                "distinct vertices");
  EXPECT_NE(message(dir).find("is a directory"), std::string::npos);
}

// assimp's ASE importer trusts the file: a *MESH_NUMFACES above the faces listed crashed it
// (SEGV, found by fuzz_mesh). The project's own reader checks counts, indices and braces
// first (io/ase_structure.h), naming the line.
TEST_F(MeshIo, AseCountsIndicesAndBracesAreCheckedBeforeAssimp) {
  std::ifstream in(kData / "quad.ase");
  const std::string quad((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto changed = [&](const std::string& from, const std::string& to) {
    std::string text = quad;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const std::string lastTface = "\t\t\t*MESH_TFACE    1\t0\t2\t3\n";
  std::string shortTfaces = changed("*MESH_NUMTVFACES 2", "*MESH_NUMTVFACES 1");
  shortTfaces.erase(shortTfaces.find(lastTface), lastTface.size());
  struct Case {
    std::string name, text, message;
  };
  const std::vector<Case> cases = {
      {"more_faces_declared", changed("*MESH_NUMFACES 2", "*MESH_NUMFACES 3"),
       "*MESH_NUMFACES 3 but the list holds 2 entries"},
      {"corner_past_vertices", changed("A:    3", "A:    9"),
       "'9' is not an index below *MESH_NUMVERTEX 4"},
      {"vertex_twice", changed("*MESH_VERTEX    1", "*MESH_VERTEX    0"),
       "*MESH_VERTEX 0 is listed twice"},
      {"tface_past_tverts", changed("*MESH_TFACE    0\t3", "*MESH_TFACE    0\t7"),
       "is not an index below *MESH_NUMTVERTEX 4"},
      {"vertex_outside_its_list", changed("*MESH_VERTEX_LIST {", "*MESH_VERTEX 0 0 0 0\n{"),
       "*MESH_VERTEX outside *MESH_VERTEX_LIST"},
      {"missing_brace", quad.substr(0, quad.rfind('}')), "a '}' is missing"},
      {"corner_without_digits", changed("B:    1 C:    0", "B:    : C:    0"),
       "':' is not an index below *MESH_NUMVERTEX 4"},
      {"entry_inside_a_line", changed("BC:    1 CA:    0", "BC:    1 *MESH_FACE 1 CA:    0"),
       "*MESH_FACE must be the first word of its line"},
      // Texture vertices with fewer texture faces than faces: a SEGV inside libassimp.
      {"short_tface_list", shortTfaces,
       "*MESH_NUMTVERTEX 4 needs *MESH_NUMTVFACES 2 (one entry per *MESH_FACE), got 1"},
  };
  for (const Case& c : cases) {
    const fs::path file = write(c.name + ".ase", c.text);
    try {
      loadMesh(file);
      ADD_FAILURE() << c.name << ": loaded";
    } catch (const MeshLoadError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("mesh file '" + file.string() + "' line "), std::string::npos) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
    }
  }
}

}  // namespace
}  // namespace opensim::io
