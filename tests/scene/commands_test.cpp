// The scene commands as a user runs them: check, new, render of a file, list --scenes,
// scene --schema; a bad scene exits 2 with FILE:LINE:COL and leaves the output folder alone.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/scene/scene_test_support.h"
#include "tests/support/temp_folder.h"

namespace {
namespace fs = std::filesystem;

struct ProgramRun {
  int exitCode;
  std::string output;
};

ProgramRun run(const std::string& arguments, const fs::path& in = fs::current_path()) {
  const std::string command =
      "cd '" + in.string() + "' && " OPENSIM_PROGRAM " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (pipe && std::fgets(buffer.data(), int(buffer.size()), pipe)) output += buffer.data();
  const int status = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

fs::path emptyFolder(const std::string& name) {
  static const opensim::testing::TempFolder root("scene_commands");  // removed at exit
  const fs::path dir = root / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SceneCommands, CheckPassesEveryBuiltInScene) {
  // scenes/scale/ too: its scenes are not in the list, but they are scene files to check.
  for (const auto& e : fs::recursive_directory_iterator(OPENSIM_SOURCE_DIR "/scenes")) {
    if (e.path().extension() != ".toml") continue;
    const ProgramRun r = run("check " + e.path().string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
  }
}

TEST(SceneCommands, NewThenCheckThenRenderInAnEmptyFolder) {
  const fs::path dir = emptyFolder("new");
  ProgramRun r = run("new myfx", dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = run("check myfx.toml", dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = run("render myfx.toml --width 96 --height 64 --seconds 0.2 --stills 0.1 --no-video", dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "renders" / "myfx" / "myfx_00003.png")) << r.output;
  // Not overwritten a second time.
  EXPECT_EQ(run("new myfx", dir).exitCode, 2);
}

TEST(SceneCommands, NewFromABuiltInSceneChecks) {
  const fs::path dir = emptyFolder("from");
  ASSERT_EQ(run("new myrope --from rope", dir).exitCode, 0);
  const ProgramRun r = run("check myrope.toml", dir);
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(SceneCommands, ABadSceneExits2WithItsPlacesAndTouchesNothing) {
  const fs::path dir = emptyFolder("bad");
  const auto bad = opensim::scene::testing::writeScene(
      "typo", "[colliders.floor]\nkind = \"plane\"\nrestitutoin = 2\n[solver]\ndt = -1\n");
  ProgramRun r = run("check " + bad.string(), dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(
      r.output.find(bad.string() +
                    ":3:15: colliders.floor.restitutoin: unknown key; did you mean 'restitution'?"),
      std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":5:6: solver.dt: -1 is out of range"), std::string::npos)
      << r.output;
  // render: the same errors, and the output folder is left as it was.
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "keep.txt") << "mine";
  r = run("render " + bad.string() + " --out out", dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find(":3:15:"), std::string::npos) << r.output;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir / "out")) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(SceneCommands, ListShowsTheScenesOfAFolder) {
  const fs::path dir = emptyFolder("list");
  ASSERT_EQ(run("new sparkle", dir).exitCode, 0);
  ProgramRun r = run("list --scenes " + dir.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("sparkle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rope"), std::string::npos) << r.output;
  r = run("list", dir);
  EXPECT_EQ(r.output.find("sparkle"), std::string::npos) << r.output;
  r = run("list --params sparkle.toml", dir);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("forces.air.k"), std::string::npos) << r.output;
}

TEST(SceneCommands, SetReachesADottedKey) {
  const fs::path dir = emptyFolder("set");
  const ProgramRun r =
      run("render rope --width 64 --height 48 --seconds 0.1 --no-video --stills 0 "
          "--set forces.springs.ks=500 --set sets.rope.count=5",
          dir);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const ProgramRun bad = run("render rope --set forces.springs.ks=abc", dir);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("forces.springs.ks"), std::string::npos) << bad.output;
}

TEST(SceneCommands, SchemaIsPrinted) {
  const ProgramRun r = run("scene --schema");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("\"$schema\""), std::string::npos);
}

}  // namespace
