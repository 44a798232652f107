// `opensim compare`: exit codes, messages, outputs, and the command line.
#include "app/compare_command.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <sstream>

#include "test_images.h"
#include "tests/support/temp_folder.h"

namespace opensim::demos {
namespace {

using image::Image;
using image::testing::scene;
using TempDir = opensim::testing::TempFolder;
using image::testing::withNoise;
using image::testing::withPixels;

struct Outcome {
  int code;
  std::string out, err;
};

Outcome run(const CompareCommandArgs& args) {
  std::ostringstream out, err;
  const int code = runCompare(args, out, err);
  return {code, out.str(), err.str()};
}

CompareCommandArgs pair(const std::filesystem::path& e, const std::filesystem::path& a) {
  CompareCommandArgs args;
  args.expected = e.string(), args.actual = a.string();
  return args;
}

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    image::writePngAtomic(dir / "e.png", base);
    image::writePngAtomic(dir / "same.png", base);
    image::writePngAtomic(dir / "noisy.png", withNoise(base, 2));
    image::writePngAtomic(dir / "small.png", scene(40, 30));
    std::ofstream(dir / "text.png") << "not a PNG at all";
  }
  TempDir dir;
  Image base = scene(64, 48);
};

TEST_F(CompareCommand, ExitZeroWhenTheyMatchAndOneWhenTheyDiffer) {
  EXPECT_EQ(run(pair(dir / "e.png", dir / "same.png")).code, 0);
  const Outcome differ = run(pair(dir / "e.png", dir / "noisy.png"));
  EXPECT_EQ(differ.code, 1);
  EXPECT_NE(differ.out.find("FAIL"), std::string::npos) << differ.out;
  CompareCommandArgs flip = pair(dir / "e.png", dir / "noisy.png");
  flip.options.metric = image::Metric::FLIP;  // faint noise: the perceptual tier forgives it
  EXPECT_EQ(run(flip).code, 0);
}

TEST_F(CompareCommand, ErrorsExitTwoAndNameTheFile) {
  const Outcome missing = run(pair(dir / "e.png", dir / "nope.png"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.png"), std::string::npos) << missing.err;
  const Outcome text = run(pair(dir / "text.png", dir / "e.png"));
  EXPECT_EQ(text.code, 2);
  EXPECT_NE(text.err.find("text.png"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("not a readable image"), std::string::npos) << text.err;
  const Outcome sizes = run(pair(dir / "e.png", dir / "small.png"));
  EXPECT_EQ(sizes.code, 2);
  EXPECT_NE(sizes.err.find("64x48"), std::string::npos) << sizes.err;
  EXPECT_NE(sizes.err.find("40x30"), std::string::npos) << sizes.err;
  EXPECT_NE(sizes.err.find("small.png"), std::string::npos) << sizes.err;
  EXPECT_EQ(run(pair(dir.path(), dir / "e.png")).code, 2);  // a folder and a file
  CompareCommandArgs bad = pair(dir / "e.png", dir / "same.png");
  bad.options.failPercent = 150;
  EXPECT_EQ(run(bad).code, 2);
}

TEST_F(CompareCommand, WritesTheDifferenceImageAndTheReportOnRequest) {
  CompareCommandArgs args = pair(dir / "e.png", dir / "noisy.png");
  args.diffPath = (dir / "d.png").string();
  args.reportDir = (dir / "report").string();
  const Outcome r = run(args);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(image::loadImage(dir / "d.png").width, 64);
  EXPECT_TRUE(std::filesystem::exists(dir / "report/index.html"));
  EXPECT_NE(r.out.find("index.html"), std::string::npos) << r.out;
}

TEST_F(CompareCommand, ComparesFoldersWithDiffsPerFile) {
  TempDir e, a;
  image::writePngAtomic(e / "x.png", base), image::writePngAtomic(a / "x.png", base);
  image::writePngAtomic(e / "y.png", base),
      image::writePngAtomic(a / "y.png", withPixels(base, 2, 90));
  CompareCommandArgs args = pair(e.path(), a.path());
  args.diffPath = (dir / "diffs").string();
  args.reportDir = (dir / "report").string();
  const Outcome r = run(args);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("FAIL y.png"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "diffs/y.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "diffs/x.png"));  // identical: nothing to show
  image::writePngAtomic(a / "y.png", base);
  EXPECT_EQ(run(pair(e.path(), a.path())).code, 0);
  image::writePngAtomic(a / "z.png", base);  // extra in actual: a difference, not an error
  EXPECT_EQ(run(pair(e.path(), a.path())).code, 1);
}

// Parses one command line with a fresh app (as the program does), returns the exit code.
int parseAndRun(const std::string& line) {
  CLI::App app;
  int code = -1;
  addCompareCommand(app, [&](int c) { code = c; });
  app.parse(line, false);
  return code;
}

TEST_F(CompareCommand, CommandLineSetsTheOptions) {
  const std::string pairArgs =
      "compare " + (dir / "e.png").string() + " " + (dir / "noisy.png").string();
  EXPECT_EQ(parseAndRun(pairArgs), 1);
  EXPECT_EQ(parseAndRun(pairArgs + " --metric FLIP --fail 0.001 --failpercent 0"), 0);
  EXPECT_EQ(parseAndRun(pairArgs + " --fail 0.0078"), 1);  // the noise reaches 2/255 = 0.00784
  EXPECT_EQ(parseAndRun(pairArgs + " --fail 0.0079"), 0);
  EXPECT_EQ(parseAndRun(pairArgs + " --fail 0.005 --failpercent 100"), 0);
  EXPECT_EQ(parseAndRun(pairArgs + " --failpercent 100 --hardfail 0.005"), 1);
  EXPECT_EQ(parseAndRun(pairArgs + " --metric ssim --threshold 0"), 1);
  EXPECT_THROW(parseAndRun(pairArgs + " --metric psnr"), CLI::ParseError);
  EXPECT_THROW(parseAndRun(pairArgs + " --failpercent 200"), CLI::ParseError);
  EXPECT_THROW(parseAndRun(pairArgs + " --fail -1"), CLI::ParseError);
}

#ifdef OPENSIM_COMPARE_TOOL
int tool(const std::string& arguments) {
  const int status = std::system(
      (std::string(OPENSIM_COMPARE_TOOL) + " " + arguments + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(CompareCommand, StandaloneToolExitCodes) {
  const std::string e = (dir / "e.png").string();
  EXPECT_EQ(tool(e + " " + (dir / "same.png").string()), 0);
  EXPECT_EQ(tool(e + " " + (dir / "noisy.png").string()), 1);
  EXPECT_EQ(tool(e + " " + (dir / "noisy.png").string() + " --metric flip"), 0);
  EXPECT_EQ(tool(e + " " + (dir / "missing.png").string()), 2);
  EXPECT_EQ(tool(e + " " + (dir / "same.png").string() + " --no-such-option"), 2);
  EXPECT_EQ(tool("--help"), 0);
}
#endif

}  // namespace
}  // namespace opensim::demos
