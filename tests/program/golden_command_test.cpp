// The golden suite from the command line: `opensim render all --golden-stills` writes the
// stills tests/golden holds, and `opensim compare --goldens tests/golden DIR` passes them
// with the suite's thresholds, fails a changed one with exit 1 and a difference image, and
// writes JUnit XML that counts the failure.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "demos/demo.h"
#include "image/image.h"
#include "tests/program/program_run.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
namespace od = opensim::demos;
using opensim::testing::ProgramRun;
using opensim::testing::run;

namespace {

const fs::path kGoldens = OPENSIM_GOLDEN_SOURCE_DIR;

fs::path scratch(const std::string& name) {
  // One folder per process (ctest runs this suite's tests side by side), removed at its exit.
  static const opensim::testing::TempFolder root("golden_command");
  const fs::path dir = root / name;
  fs::remove_all(dir);
  return dir;
}

// The PNG names of a folder, alternates (name.N.png) left out.
std::set<std::string> stillsIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (e.path().extension() == ".png" && fs::path(e.path().stem()).extension().empty())
      names.insert(f);
  }
  return names;
}

// "TESTS FAILURES ERRORS NAMES-OF-FAILED" of a JUnit file, read by Python's XML parser (a
// malformed file makes it exit non-zero).
std::string junitCounts(const fs::path& file) {
  const std::string command =
      "python3 -c 'import sys, xml.etree.ElementTree as E\n"
      "r = E.parse(sys.argv[1]).getroot()\n"
      "n = sum(int(s.get(\"tests\")) for s in r.iter(\"testsuite\"))\n"
      "f = [c.get(\"name\") for c in r.iter(\"testcase\") if c.find(\"failure\") is not None]\n"
      "print(r.get(\"tests\"), r.get(\"failures\"), r.get(\"errors\"), n, \" \".join(f))' " +
      file.string() + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  while (pipe && std::fgets(buffer.data(), int(buffer.size()), pipe)) out += buffer.data();
  EXPECT_EQ(pipe ? ::pclose(pipe) : -1, 0) << out;
  return out.substr(0, out.find('\n'));
}

class GoldenCommand : public ::testing::Test {
 protected:
  // One render of every demo's golden stills, shared by the tests (about 5 s).
  static void SetUpTestSuite() {
    renders_ = new fs::path(scratch("renders"));
    const ProgramRun r = run("render all --golden-stills --goldens " + kGoldens.string() +
                             " --out " + renders_->string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  static void TearDownTestSuite() { delete renders_; }
  static fs::path* renders_;
};
fs::path* GoldenCommand::renders_ = nullptr;

TEST_F(GoldenCommand, RenderWritesExactlyTheGoldenStills) {
  int stills = 0;
  for (const auto& d : od::registry()) {
    SCOPED_TRACE(d.name);
    const auto rendered = stillsIn(*renders_ / d.name);
    EXPECT_EQ(rendered, stillsIn(kGoldens / d.name));
    stills += int(rendered.size());
    for (const auto& f : rendered) {
      const auto image = opensim::image::loadImage(*renders_ / d.name / f);
      EXPECT_EQ(image.width, 320);
      EXPECT_EQ(image.height, 180);
    }
  }
  EXPECT_GE(stills, 3 * int(od::registry().size()));
}

TEST_F(GoldenCommand, CompareGoldensPassesTheRendersAndWritesJUnit) {
  const fs::path junit = scratch("pass") / "golden.xml";
  fs::create_directories(junit.parent_path());
  const ProgramRun r = run("compare --goldens " + kGoldens.string() + " " + renders_->string() +
                           " --junit " + junit.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const auto& d : od::registry())
    EXPECT_NE(r.output.find("PASS " + d.name + ":"), std::string::npos) << r.output;
  const std::string demos = std::to_string(od::registry().size());
  EXPECT_NE(r.output.find(demos + " demos: " + demos + " pass, 0 fail"), std::string::npos);
  int stills = 0;
  for (const auto& d : od::registry()) stills += int(stillsIn(*renders_ / d.name).size());
  const std::string n = std::to_string(stills);
  EXPECT_EQ(junitCounts(junit), n + " 0 0 " + n + " ");
}

TEST_F(GoldenCommand, AChangedStillFailsWithExitOneADiffAndAJUnitFailure) {
  const fs::path root = scratch("changed"), changed = root / "renders";
  fs::create_directories(root);
  fs::copy(*renders_, changed, fs::copy_options::recursive);
  const std::string demo = od::registry().front().name;
  const std::string still = *stillsIn(changed / demo).begin();
  auto image = opensim::image::loadImage(changed / demo / still);
  for (int y = 60; y < 100; ++y)  // a 40 x 40 magenta square: a real change, not rounding
    for (int x = 140; x < 180; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = 255, p[1] = 0, p[2] = 255, p[3] = 255;
    }
  opensim::image::writePngAtomic(changed / demo / still, image);

  const ProgramRun r =
      run("compare --goldens " + kGoldens.string() + " " + changed.string() + " --diff " +
          (root / "diff").string() + " --junit " + (root / "golden.xml").string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL " + demo + "/" + still), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FAIL " + demo + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 fail"), std::string::npos) << r.output;
  const auto diff = opensim::image::loadImage(root / "diff" / demo / still);
  EXPECT_EQ(diff.width, 320);
  const std::string counts = junitCounts(root / "golden.xml");
  EXPECT_NE(counts.find(" 1 0 "), std::string::npos) << counts;  // one failure, no error
  EXPECT_EQ(counts.substr(counts.rfind(' ') + 1), still) << counts;
}

TEST_F(GoldenCommand, AMissingStillFailsAndBadUseIsExitTwo) {
  const fs::path changed = scratch("missing");
  fs::copy(*renders_, changed, fs::copy_options::recursive);
  const std::string demo = od::registry().back().name;
  fs::remove(changed / demo / *stillsIn(changed / demo).begin());
  ProgramRun r = run("compare --goldens " + kGoldens.string() + " " + changed.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("MISSING " + demo + "/"), std::string::npos) << r.output;

  r = run("compare --goldens " + kGoldens.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("takes one folder"), std::string::npos) << r.output;
  r = run("compare --goldens " + kGoldens.string() + " " + changed.string() + " --fail 0.5");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--fail"), std::string::npos) << r.output;
  r = run("compare --goldens " + (kGoldens / "no-such").string() + " " + changed.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("not a folder"), std::string::npos) << r.output;
  r = run("render " + demo + " --golden-stills --width 640 --out " + changed.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("drop --width"), std::string::npos) << r.output;
}

}  // namespace
