// FLIP: the fast streaming implementation against the paper's formulas.
#include "image/flip.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "flip_reference.h"
#include "test_images.h"

namespace opensim::image {
namespace {

using testing::scene;
using testing::uniform;
using testing::withNoise;

// On two flat patches every filter passes the colour through unchanged (its weights sum
// to one, edges are clamped) and every feature response is zero, so FLIP is the colour
// remap of the HyAB distance between the two colours, computed here independently.
double flatPatchFlip(const std::uint8_t (&p)[3], const std::uint8_t (&q)[3]) {
  double a[3], b[3];
  for (int c = 0; c < 3; ++c) {
    a[c] = testing::srgbToLinear(p[c] / 255.0), b[c] = testing::srgbToLinear(q[c] / 255.0);
  }
  return testing::remapColour(testing::hyab(testing::huntLabOf(a), testing::huntLabOf(b)));
}

TEST(Flip, IdenticalImagesScoreZeroEverywhere) {
  const Image a = scene(64, 40);
  const std::vector<float> m = flipErrorMap(a, a);
  EXPECT_EQ(*std::max_element(m.begin(), m.end()), 0.0f);
}

// Fast-maths error (relative < 1e-6) and float sums of Y ~ 100 (resolution ~1e-5 in L*)
// stay far below 1e-4 after the remap, whose slope is 0.95 / (0.4 cmax) ~ 0.06 per HyAB
// unit; 1e-4 is one tenth of the 3-digit precision FLIP is read at.
constexpr double kTolerance = 1e-4;

TEST(Flip, FlatPatchesScoreTheRemappedHyabDistance) {
  const std::uint8_t colours[][3] = {{0, 0, 0},      {255, 255, 255}, {0, 255, 0},    {0, 0, 255},
                                     {200, 100, 50}, {190, 110, 60},  {128, 128, 128}};
  for (const auto& p : colours)
    for (const auto& q : colours) {
      const std::vector<float> m =
          flipErrorMap(uniform(24, 20, p[0], p[1], p[2]), uniform(24, 20, q[0], q[1], q[2]));
      const auto [lo, hi] = std::minmax_element(m.begin(), m.end());
      EXPECT_NEAR(*lo, flatPatchFlip(p, q), kTolerance);
      EXPECT_NEAR(*hi, flatPatchFlip(p, q), kTolerance);
    }
}

TEST(Flip, GreenAgainstBlueIsTheLargestErrorAndBlackWhiteIsAnalytic) {
  const std::vector<float> gb = flipErrorMap(uniform(8, 8, 0, 255, 0), uniform(8, 8, 0, 0, 255));
  EXPECT_NEAR(gb[27], 1.0, kTolerance);
  // Black to white: HyAB = 100 (L* 0 to 100, no chroma), 100^0.7 = 25.12 > 0.4 cmax.
  const double cmax = std::pow(flipMaxHyAB(), 0.7), pc = 0.4 * cmax;
  const double expected = 0.95 + 0.05 * (std::pow(100.0, 0.7) - pc) / (cmax - pc);
  const std::vector<float> bw = flipErrorMap(uniform(8, 8, 0, 0, 0), uniform(8, 8, 255, 255, 255));
  EXPECT_NEAR(bw[27], expected, kTolerance);
  EXPECT_NEAR(flipColorErrorForHyAB(100), expected, 1e-12);
}

TEST(Flip, MatchesTheDirectImplementationOnStructuredImages) {
  const Image ref = scene(48, 32);
  const Image tests[] = {scene(48, 32, 1, 0), withNoise(ref, 6),
                         scene(48, 32, 0, 0, {40, 200, 90})};
  for (const Image& test : tests) {
    const std::vector<float> fast = flipErrorMap(ref, test);
    const std::vector<double> slow = testing::referenceFlip(ref, test, kFlipDefaultPixelsPerDegree);
    double worst = 0;
    for (size_t i = 0; i < fast.size(); ++i) worst = std::max(worst, std::abs(fast[i] - slow[i]));
    EXPECT_LT(worst, kTolerance);
    EXPECT_GT(*std::max_element(slow.begin(), slow.end()), 0.1);  // the pairs do differ
  }
}

TEST(Flip, MatchesTheDirectImplementationAcrossStripsAndThreads) {
  // 600 columns are three 256-column strips, shared between threads: the seams between
  // strips (and between threads) must not show.
  const Image ref = scene(600, 24), test = withNoise(scene(600, 24, 1, 1), 10);
  const std::vector<float> fast = flipErrorMap(ref, test);
  const std::vector<double> slow = testing::referenceFlip(ref, test, kFlipDefaultPixelsPerDegree);
  for (size_t i = 0; i < fast.size(); ++i) ASSERT_NEAR(fast[i], slow[i], kTolerance) << i % 600;
  EXPECT_EQ(fast, flipErrorMap(ref, test));  // and the same bits every time
}

TEST(Flip, OtherViewingDistancesMatchToo) {
  const Image ref = scene(40, 30), test = scene(40, 30, 0, 1);
  for (double ppd : {20.0, 40.0}) {
    const std::vector<float> fast = flipErrorMap(ref, test, ppd);
    const std::vector<double> slow = testing::referenceFlip(ref, test, ppd);
    for (size_t i = 0; i < fast.size(); ++i) ASSERT_NEAR(fast[i], slow[i], kTolerance) << i;
  }
}

TEST(Flip, IsSymmetricAndBounded) {
  const Image a = scene(64, 40), b = withNoise(scene(64, 40, 2, 1), 20);
  const std::vector<float> ab = flipErrorMap(a, b), ba = flipErrorMap(b, a);
  for (size_t i = 0; i < ab.size(); ++i) {
    ASSERT_NEAR(ab[i], ba[i], kTolerance);
    ASSERT_GE(ab[i], 0.0f);
    ASSERT_LE(ab[i], 1.0f + kTolerance);
  }
}

TEST(Flip, RejectsBadInput) {
  EXPECT_THROW(flipErrorMap(Image(4, 4), Image(4, 5)), std::invalid_argument);
  EXPECT_THROW(flipErrorMap(Image(4, 4), Image(4, 4), 0), std::invalid_argument);
}

}  // namespace
}  // namespace opensim::image
