// The harness itself, on synthetic images in a temporary folder: what compare mode and update
// mode do with missing, matching, differing, alternate and blank goldens, the failure folder,
// stale files, and the data files' parsing and errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/golden/golden_check.h"
#include "tests/golden/image_mutations.h"
#include "tests/support/temp_folder.h"

namespace opensim::golden {
namespace {
namespace fs = std::filesystem;
using opensim::testing::TempFolder;

// A 64x48 picture: a vertical gradient and a bright square, opaque.
image::Image picture(int squareX = 20) {
  image::Image img(64, 48);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const bool square = x >= squareX && x < squareX + 16 && y >= 20 && y < 36;
      p[0] = square ? 240 : std::uint8_t(30 + y);
      p[1] = square ? 200 : std::uint8_t(40 + y);
      p[2] = square ? 60 : std::uint8_t(60 + 2 * y);
      p[3] = 255;
    }
  return img;
}

image::Image uniform() {
  image::Image img(64, 48);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = i % 4 == 3 ? 255 : 90;
  return img;
}

std::string bytesOf(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream s;
  s << file.rdbuf();
  return s.str();
}

image::CompareOptions defaults() {
  image::CompareOptions o;
  o.fail = 0.012;
  o.failPercent = 0.5;
  o.hardFail = 0.3;
  o.metric = image::Metric::FLIP;
  return o;
}

RenderedStill still(image::Image img) {
  return {{12, "", "demo_00012.png"}, std::move(img)};
}

TEST(GoldenHarness, MissingGoldenFailsAndIsNotWrittenOutsideUpdateMode) {
  TempFolder dir;
  const StillCheck c = checkStill(still(picture()), dir.path(), defaults(), false);
  EXPECT_EQ(c.status, StillStatus::Missing);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.message.find("update-goldens.sh"), std::string::npos) << c.message;
  EXPECT_FALSE(fs::exists(dir.path() / "demo_00012.png"));
}

TEST(GoldenHarness, UpdateModeCreatesAMissingGolden) {
  TempFolder dir;
  const StillCheck c = checkStill(still(picture()), dir.path() / "demo", defaults(), true);
  EXPECT_EQ(c.status, StillStatus::Created);
  EXPECT_EQ(image::loadImage(dir.path() / "demo" / "demo_00012.png").rgba, picture().rgba);
}

TEST(GoldenHarness, BlankRenderIsNeverAcceptedInEitherMode) {
  TempFolder dir;
  image::writePngAtomic(dir.path() / "demo_00012.png", uniform());
  const StillCheck compared = checkStill(still(uniform()), dir.path(), defaults(), false);
  EXPECT_EQ(compared.status, StillStatus::Blank);  // even though it equals the golden
  EXPECT_FALSE(compared.ok());
  TempFolder empty;
  const StillCheck updated = checkStill(still(uniform()), empty.path(), defaults(), true);
  EXPECT_EQ(updated.status, StillStatus::Blank);
  EXPECT_FALSE(fs::exists(empty.path() / "demo_00012.png"));
}

TEST(GoldenHarness, BlankGoldenIsRejectedEvenWhenTheRenderMatchesIt) {
  TempFolder dir;
  image::writePngAtomic(dir.path() / "demo_00012.png", uniform());
  image::CompareOptions anything = defaults();
  anything.failPercent = 100;
  anything.hardFail = 1;
  const StillCheck c = checkStill(still(picture()), dir.path(), anything, false);
  EXPECT_EQ(c.status, StillStatus::BadGolden) << c.message;
}

TEST(GoldenHarness, UpdateModeLeavesAGoldenWithinToleranceUntouched) {
  TempFolder dir;
  const fs::path golden = dir.path() / "demo_00012.png";
  image::writePngAtomic(golden, picture());
  const std::string before = bytesOf(golden);
  image::Image noisy = picture();
  ASSERT_GT(addRoundingNoise(noisy, 2, 7), 0);
  const StillCheck c = checkStill(still(noisy), dir.path(), defaults(), true);
  EXPECT_EQ(c.status, StillStatus::Matched) << c.message;
  EXPECT_EQ(bytesOf(golden), before);
}

TEST(GoldenHarness, DifferingStillFailsThenUpdateModeRewritesIt) {
  TempFolder dir;
  const fs::path golden = dir.path() / "demo_00012.png";
  image::writePngAtomic(golden, picture());
  const StillCheck failed = checkStill(still(picture(24)), dir.path(), defaults(), false);
  EXPECT_EQ(failed.status, StillStatus::Differs);
  EXPECT_EQ(image::loadImage(golden).rgba, picture().rgba);
  const StillCheck updated = checkStill(still(picture(24)), dir.path(), defaults(), true);
  EXPECT_EQ(updated.status, StillStatus::Updated);
  EXPECT_EQ(image::loadImage(golden).rgba, picture(24).rgba);
}

TEST(GoldenHarness, AlternateMatchIsNamed) {
  TempFolder dir;
  image::writePngAtomic(dir.path() / "demo_00012.png", picture());
  image::writePngAtomic(dir.path() / "demo_00012.1.png", picture(30));
  const StillCheck c = checkStill(still(picture(30)), dir.path(), defaults(), false);
  EXPECT_EQ(c.status, StillStatus::Matched);
  EXPECT_NE(c.message.find("demo_00012.1.png"), std::string::npos) << c.message;
}

TEST(GoldenHarness, FailureFolderHoldsReportFiguresAndRenders) {
  TempFolder dir, failures;
  ::setenv("OPENSIM_GOLDEN_FAILURES", failures.path().c_str(), 1);
  image::writePngAtomic(dir.path() / "demo_00012.png", picture());
  const auto c = checkStill(still(picture(26)), dir.path(), defaults(), false);
  const fs::path report = writeFailureReport("demo", {c}, defaults());
  ::unsetenv("OPENSIM_GOLDEN_FAILURES");
  EXPECT_EQ(report, failures.path() / "demo");
  for (const char* f :
       {"index.html", "figures.txt", "actual/demo_00012.png", "demo_00012.expected.png",
        "demo_00012.actual.png", "demo_00012.diff.png"}) {
    EXPECT_TRUE(fs::exists(report / f)) << f;
  }
  EXPECT_NE(bytesOf(report / "figures.txt").find("differs"), std::string::npos);
}

TEST(GoldenHarness, StaleFilesAreThoseNoStillOrAlternateNames) {
  TempFolder dir;
  for (const char* f : {"d_00001.png", "d_00001.1.png", "d_00001.12.png", "d_00002.png",
                        "d_00001.x.png", "d_00001.0.png"}) {
    image::writePngAtomic(dir.path() / f, picture());
  }
  const auto stale = staleFiles(dir.path(), {{1, "", "d_00001.png"}});
  ASSERT_EQ(stale.size(), 3u);
  EXPECT_EQ(stale[0].filename(), "d_00001.0.png");
  EXPECT_EQ(stale[1].filename(), "d_00001.x.png");
  EXPECT_EQ(stale[2].filename(), "d_00002.png");
}

fs::path writeText(const TempFolder& dir, const std::string& text) {
  const fs::path path = dir.path() / "thresholds.txt";
  std::ofstream(path) << text;
  return path;
}

TEST(GoldenConfig, DemoLinesOverrideTheDefaultKeyByKey) {
  TempFolder dir;
  const auto t = ThresholdsFile::read(
      writeText(dir,
                "# comment\ndefault fail=0.01 failpercent=0.5 metric=flip\n"
                "fire failpercent=2 times=0.5,3 show=velocities extra_show=none  # why\n"));
  const GoldenSettings& fire = t.settingsFor("fire");
  EXPECT_DOUBLE_EQ(fire.compare.fail, 0.01);
  EXPECT_DOUBLE_EQ(fire.compare.failPercent, 2);
  EXPECT_EQ(fire.compare.metric, image::Metric::FLIP);
  EXPECT_EQ(fire.times, (std::vector<double>{0.5, 3}));
  EXPECT_EQ(fire.show, "velocities");
  EXPECT_EQ(fire.extraShow, "none");
  EXPECT_DOUBLE_EQ(t.settingsFor("other").compare.failPercent, 0.5);
  EXPECT_EQ(t.lineOf.at("fire"), 3);
}

TEST(GoldenConfig, ErrorsNameTheFileLineAndProblem) {
  TempFolder dir;
  const auto expectError = [&](const std::string& text, const std::string& part) {
    try {
      ThresholdsFile::read(writeText(dir, text));
      ADD_FAILURE() << "no error for: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError("default fail=0.01\nx colour=red\n", "thresholds.txt:2: x: unknown key 'colour'");
  expectError("default fail=abc\n", "thresholds.txt:1: default: fail: expected a finite number");
  expectError("default failpercent=150\n", "failpercent");
  expectError("default metric=psnr\n", "metric");
  expectError("default\nx fail=1\nx fail=2\n", "repeated (first at line 2)");
  expectError("x fail=1\ndefault\n", "must come before");
  expectError("x fail=1\n", "no 'default' line");
  expectError("default times=1,-2\n", "still time must be >= 0");
}

TEST(GoldenConfig, StateHashesRoundTripAndReportBadLines) {
  TempFolder dir;
  const fs::path path = dir.path() / "state_hashes.txt";
  StateHash h{60, 20, 0x00e3f8f0f615161fULL, {0.1, -2.5, 1e-17}};
  writeStateHashes(path, {{"rope", h}});
  const auto back = readStateHashes(path);
  ASSERT_EQ(back.count("rope"), 1u);
  EXPECT_EQ(back.at("rope").hash, h.hash);
  EXPECT_EQ(back.at("rope").centroid[2], 1e-17);
  EXPECT_TRUE(readStateHashes(dir.path() / "absent.txt").empty());
  std::ofstream(path) << "rope 60 20 e3f8 0 0 0\n";
  EXPECT_THROW(readStateHashes(path), ConfigError);
}

}  // namespace
}  // namespace opensim::golden
