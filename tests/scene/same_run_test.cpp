// `opensim render NAME` and `opensim render scenes/NAME.toml` are the same run: every built-in
// scene, rendered by name in one command and by file in another, writes byte-identical stills
// (pixels, and the parameters in their text chunks).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/temp_folder.h"

namespace {
namespace fs = std::filesystem;

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int render(const std::string& what, const fs::path& out) {
  const std::string command = std::string(OPENSIM_PROGRAM) + " render " + what + " --out '" +
                              out.string() +
                              "' --width 64 --height 36 --seconds 0.2 --stills 0.1 --no-video"
                              " > '" +
                              out.string() + ".log' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BuiltInScenes, ByNameAndByFileWriteTheSameBytes) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(OPENSIM_SOURCE_DIR "/scenes"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  ASSERT_FALSE(names.empty());
  std::string byName, byFile;
  for (const auto& n : names) {
    byName += " " + n;
    byFile += " '" OPENSIM_SOURCE_DIR "/scenes/" + n + ".toml'";
  }
  const opensim::testing::TempFolder folder("same_run");
  const fs::path& dir = folder.path();
  ASSERT_EQ(render(byName, dir / "by_name"), 0) << bytesOf(dir / "by_name.log");
  ASSERT_EQ(render(byFile, dir / "by_file"), 0) << bytesOf(dir / "by_file.log");
  for (const auto& name : names) {
    int stills = 0;
    for (const auto& e : fs::directory_iterator(dir / "by_name" / name)) {
      if (e.path().extension() != ".png") continue;
      ++stills;
      const fs::path still = fs::path(name) / e.path().filename();
      EXPECT_TRUE(bytesOf(e.path()) == bytesOf(dir / "by_file" / still))
          << still << " differs between `render " << name << "` and the file";
    }
    EXPECT_EQ(stills, 1) << dir / "by_name" / name;
  }
  fs::remove_all(dir);
}

}  // namespace
