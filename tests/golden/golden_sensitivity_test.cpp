// Proof that each demo's golden thresholds catch small real changes (a few pixels, a shifted
// object, a colour change) and still tolerate what another CPU's rasteriser may do (rounding
// of a few levels, an MSAA sample on the other side of an edge). The changes are made to the
// demo's real frame and compared against its committed golden with its own thresholds.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "tests/golden/golden_demo_names.h"
#include "tests/golden/golden_env.h"
#include "tests/golden/golden_stills.h"
#include "tests/golden/image_mutations.h"

namespace opensim::golden {
namespace {
namespace fs = std::filesystem;

class GoldenSensitivity : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const demos::DemoInfo& info = demos::findDemo(GetParam());
    settings_ = thresholds().settingsFor(info.name);
    const StillSpec spec = middleStill(info, settings_);
    golden_ = demoGoldenDir(info.name) / spec.file;
    ASSERT_TRUE(fs::exists(golden_)) << golden_.string() << ": no golden to test against "
                                     << "(scripts/update-goldens.sh creates it)";
    frame_ = renderStills(info, {spec}).front().image;
    const auto unchanged = compare(frame_);
    ASSERT_TRUE(unchanged.passed())
        << "the unchanged frame does not match " << golden_.string() << ": " << unchanged.summary();
  }

  image::AlternateComparison compare(const image::Image& img) const {
    return image::compareWithAlternates(img, golden_, settings_.compare);
  }

  void expectCaught(const image::Image& changed, int pixelsChanged, const char* what) const {
    ASSERT_GT(pixelsChanged, 0) << what << ": the change did not alter the frame";
    const auto result = compare(changed);
    std::printf("  %s: %d pixels: %s\n", what, pixelsChanged, result.summary().c_str());
    EXPECT_FALSE(result.passed()) << what << " (" << pixelsChanged << " pixels) passed against "
                                  << golden_.string() << ": " << result.summary();
  }

  void expectTolerated(const image::Image& changed, int pixelsChanged, const char* what) const {
    ASSERT_GT(pixelsChanged, 0) << what << ": the change did not alter the frame";
    const auto result = compare(changed);
    std::printf("  %s: %d pixels: %s\n", what, pixelsChanged, result.summary().c_str());
    EXPECT_TRUE(result.passed()) << what << " (" << pixelsChanged << " pixels) failed against "
                                 << golden_.string() << ": " << result.summary();
  }

  GoldenSettings settings_;
  fs::path golden_;
  image::Image frame_;
};

// One test per demo (one render, one process under ctest), each check in its own trace.
TEST_P(GoldenSensitivity, CatchesSmallRealChangesToleratesRounding) {
  {
    SCOPED_TRACE("(a) a few pixels");
    image::Image img = frame_;
    const int n = changeFewPixels(img, 4);
    EXPECT_EQ(n, 4);
    expectCaught(img, n, "4 pixels set to the far end of their range");
  }
  {
    SCOPED_TRACE("(b) a shifted object");
    image::Image img = frame_;
    expectCaught(img, shiftScene(img, 2), "the scene shifted 2 px to the right");
  }
  {
    SCOPED_TRACE("(c) a colour change");
    image::Image img = frame_;
    expectCaught(img, rotateColours(img), "the coloured pixels' channels rotated (RGB -> GBR)");
  }
  {
    // Every colour channel off by up to 2 levels: a different rounding of the same picture.
    SCOPED_TRACE("tolerated: rounding");
    image::Image img = frame_;
    expectTolerated(img, addRoundingNoise(img, 2, 12345),
                    "every colour channel moved by up to 2 levels");
  }
  {
    // 0.05 % of the pixels (28 at 320x180), on the sharpest edges, a quarter of the way
    // across the edge: one of the 4 MSAA samples falling on the other side.
    SCOPED_TRACE("tolerated: MSAA sample flips");
    image::Image img = frame_;
    expectTolerated(img, flipEdgeSamples(img, frame_.width * frame_.height / 2000),
                    "edge pixels moved a quarter of the way across their edge");
  }
}

INSTANTIATE_TEST_SUITE_P(Demos, GoldenSensitivity, ::testing::ValuesIn(registryDemoNames()),
                         testNameOf);

}  // namespace
}  // namespace opensim::golden
