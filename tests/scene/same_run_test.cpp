// `opensim render NAME` and `opensim render scenes/NAME.toml` are the same run: for every
// built-in scene, the two commands write byte-identical stills (pixels, and the parameters in
// their text chunks).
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

namespace {
namespace fs = std::filesystem;

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int render(const std::string& what, const fs::path& out) {
  const std::string command = std::string(OPENSIM_PROGRAM) + " render " + what + " --out '" +
                              out.string() +
                              "' --width 64 --height 36 --seconds 0.1 --stills 0.1 --no-video"
                              " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class BuiltInScene : public testing::TestWithParam<std::string> {};

TEST_P(BuiltInScene, ByNameAndByFileWriteTheSameBytes) {
  const std::string name = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("opensim_same_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(render(name, dir / "by_name"), 0);
  ASSERT_EQ(render(std::string(OPENSIM_SOURCE_DIR "/scenes/") + name + ".toml", dir / "by_file"),
            0);
  const std::string still = name + "/" + name + "_00003.png";
  const std::string a = bytesOf(dir / "by_name" / still), b = bytesOf(dir / "by_file" / still);
  EXPECT_FALSE(a.empty()) << dir / "by_name" / still;
  EXPECT_TRUE(a == b) << still << " differs between `render " << name << "` and the file";
  fs::remove_all(dir);
}

std::vector<std::string> builtInScenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(OPENSIM_SOURCE_DIR "/scenes"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Scenes, BuiltInScene, testing::ValuesIn(builtInScenes()),
                         [](const auto& test) { return test.param; });

}  // namespace
