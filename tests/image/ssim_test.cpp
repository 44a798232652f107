// SSIM: the streaming implementation against the formula evaluated directly.
#include "image/ssim.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_images.h"

namespace opensim::image {
namespace {

using testing::scene;
using testing::uniform;
using testing::withNoise;

// Direct evaluation: 11 x 11 Gaussian window, clamped borders, lowest of R, G, B.
std::vector<double> referenceSsim(const Image& a, const Image& b) {
  const int w = a.width, h = a.height, r = 5;
  double k[11], sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-i * i / (2 * kSsimSigma * kSsimSigma));
  for (double& v : k) v /= sum;
  std::vector<double> out(static_cast<size_t>(w) * h, 1.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        double ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
        for (int v = -r; v <= r; ++v)
          for (int u = -r; u <= r; ++u) {
            const int xx = std::clamp(x + u, 0, w - 1), yy = std::clamp(y + v, 0, h - 1);
            const double wt = k[u + r] * k[v + r];
            const double pa = a.pixel(xx, yy)[c] / 255.0, pb = b.pixel(xx, yy)[c] / 255.0;
            ma += wt * pa, mb += wt * pb, aa += wt * pa * pa, bb += wt * pb * pb,
                ab += wt * pa * pb;
          }
        const double s = (2 * ma * mb + kSsimC1) * (2 * (ab - ma * mb) + kSsimC2) /
                         ((ma * ma + mb * mb + kSsimC1) * (aa - ma * ma + bb - mb * mb + kSsimC2));
        double& o = out[static_cast<size_t>(y) * w + x];
        o = std::min(o, s);
      }
  return out;
}

// The fast path keeps its moments in float: values centred on 0.5 make them <= 0.25, two
// passes of 11 taps round each by at most 22 * 2^-25 relative, so each variance is off by
// <= 2.5e-7 and the sum of two, divided by at least C2 = 9e-4, moves SSIM by <= 5.5e-4.
constexpr double kFloatMoments = 6e-4;

TEST(Ssim, IdenticalImagesScoreOne) {
  const Image a = scene(50, 30);
  for (float v : ssimMap(a, a)) ASSERT_NEAR(v, 1.0f, kFloatMoments);
}

TEST(Ssim, FlatPatchesScoreTheLuminanceTermAlone) {
  // No variance anywhere: SSIM = (2ab + C1) / (a^2 + b^2 + C1) of the worst channel.
  const std::vector<float> m = ssimMap(uniform(16, 16, 200, 50, 90), uniform(16, 16, 180, 50, 90));
  const double a = 200 / 255.0, b = 180 / 255.0;
  for (float v : m)
    ASSERT_NEAR(v, (2 * a * b + kSsimC1) / (a * a + b * b + kSsimC1), kFloatMoments);
}

TEST(Ssim, MatchesTheDirectFormula) {
  const Image ref = scene(48, 32);
  for (const Image& test : {withNoise(ref, 4), scene(48, 32, 1, 1)}) {
    const std::vector<float> fast = ssimMap(ref, test);
    const std::vector<double> slow = referenceSsim(ref, test);
    for (size_t i = 0; i < fast.size(); ++i) ASSERT_NEAR(fast[i], slow[i], kFloatMoments) << i;
  }
}

TEST(Ssim, RejectsDifferentSizes) {
  EXPECT_THROW(ssimMap(Image(4, 4), Image(5, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace opensim::image
