// The committed assets/ are exactly what tools/make_assets writes, and it writes the same
// bytes every run (no clock, no unseeded randomness, no uninitialised memory).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/temp_folder.h"
#include "tools/make_assets/asset_set.h"

namespace {

namespace fs = std::filesystem;
using opensim::assets::assetFiles;
using opensim::assets::writeAllAssets;
using TempDir = opensim::testing::TempFolder;

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AssetFiles, GeneratorWritesEveryListedFile) {
  TempDir dir("listed");
  writeAllAssets(dir.path());
  ASSERT_GE(assetFiles().size(), 12u);
  for (const auto& file : assetFiles()) {
    const fs::path p = dir.path() / file.relativePath;
    ASSERT_TRUE(fs::is_regular_file(p)) << p;
    EXPECT_GT(fs::file_size(p), 1000u) << p;
  }
  // Atomic writes leave no temporary files behind.
  for (const auto& entry : fs::recursive_directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(AssetFiles, TwoRunsWriteIdenticalBytes) {
  TempDir first("run1"), second("run2");
  writeAllAssets(first.path());
  writeAllAssets(second.path());
  for (const auto& file : assetFiles()) {
    EXPECT_TRUE(readBytes(first.path() / file.relativePath) ==
                readBytes(second.path() / file.relativePath))
        << file.relativePath << " differs between two runs of the generator";
  }
}

TEST(AssetFiles, CommittedAssetsEqualGeneratorOutput) {
  TempDir dir("drift");
  writeAllAssets(dir.path());
  const fs::path committed = OPENSIM_COMMITTED_ASSETS_DIR;
  for (const auto& file : assetFiles()) {
    const fs::path mine = committed / file.relativePath;
    ASSERT_TRUE(fs::is_regular_file(mine))
        << mine << " is missing; regenerate with: " << opensim::assets::kRegenerateCommand;
    EXPECT_TRUE(readBytes(mine) == readBytes(dir.path() / file.relativePath))
        << "assets/" << file.relativePath.string()
        << " differs from what tools/make_assets writes now; regenerate with: "
        << opensim::assets::kRegenerateCommand << " and commit the result";
  }
}

TEST(AssetFiles, UnwritableFolderIsReportedWithItsPath) {
  TempDir dir("unwritable");
  const fs::path blocker = dir.path() / "meshes";
  std::ofstream(blocker) << "a file where the meshes folder should go";
  try {
    writeAllAssets(dir.path());
    FAIL() << "writing under a file instead of a folder should throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(blocker.string()), std::string::npos) << e.what();
  }
}

}  // namespace
