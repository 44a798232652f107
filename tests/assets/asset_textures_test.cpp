// The committed textures: sizes, seamless tiling where the demos repeat them, and sprites that
// fade to nothing before their square's edge (additive blending would show the quad).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "image/image.h"

namespace {

namespace fs = std::filesystem;
using opensim::image::Image;
using opensim::image::loadImage;

const fs::path kTextures = fs::path(OPENSIM_COMMITTED_ASSETS_DIR) / "textures";

struct TextureCase {
  const char* file;
  int width, height;
  bool tilesX, tilesY;
};

// Mean absolute RGB difference between column a and column b (or rows, when vertical).
double lineDifference(const Image& img, int a, int b, bool vertical) {
  const int n = vertical ? img.height : img.width;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t* p = vertical ? img.pixel(a, i) : img.pixel(i, a);
    const std::uint8_t* q = vertical ? img.pixel(b, i) : img.pixel(i, b);
    for (int c = 0; c < 3; ++c) sum += std::abs(int(p[c]) - int(q[c]));
  }
  return sum / (3.0 * n);
}

// The wrap-around seam (last line next to the first) must look like any other line boundary
// in the same phase of the texture's 32-pixel structure (checker squares, 4-pixel threads):
// within 50% of the mean of those interior boundaries, plus one grey level.
void expectSeamless(const Image& img, bool vertical) {
  const int n = vertical ? img.width : img.height;
  double interior = 0;
  int count = 0;
  for (int k = 32; k < n; k += 32) {
    interior += lineDifference(img, k - 1, k, vertical);
    ++count;
  }
  interior /= count;
  const double seam = lineDifference(img, n - 1, 0, vertical);
  EXPECT_LE(seam, 1.5 * interior + 1.0)
      << (vertical ? "left/right" : "top/bottom") << " seam shows: " << seam << " vs " << interior;
}

class Texture : public ::testing::TestWithParam<TextureCase> {};

TEST_P(Texture, HasItsSizeAndTilesWhereRepeated) {
  const TextureCase t = GetParam();
  const Image img = loadImage(kTextures / t.file);
  ASSERT_EQ(img.width, t.width);
  ASSERT_EQ(img.height, t.height);
  if (t.tilesX) expectSeamless(img, true);
  if (t.tilesY) expectSeamless(img, false);
}

INSTANTIATE_TEST_SUITE_P(Textures, Texture,
                         ::testing::Values(TextureCase{"water.png", 512, 512, true, true},
                                           TextureCase{"cloth.png", 512, 512, true, true},
                                           TextureCase{"checker.png", 256, 256, true, true},
                                           TextureCase{"planet.png", 256, 128, true, false},
                                           TextureCase{"sun.png", 256, 128, true, false},
                                           TextureCase{"fire_sprite.png", 128, 128, false, false},
                                           TextureCase{"spark.png", 64, 64, false, false}));

double luminanceTimesAlpha(const std::uint8_t* p) {
  return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) * p[3] / 255.0;
}

class Sprite : public ::testing::TestWithParam<const char*> {};

TEST_P(Sprite, FadesOutBeforeTheBorderFromABrightCentre) {
  const Image img = loadImage(kTextures / GetParam());
  const int n = img.width;
  for (int i = 0; i < n; ++i) {
    for (const std::uint8_t* p :
         {img.pixel(i, 0), img.pixel(i, n - 1), img.pixel(0, i), img.pixel(n - 1, i)}) {
      ASSERT_EQ(p[3], 0) << GetParam() << ": the border is not transparent";
    }
  }
  const std::uint8_t* centre = img.pixel(n / 2, n / 2);
  EXPECT_GE(centre[3], 200);
  // What an additive blend adds falls off from the centre outwards along each axis.
  const double atCentre = luminanceTimesAlpha(centre);
  const double halfway = luminanceTimesAlpha(img.pixel(n / 2 + n / 4, n / 2));
  const double nearRim = luminanceTimesAlpha(img.pixel(n / 2 + 7 * n / 16, n / 2));
  EXPECT_GT(atCentre, halfway);
  EXPECT_GT(halfway, nearRim);
}

INSTANTIATE_TEST_SUITE_P(Sprites, Sprite, ::testing::Values("fire_sprite.png", "spark.png"));

TEST(FireSprite, WhiteYellowCoreOrangeBody) {
  const Image img = loadImage(kTextures / "fire_sprite.png");
  const std::uint8_t* core = img.pixel(64, 64);
  EXPECT_GE(core[0], 240);  // red and green both high: white-yellow
  EXPECT_GE(core[1], 200);
  int orange = 0, counted = 0;
  for (int x = 64 + 24; x < 64 + 40; ++x) {  // the body, a third to two thirds out
    const std::uint8_t* p = img.pixel(x, 64);
    if (p[3] < 20) continue;
    ++counted;
    orange += (p[0] > p[1] && p[1] > p[2]) ? 1 : 0;
  }
  ASSERT_GT(counted, 0);
  EXPECT_EQ(orange, counted) << "the body should be orange-red (R > G > B)";
}

}  // namespace
