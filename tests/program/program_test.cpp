// The opensim program as a user runs it: every demo renders to a playable MP4 and its
// stills; bad input fails with exit 2 and a message naming the problem; nothing is lost.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "demos/demo.h"
#include "demos/scene_demo.h"
#include "image/image.h"
#include "sim/integrator.h"
#include "tests/program/program_run.h"
#include "tests/render/video_decode.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
namespace od = opensim::demos;

namespace {

using opensim::testing::ProgramRun;
using opensim::testing::run;

fs::path freshFolder(const std::string& name) {
  static const opensim::testing::TempFolder root("program_test");  // removed at exit
  const fs::path dir = root / name;
  fs::remove_all(dir);
  return dir;
}

class EveryDemo : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDemo, RendersAPlayableVideoAndItsStills) {
  const std::string name = GetParam();
  const fs::path out = freshFolder(name);
  constexpr int kFps = 30;
  constexpr double kSeconds = 0.3;  // 9 frames
  const ProgramRun r = run("render " + name +
                           " --width 160 --height 96 --fps 30 --seconds 0.3 "
                           "--stills 0,0.2 --out " +
                           out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;

  const auto video = opensim::render::testing::decodeVideo(out / name / (name + ".mp4"));
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 96);
  EXPECT_NEAR(video.frameRate, kFps, 1e-6);
  EXPECT_EQ(int(video.frames.size()), int(std::lround(kSeconds * kFps)));

  for (int frame : {0, 6}) {  // the stills asked for: t = 0 and t = 0.2 s at 30 fps
    char still[64];
    std::snprintf(still, sizeof still, "%s_%05d.png", name.c_str(), frame);
    const auto image = opensim::image::loadImage(out / name / still);
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(image.height, 96);
    // The still is the frame the video holds (lossy coding aside).
    EXPECT_GT(opensim::render::testing::psnr(image, video.frames[size_t(frame)]), 30.0) << still;
  }
  EXPECT_TRUE(fs::exists(out / "index.html"));
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

std::vector<std::string> demoNames() {
  std::vector<std::string> names;
  for (const auto& d : od::registry()) names.push_back(d.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryDemo, ::testing::ValuesIn(demoNames()),
                         [](const auto& param) { return param.param; });

TEST(Program, ListNamesEveryDemoAndItsSection) {
  const ProgramRun r = run("list");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const auto& d : od::registry()) {
    EXPECT_NE(r.output.find(d.name), std::string::npos) << d.name;
    EXPECT_NE(r.output.find(d.section), std::string::npos) << d.section;
  }
}

TEST(Program, ListParamsShowsEachParameterWithItsDefault) {
  const auto& d = od::registry().front();
  const ProgramRun r = run("list --params " + d.name);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const auto& p : d.params) {
    EXPECT_NE(r.output.find(p.key), std::string::npos) << p.key;
    EXPECT_NE(r.output.find(p.defaultText()), std::string::npos) << p.key;
  }
}

TEST(Program, UnknownDemoListsTheValidOnes) {
  const ProgramRun r = run("render no-such-demo --out " + freshFolder("unknown").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("unknown demo 'no-such-demo'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(od::registry().front().name), std::string::npos) << r.output;
}

TEST(Program, UnknownParameterListsTheValidOnes) {
  const auto& d = od::registry().front();
  const ProgramRun r =
      run("render " + d.name + " --set nosuchkey=1 --out " + freshFolder("badkey").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("unknown parameter 'nosuchkey'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(d.params.front().key), std::string::npos) << r.output;
}

TEST(Program, BadValueNamesTheParameterAndItsRange) {
  const auto& d = od::registry().front();
  const auto& p = d.params.front();
  for (const std::string value : {"abc", "1e300"}) {
    const ProgramRun r = run("render " + d.name + " --set " + p.key + "=" + value + " --out " +
                             freshFolder("badvalue").string());
    EXPECT_EQ(r.exitCode, 2) << value;
    EXPECT_NE(r.output.find("'" + p.key + "'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(p.rangeText()), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(freshFolder("badvalue") / d.name)) << "nothing rendered on bad input";
}

TEST(Program, ToleranceChoosesTheSolverAndTheVideoShowsIt) {
  const fs::path out = freshFolder("tolerance");
  const ProgramRun r =
      run("render rope --tolerance 1e-5 --seconds 1 --width 96 --height 54 "
          "--stills 0.5 --out " +
          out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // The sweep's table and its pick ("method substeps dt error cost seconds <- chosen"), then
  // the render with it.
  const auto chosen = r.output.find("<- chosen");
  ASSERT_NE(chosen, std::string::npos) << r.output;
  std::istringstream line(r.output.substr(r.output.rfind('\n', chosen) + 1));
  std::string method;
  int substeps = 0;
  double dt = 0, error = 1;
  line >> method >> substeps >> dt >> error;
  EXPECT_NO_THROW(opensim::sim::parseIntegrator(method)) << r.output;
  EXPECT_GE(substeps, 1) << r.output;
  EXPECT_LE(error, 1e-5) << r.output;
  EXPECT_TRUE(fs::exists(out / "rope" / "rope.mp4")) << r.output;
}

TEST(Program, ToleranceCanBeGivenPerDemoAndOptionsComeBeforeNames) {
  const fs::path out = freshFolder("tolerance_each");
  const ProgramRun r =
      run("render --tolerance rope=1e-5 --tolerance 1e-2 --set ks=30 rope charges "
          "--seconds 1 --width 64 --height 36 --no-video --out " +
          out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("rope's length <= 1e-05"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("span (20) <= 0.01"), std::string::npos) << r.output;
  const ProgramRun bad = run("render rope --tolerance planets=1e-3 --out " + out.string());
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("planets is not being rendered"), std::string::npos) << bad.output;
}

TEST(Program, ToleranceRefusesAChosenSettingAndAnImpossibleTolerance) {
  const fs::path out = freshFolder("tolerance_bad");
  ProgramRun r = run("render rope --tolerance 1e-3 --set integrator=rk4 --out " + out.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("drop --set integrator=rk4"), std::string::npos) << r.output;
  // 1e-17 of the start height is below double rounding: no step and method reach it.
  r = run("render collision --tolerance 1e-17 --seconds 8 --out " + out.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("meets it for\nopensim:   collision"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the lowest was"), std::string::npos) << r.output;
  for (const std::string bad : {"-1", "0", "nan", "abc"}) {
    r = run("render rope --tolerance " + bad + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("--tolerance: expected a number > 0"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'" + bad + "'"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out / "rope")) << "nothing rendered on bad input";
  EXPECT_FALSE(fs::exists(out / "collision")) << "nothing rendered on bad input";
}

// A scene's `[solver] tolerance` is `--tolerance` written in the file: the same sweep, the
// same pick, the same frames; a `--set` of the solver wins over it.
TEST(Program, ASceneToleranceChoosesTheSolverAsTheOptionDoes) {
  const fs::path out = freshFolder("scene_tolerance");
  fs::create_directories(out);
  const fs::path scene = out / "strict_rope.toml";
  std::ofstream(scene) << "include = \"" << (od::locateScenes() / "rope.toml").string()
                       << "\"\n[solver]\ntolerance = 1e-5\n";
  const std::string size = " --seconds 1 --width 96 --height 54 --no-video --stills 0.5 --out ";
  const ProgramRun file = run("render " + scene.string() + size + (out / "file").string());
  const ProgramRun option = run("render rope --tolerance 1e-5" + size + (out / "option").string());
  ASSERT_EQ(file.exitCode, 0) << file.output;
  ASSERT_EQ(option.exitCode, 0) << option.output;
  // The pick: integrator, sub-steps, dt, error (not the columns of cost and time).
  auto chosenLine = [](const std::string& output) {
    const auto chosen = output.find("<- chosen");
    if (chosen == std::string::npos) return std::string("(none)");
    std::istringstream line(output.substr(output.rfind('\n', chosen) + 1));
    std::string method, substeps, dt, error;
    line >> method >> substeps >> dt >> error;
    return method + " " + substeps + " " + dt + " " + error;
  };
  EXPECT_NE(chosenLine(file.output), "(none)") << file.output;
  EXPECT_EQ(chosenLine(file.output), chosenLine(option.output)) << file.output << option.output;
  const auto a = opensim::image::loadImage(out / "file" / "strict_rope" / "strict_rope_00015.png");
  const auto b = opensim::image::loadImage(out / "option" / "rope" / "rope_00015.png");
  EXPECT_TRUE(a.rgba == b.rgba) << "the scene's tolerance renders what --tolerance renders";

  const ProgramRun set =
      run("render " + scene.string() + " --set integrator=rk4" + size + (out / "set").string());
  EXPECT_EQ(set.exitCode, 0) << set.output;
  EXPECT_EQ(chosenLine(set.output), "(none)") << "a --set of the solver wins: " << set.output;
}

TEST(Program, MissingAssetNamesTheFileAndTheRegenerateCommandBeforeWritingAnything) {
  // A demo that loads a mesh, after one that does not: every demo is built before any file
  // is written, so the run fails at once and writes nothing.
  const od::DemoInfo* meshDemo = nullptr;
  for (const auto& d : od::registry()) {
    if (d.name == "water" || d.name == "cloth" || d.name == "fireball") meshDemo = &d;
  }
  if (meshDemo == nullptr) {
    FAIL() << "no mesh-based demo (water, cloth, fireball) in the registry";
  }
  const fs::path out = freshFolder("missingasset");
  const std::string first = od::registry().front().name;
  const ProgramRun r = run("render " + first + " " + meshDemo->name +
                               " --width 64 --height 48 --seconds 0.1 --out " + out.string(),
                           "OPENSIM_ASSETS=/nonexistent/assets");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/assets/meshes/"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("make_assets"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

TEST(Program, HelpWorksForEveryCommand) {
  for (const std::string cmd : {"--help", "list --help", "render --help", "compare --help"}) {
    const ProgramRun r = run(cmd);
    EXPECT_EQ(r.exitCode, 0) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << cmd;
  }
}

}  // namespace
