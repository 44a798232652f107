// The tiers of compareImages: bytes, hard cap, idiff's pixel rule, the perceptual tier.
#include <gtest/gtest.h>

#include <cmath>

#include "image/compare.h"
#include "test_images.h"

namespace opensim::image {
namespace {

using testing::scene;
using testing::uniform;
using testing::withNoise;
using testing::withPixels;

constexpr int W = 160, H = 90;

TEST(CompareTiers, IdenticalBytesAreIdenticalWithZeroFigures) {
  const Image a = scene(W, H);
  const CompareResult r = compareImages(a, a);
  EXPECT_EQ(r.verdict, Verdict::Identical);
  EXPECT_EQ(r.decidedBy, Tier::Bytes);
  EXPECT_EQ(r.maxError, 0);
  EXPECT_EQ(r.pixelsOverFail, 0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(r.idiffExitCode(), 0);
}

TEST(CompareTiers, ColourUnderZeroAlphaDoesNotCount) {
  // idiff associates alpha: (10,20,30,0) and (90,20,30,0) are both (0,0,0,0).
  const CompareResult r = compareImages(uniform(8, 8, 10, 20, 30, 0), uniform(8, 8, 90, 20, 30, 0));
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.maxError, 0);
}

TEST(CompareTiers, AssociatedAlphaTruncatesLikeOpenImageIO) {
  // floor(200 * 128 / 255) = 100 = floor(201 * 128 / 255): no difference at all.
  EXPECT_EQ(compareImages(uniform(4, 4, 200, 9, 9, 128), uniform(4, 4, 201, 9, 9, 128)).maxError,
            0);
  // floor(202 * 128 / 255) = 101: one level.
  const CompareResult r =
      compareImages(uniform(4, 4, 200, 9, 9, 128), uniform(4, 4, 202, 9, 9, 128));
  EXPECT_NEAR(r.maxError, 1.0 / 255, 1e-7);
}

TEST(CompareTiers, OnePixelOverTheThresholdFailsUnlessItsShareIsAllowed) {
  const Image e = scene(100, 100);
  const Image a = withPixels(e, 1, 10);  // one pixel, R + 10 levels
  CompareOptions o;
  CompareResult r = compareImages(e, a, o);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.decidedBy, Tier::Pixel);
  EXPECT_EQ(r.pixelsOverFail, 1);
  EXPECT_NEAR(r.maxError, 10.0 / 255, 1e-6);
  EXPECT_EQ(r.maxX, 7);
  EXPECT_EQ(r.maxY, 5);
  EXPECT_EQ(r.maxChannel, 0);
  o.failPercent = 0.0101;  // 1.01 pixels of 10000 allowed
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Pass);
  // idiff reads the percentage as a float: 0.01f % of 10000 is 0.99999998 pixels, not 1.
  o.failPercent = 0.01;
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Fail);
  o.failPercent = 0;
  o.fail = 10.5 / 255;  // the difference is under the threshold
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Pass);
}

TEST(CompareTiers, HardFailOverridesTheAllowedShareAndThePerceptualTier) {
  const Image e = scene(W, H);
  const Image a = withNoise(e, 8);
  CompareOptions o;
  o.failPercent = 100;
  o.hardFail = 4.0 / 255;
  o.metric = Metric::FLIP;
  const CompareResult r = compareImages(e, a, o);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.decidedBy, Tier::HardFail);
  o.hardFail = 8.5 / 255;  // the noise never exceeds 8 levels
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Pass);
}

TEST(CompareTiers, MeanRmsAndPsnrOfAUniformOneLevelChange) {
  // R + 1 level everywhere: per channel errors (1/255, 0, 0, 0).
  const CompareResult r = compareImages(uniform(16, 16, 100, 0, 0), uniform(16, 16, 101, 0, 0));
  // Tolerances: the channel values are floats near 0.4, resolved to 3e-8.
  const double level = 1.0 / 255;
  EXPECT_NEAR(r.meanError, level / 4, 3e-8);
  EXPECT_NEAR(r.rmsError, level / 2, 3e-8);
  EXPECT_NEAR(r.psnr, 20 * std::log10(2 * 255.0), 1e-3);
  EXPECT_EQ(r.pixelsOverFail, 256);
  EXPECT_DOUBLE_EQ(r.percentOverFail, 100);
}

TEST(CompareTiers, AllowFailuresOverridesEvenTheHardCap) {
  const Image e = scene(W, H);
  const Image a = withPixels(e, 3, 90);
  CompareOptions o;
  o.hardFail = 0.1;
  EXPECT_EQ(compareImages(e, a, o).decidedBy, Tier::HardFail);
  o.allowFailures = 3;
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Pass);
  o.allowFailures = 2;
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Fail);
}

TEST(CompareTiers, AHardCapBelowTheThresholdOnlyBitesOncePixelsFail) {
  // idiff 2.4: no pixel over -fail means PASS before -hardfail is looked at.
  const Image e = scene(W, H);
  const Image a = withPixels(e, 3, 10);
  CompareOptions o;
  o.fail = 20.0 / 255;
  o.hardFail = 5.0 / 255;
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Pass);
  o.fail = 9.0 / 255;
  o.failPercent = 100;
  EXPECT_EQ(compareImages(e, a, o).decidedBy, Tier::HardFail);
}

TEST(CompareTiers, WarnMirrorsIdiffAndNeverFails) {
  // Warnings arise only when some pixels fail but within the allowed share.
  const Image e = scene(W, H);
  const Image a = withPixels(e, 3, 2);
  CompareOptions o;
  o.fail = 3.0 / 255;  // nothing fails: a plain pass, whatever the warn thresholds
  EXPECT_FALSE(compareImages(e, a, o).warned);
  o.fail = 1.5 / 255;
  o.failPercent = 1;                           // 3 of 14400 pixels fail, 1% allowed
  EXPECT_TRUE(compareImages(e, a, o).warned);  // default warn 1e-6
  EXPECT_EQ(compareImages(e, a, o).idiffExitCode(), 1);
  o.warn = 2.5 / 255;
  EXPECT_FALSE(compareImages(e, a, o).warned);
  EXPECT_EQ(compareImages(e, a, o).idiffExitCode(), 0);
  o.hardWarn = 1.5 / 255;
  EXPECT_TRUE(compareImages(e, a, o).warned);
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Pass);
}

// Noise of +-2 levels: sigma^2 = 2 levels^2 on one image. FLIP: the colour blur (about one
// pixel) leaves HyAB well under one just-noticeable step (2.3). SSIM on flat ground:
// DSSIM = s^2 / (2 (s^2 + C2)) = 2 / (2 (2 + 58.5)) = 0.017 < 0.05 (C2 = (0.03 * 255)^2).
TEST(CompareTiers, PerceptualTierForgivesFaintNoiseThatThePixelTierRejects) {
  const Image e = scene(W, H);
  const Image a = withNoise(e, 2);
  CompareOptions o;
  EXPECT_EQ(compareImages(e, a, o).verdict, Verdict::Fail);
  for (Metric m : {Metric::FLIP, Metric::SSIM}) {
    o.metric = m;
    const CompareResult r = compareImages(e, a, o);
    EXPECT_EQ(r.verdict, Verdict::Pass) << toString(m) << ": " << r.summary();
    EXPECT_EQ(r.decidedBy, Tier::Perceptual);
    EXPECT_EQ(r.idiffExitCode(), 2);  // idiff alone would have failed it
    EXPECT_GT(r.pixelsOverFail, W * H / 2);
  }
}

TEST(CompareTiers, PerceptualTierStillCatchesSmallRealChanges) {
  const Image e = scene(W, H);
  const std::uint8_t redder[3] = {200, 120, 40};  // the disc, 30 levels less red
  const Image changes[] = {scene(W, H, 1, 0), scene(W, H, 0, 2), scene(W, H, 0, 0, redder),
                           withPixels(e, 5, 80), withPixels(e, 5, 80, 2)};
  CompareOptions o;
  o.metric = Metric::FLIP;
  for (const Image& a : changes) {
    const CompareResult r = compareImages(e, a, o);
    EXPECT_EQ(r.verdict, Verdict::Fail) << r.summary();
    EXPECT_EQ(r.decidedBy, Tier::Perceptual);
  }
}

TEST(CompareTiers, SsimCatchesShiftsButForgivesAFlatColourShift) {
  const Image e = scene(W, H);
  CompareOptions o;
  o.metric = Metric::SSIM;
  EXPECT_EQ(compareImages(e, scene(W, H, 1, 0), o).verdict, Verdict::Fail);
  // Inside the flat disc only SSIM's luminance term changes: for R 230 -> 200,
  // (2ab + C1) / (a^2 + b^2 + C1) = 0.990, DSSIM 0.005. This is why FLIP is the
  // recommended perceptual metric for goldens.
  const std::uint8_t redder[3] = {200, 120, 40};
  const CompareResult r = compareImages(e, scene(W, H, 0, 0, redder), o);
  const double a = 230 / 255.0, b = 200 / 255.0;
  const double luminance = (2 * a * b + 1e-4) / (a * a + b * b + 1e-4);
  EXPECT_LT((1 - luminance) / 2, r.perceptualThreshold);
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.summary();
}

TEST(CompareTiers, DifferentSizesThrowNamingBothSizes) {
  try {
    compareImages(Image(4, 3), Image(3, 4));
    FAIL() << "no exception";
  } catch (const CompareError& e) {
    EXPECT_NE(std::string(e.what()).find("4x3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3x4"), std::string::npos) << e.what();
  }
}

TEST(CompareTiers, BadOptionsAreRejectedByName) {
  const Image a = uniform(2, 2, 1, 2, 3);
  CompareOptions o;
  o.failPercent = 101;
  EXPECT_THROW(compareImages(a, a, o), std::invalid_argument);
  o = {};
  o.fail = -1;
  try {
    compareImages(a, a, o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fail"), std::string::npos);
  }
  EXPECT_THROW(parseMetric("psnr"), std::invalid_argument);
  EXPECT_EQ(parseMetric("FLIP"), Metric::FLIP);
}

TEST(CompareTiers, DefaultFlipThresholdIsOneJustNoticeableStep) {
  EXPECT_DOUBLE_EQ(defaultPerceptualThreshold(Metric::FLIP), flipColorErrorForHyAB(2.3));
  EXPECT_GT(defaultPerceptualThreshold(Metric::FLIP), 0.05);
  EXPECT_LT(defaultPerceptualThreshold(Metric::FLIP), 0.2);
}

}  // namespace
}  // namespace opensim::image
