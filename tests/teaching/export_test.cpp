// Data export: `--export ply` writes one PLY a frame that assimp (what Blender's and MeshLab's
// importers agree with) reads back with every particle; `--export csv` the same numbers.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/program/program_run.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace opensim {
namespace {

std::vector<std::vector<double>> readCsv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(Export, ClothForOneSecondWritesThirtyPlyFilesAssimpReads) {
  const testing::TempFolder temp("export_test");
  const fs::path out = temp.path();
  const std::string common =
      "render cloth --width 96 --height 64 --seconds 1 --no-video --stills 0 --out ";
  const auto ply = run(common + (out / "ply").string() + " --export ply");
  ASSERT_EQ(ply.exitCode, 0) << ply.output;
  const auto csv = run(common + (out / "csv").string() + " --export csv");
  ASSERT_EQ(csv.exitCode, 0) << csv.output;

  std::vector<fs::path> plys;
  for (const auto& e : fs::directory_iterator(out / "ply" / "cloth")) {
    if (e.path().extension() == ".ply") plys.push_back(e.path());
  }
  std::sort(plys.begin(), plys.end());
  ASSERT_EQ(plys.size(), 30u);
  for (size_t f = 0; f < plys.size(); f += 29) {  // the first and the last frame
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(plys[f].string(), 0);
    ASSERT_NE(scene, nullptr) << plys[f] << ": " << importer.GetErrorString();
    ASSERT_EQ(scene->mNumMeshes, 1u);
    const aiMesh& mesh = *scene->mMeshes[0];
    const fs::path csvFile = out / "csv" / "cloth" / plys[f].filename().replace_extension(".csv");
    const auto rows = readCsv(csvFile);
    ASSERT_EQ(mesh.mNumVertices, rows.size()) << "every particle, in " << plys[f];
    for (unsigned i = 0; i < mesh.mNumVertices; i += 37) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(mesh.mVertices[i][unsigned(k)], rows[i][size_t(2 + k)],
                    1e-5 * (1 + std::abs(rows[i][size_t(2 + k)])))
            << plys[f] << " particle " << i;
      }
    }
  }
  EXPECT_NE(readCsv(out / "csv" / "cloth" / "cloth_00000.csv"),
            readCsv(out / "csv" / "cloth" / "cloth_00029.csv"))
      << "each file holds its own frame";
}

TEST(Export, AnUnknownFormatIsRefusedBeforeAnythingIsWritten) {
  const testing::TempFolder temp("export_bad_test");
  const fs::path out = temp.path() / "out";
  const auto r = run("render cloth --export xyz --out " + out.string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--export"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace opensim
