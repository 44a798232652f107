// The CPU splat path of drawSprites (render/sprite_splat.h): it agrees with GL's quads within
// the golden suite's default tiers, its bytes do not depend on the thread count, and the
// automatic rule sends only many small additive sprites to it.
#include <gtest/gtest.h>

#include <random>

#include "image/compare.h"
#include "image/golden_thresholds.h"
#include "render/renderer.h"
#include "tests/render/test_scenes.h"

namespace opensim::render {
namespace {

using testing::blackBackground;
using testing::frontCamera;

// The golden stills' size and samples (tests/golden/README.md).
constexpr int kWidth = 320, kHeight = 180;

struct Cloud {
  std::vector<Vec3f> centres;
  std::vector<Color> colours;
};

// n sprites in a slab in front of frontCamera(10), bright enough that several overlap to
// saturation in places, dim enough that most pixels do not.
Cloud cloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-16, 16), y(-9, 9), z(-6, 3), c(0.2f, 1.0f);
  Cloud out;
  for (int i = 0; i < n; ++i) {
    out.centres.push_back({x(rng), y(rng), z(rng)});
    out.colours.push_back({c(rng), c(rng), c(rng), 0.6f});
  }
  return out;
}

class SpriteSplatTest : public ::testing::Test {
 protected:
  OffscreenContext context{{kWidth, kHeight, 4}};
  Renderer renderer{context, OPENSIM_SHADER_DIR};

  image::Image draw(const Cloud& c, float size, SpritePath path, const Texture* tex = nullptr) {
    renderer.beginFrame(frontCamera(), blackBackground());
    renderer.drawSprites(c.centres, c.colours, size, tex, Blend::Additive, path);
    return renderer.finishFrame();
  }
  static image::CompareOptions goldenTiers() {
    return image::ThresholdsFile::read(OPENSIM_GOLDEN_THRESHOLDS).defaults.compare;
  }
  static long litPixels(const image::Image& img) {
    long lit = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) lit += img.rgba[i] + img.rgba[i + 1] > 40;
    return lit;
  }
};

// Sprites of about 1.5 to 4 pixels (the size the rule splats) and of 10 to 25 pixels (the
// texture's finer mip levels, where sampling differences would show most).
TEST_F(SpriteSplatTest, AgreesWithGlQuadsWithinTheGoldenTiers) {
  const Cloud c = cloud(3000, 7);
  for (float size : {0.25f, 1.5f}) {
    const image::Image gl = draw(c, size, SpritePath::Gl);
    const image::Image splat = draw(c, size, SpritePath::Splat);
    EXPECT_GT(litPixels(gl), kWidth * kHeight / 20) << "size " << size << ": too little drawn";
    const image::CompareResult r = image::compareImages(gl, splat, goldenTiers());
    EXPECT_TRUE(r.passed()) << "size " << size << ": " << r.summary();
  }
}

// A high-contrast checker texture at the sizes the rule splats (2.8 to 6.4 pixels).
TEST_F(SpriteSplatTest, AgreesWithGlOnATexturedSprite) {
  const std::uint8_t a[4] = {255, 200, 80, 255}, b[4] = {40, 90, 255, 120};
  const Texture checker(testing::checkerImage(4, 8, a, b));
  const Cloud c = cloud(2000, 3);
  const image::Image gl = draw(c, 0.5f, SpritePath::Gl, &checker);
  const image::Image splat = draw(c, 0.5f, SpritePath::Splat, &checker);
  const image::CompareResult r = image::compareImages(gl, splat, goldenTiers());
  EXPECT_TRUE(r.passed()) << r.summary();
}

// The comparison above can fail: the same sprites half a unit (1.6 pixels) to the side do not
// pass.
TEST_F(SpriteSplatTest, TheTiersTellAShiftedCloudApart) {
  Cloud c = cloud(3000, 7), shifted = c;
  for (auto& p : shifted.centres) p.x() += 0.5f;
  const image::CompareResult r = image::compareImages(
      draw(c, 0.5f, SpritePath::Gl), draw(shifted, 0.5f, SpritePath::Splat), goldenTiers());
  EXPECT_FALSE(r.passed()) << r.summary();
}

TEST_F(SpriteSplatTest, SameBytesForAnyThreadCount) {
  const Cloud c = cloud(60000, 11);
  renderer.setSplatThreads(1);
  const image::Image one = draw(c, 0.3f, SpritePath::Splat);
  for (int threads : {2, 3, 8}) {
    renderer.setSplatThreads(threads);
    EXPECT_EQ(draw(c, 0.3f, SpritePath::Splat).rgba, one.rgba) << threads << " threads";
  }
}

// Below kSplatRule.minCount, Auto is GL; at it, the small sprites are splatted (bytes differ
// from GL's, as the tiers allow) and the ones over maxPixels are left to GL.
TEST_F(SpriteSplatTest, AutoFollowsTheRule) {
  const Cloud few = cloud(int(kSplatRule.minCount) - 1, 5);
  EXPECT_EQ(draw(few, 0.3f, SpritePath::Auto).rgba, draw(few, 0.3f, SpritePath::Gl).rgba);
  const Cloud many = cloud(int(kSplatRule.minCount), 5);
  EXPECT_EQ(draw(many, 0.3f, SpritePath::Auto).rgba, draw(many, 0.3f, SpritePath::Splat).rgba);
  EXPECT_NE(draw(many, 0.3f, SpritePath::Auto).rgba, draw(many, 0.3f, SpritePath::Gl).rgba);
  // At 320x180 and 90 degrees, a unit at distance 10 is 9 pixels: 1.2 units is 10.8 pixels at
  // z = 0 (over maxPixels = 8), so every sprite nearer than z = -3.5 goes to GL.
  const image::Image big = draw(many, 1.2f, SpritePath::Auto);
  EXPECT_NE(big.rgba, draw(many, 1.2f, SpritePath::Splat).rgba);
}

// One white opaque texel, one sprite of exactly 2 x 2 pixels on pixel corners: each of the four
// pixels gets round(255 c) of each channel, saturating where the frame is already bright; a
// sprite over maxPixels is left to GL and adds nothing.
TEST(SpriteSplatter, AddsTheBlendBytesAndLeavesTheLargeOnes) {
  MipChain white;
  white.levels.emplace_back(1, 1);
  white.levels[0].rgba = {255, 255, 255, 255};
  // Identity view-projection: clip = world, so a 4 x 4 frame maps x, y in [-1, 1] to pixels.
  const SplatFrame frame{Eigen::Matrix4f::Identity(), 1.0f, 4, 4};
  image::Image target(4, 4);
  target.pixel(2, 2)[0] = 200;
  const std::vector<Vec3f> centres{{0, 0, 0}, {0.5f, 0.5f, 0}};
  const std::vector<Color> colours{{0.5f, 0.25f, 1.0f, 1.0f}, {1, 1, 1, 1}};
  SpriteSplatter splatter(2);
  // side in pixels = size * projectionYY * height / 2 / w = size * 2: size 1 is 2 pixels.
  const auto result = splatter.splat(centres, colours, 1.0f, white, frame, 2.5f, target);
  EXPECT_EQ(result.left, std::vector<std::uint32_t>{});
  const auto big = SpriteSplatter(1).splat(centres, colours, 2.0f, white, frame, 2.5f, target);
  EXPECT_EQ(big.left, (std::vector<std::uint32_t>{0, 1}));
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const bool first = x >= 1 && x <= 2 && y >= 1 && y <= 2;
      const bool second = x >= 2 && y >= 2;
      int want[3] = {0, 0, 0};
      if (first) want[0] += 128, want[1] += 64, want[2] += 255;
      if (second) want[0] += 255, want[1] += 255, want[2] += 255;
      if (x == 2 && y == 2) want[0] += 200;
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(target.pixel(x, y)[k], std::min(want[k], 255)) << x << "," << y << " " << k;
      EXPECT_EQ(target.pixel(x, y)[3], 0) << "alpha is left alone";
    }
}

TEST(SpritePath, NamesRoundTripAndABadOneIsNamed) {
  for (SpritePath p : {SpritePath::Auto, SpritePath::Gl, SpritePath::Splat})
    EXPECT_EQ(parseSpritePath(spritePathName(p)), p);
  try {
    parseSpritePath("cpu");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'cpu'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("auto, gl, splat"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace opensim::render
