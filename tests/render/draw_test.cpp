// Known primitives at a small size, with pixel values derived from the blend equations.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "tests/render/test_scenes.h"

namespace opensim::render {
namespace {

using testing::blackBackground;
using testing::frontCamera;

constexpr int kSize = 64;

// The 64x64 frame of frontCamera(10) maps world (x, y) on z = 0 to pixel
// ((x / 10 + 1) * 32, (1 - y / 10) * 32): 3.2 pixels per unit, rows top-down.
int column(float x) {
  return static_cast<int>((x / 10 + 1) * kSize / 2);
}
int row(float y) {
  return static_cast<int>((1 - y / 10) * kSize / 2);
}

struct Rgb {
  int r, g, b;
};
Rgb at(const image::Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return {p[0], p[1], p[2]};
}
void expectNear(const Rgb& got, const Rgb& want, int tolerance, const char* where) {
  EXPECT_NEAR(got.r, want.r, tolerance) << where;
  EXPECT_NEAR(got.g, want.g, tolerance) << where;
  EXPECT_NEAR(got.b, want.b, tolerance) << where;
}

class DrawTest : public ::testing::Test {
 protected:
  OffscreenContext context{{kSize, kSize, 4}};
  Renderer renderer{context, OPENSIM_SHADER_DIR};

  image::Image redTriangle() {
    renderer.beginFrame(frontCamera(), blackBackground());
    MeshData tri;
    tri.positions = {{-5, -5, 0}, {5, -5, 0}, {0, 5, 0}};
    tri.indices = {0, 1, 2};
    Material red;
    red.color = {1, 0, 0, 1};
    red.lit = false;
    renderer.drawMesh(tri, red);
    return renderer.finishFrame();
  }
};

TEST_F(DrawTest, RedTriangleInsideIsRedAndOutsideIsBackground) {
  const image::Image img = redTriangle();
  ASSERT_EQ(img.width, kSize);
  ASSERT_EQ(img.height, kSize);
  // Unlit red survives the sRGB round trip exactly; black background stays 0.
  expectNear(at(img, 32, 40), {255, 0, 0}, 0, "centre, inside");
  expectNear(at(img, column(-3), row(-4)), {255, 0, 0}, 0, "near the bottom-left, inside");
  expectNear(at(img, column(-3), row(3.5f)), {0, 0, 0}, 0, "left of the apex, outside");
  expectNear(at(img, 2, 2), {0, 0, 0}, 0, "top-left corner, outside");
  expectNear(at(img, 32, row(-7)), {0, 0, 0}, 0, "below the base, outside");
  // Row-major top-down: the apex (narrow part) is near the top of the image.
  EXPECT_EQ(img.pixel(32, row(4))[0], 255);
  EXPECT_EQ(img.pixel(column(-4), row(4))[0], 0);
  for (size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255) << "alpha";
}

TEST_F(DrawTest, AnOverriddenCameraIsTheOneEveryFrameUses) {
  // A sweep's tiles: the camera of one is the camera of all until the override is lifted.
  Camera far = frontCamera();
  far.eye *= 3;
  const image::Image reference = redTriangle();
  renderer.overrideCamera(far);
  const image::Image overridden = redTriangle();  // beginFrame(frontCamera()) inside
  EXPECT_EQ(renderer.camera().eye, far.eye);
  EXPECT_NE(overridden.rgba, reference.rgba) << "drawn from three times as far";
  renderer.overrideCamera(std::nullopt);
  EXPECT_EQ(redTriangle().rgba, reference.rgba);
  EXPECT_EQ(renderer.camera().eye, frontCamera().eye);
}

TEST_F(DrawTest, TriangleEdgesAreAntiAliasedByMsaa) {
  // With 4 samples a pixel crossed by the slanted edge holds 1..3 covered samples: red is
  // then strictly between 0 and 255 (k/4 of full red after the resolve).
  const image::Image img = redTriangle();
  int partial = 0;
  for (int y = row(4); y <= row(-4); ++y) {
    for (int x = 0; x < 32; ++x) {
      const int r = img.pixel(x, y)[0];
      if (r > 0 && r < 255) ++partial;
    }
  }
  // The edge moves half a pixel a row; a row may miss all four sample points of a pixel
  // (the pattern spans 7/8 of a pixel across the edge), so ask for half the rows.
  EXPECT_GE(partial, (row(-4) - row(4)) / 2);

  OffscreenContext aliased({kSize, kSize, 1});
  Renderer plain(aliased, OPENSIM_SHADER_DIR);
  plain.beginFrame(frontCamera(), blackBackground());
  MeshData tri;
  tri.positions = {{-5, -5, 0}, {5, -5, 0}, {0, 5, 0}};
  tri.indices = {0, 1, 2};
  Material red;
  red.color = {1, 0, 0, 1};
  red.lit = false;
  plain.drawMesh(tri, red);
  const image::Image hard = plain.finishFrame();
  for (size_t i = 0; i < hard.rgba.size(); i += 4) {
    ASSERT_TRUE(hard.rgba[i] == 0 || hard.rgba[i] == 255) << "no MSAA, no partial pixels";
  }
}

TEST_F(DrawTest, AdditiveSpritesSumWhereTheyOverlap) {
  // A flat white texture, so each sprite adds exactly colour * alpha (GL_SRC_ALPHA, GL_ONE).
  image::Image whitePixels(8, 8);
  std::fill(whitePixels.rgba.begin(), whitePixels.rgba.end(), 255);
  const Texture white(whitePixels);
  renderer.beginFrame(frontCamera(), blackBackground());
  const Vec3f left(-3, 0, 0), right(3, 0, 0);  // size 10: [-8, 2] and [-2, 8] overlap in x
  const Color a(120 / 255.f, 60 / 255.f, 0, 0.5f), b(0, 60 / 255.f, 200 / 255.f, 0.5f);
  renderer.drawSprites(std::span(&left, 1), std::span(&a, 1), 10, &white, Blend::Additive);
  renderer.drawSprites(std::span(&right, 1), std::span(&b, 1), 10, &white, Blend::Additive);
  const image::Image img = renderer.finishFrame();
  expectNear(at(img, column(-5), row(0)), {60, 30, 0}, 1, "left sprite only");
  expectNear(at(img, column(5), row(0)), {0, 30, 100}, 1, "right sprite only");
  expectNear(at(img, column(0), row(0)), {60, 60, 100}, 1, "overlap: the sum");
  expectNear(at(img, column(-9.5f), row(0)), {0, 0, 0}, 0, "outside both");
}

TEST_F(DrawTest, SpriteTextureColourReachesTheScreen) {
  // White sprite colour, opaque texel, additive over black: the pixel is the texel itself.
  image::Image olive(8, 8);
  for (int i = 0; i < 64; ++i) {
    const std::uint8_t texel[4] = {100, 180, 40, 255};
    std::copy(texel, texel + 4, olive.rgba.begin() + 4 * i);
  }
  const Texture tex(olive);
  renderer.beginFrame(frontCamera(), blackBackground());
  const Vec3f centre(0, 0, 0);
  const Color white(1, 1, 1, 1);
  renderer.drawSprites(std::span(&centre, 1), std::span(&white, 1), 8, &tex, Blend::Additive);
  expectNear(at(renderer.finishFrame(), 32, 32), {100, 180, 40}, 1, "sprite centre");
}

TEST_F(DrawTest, AlphaSpritesAreSortedBackToFront) {
  image::Image whitePixels(8, 8);
  std::fill(whitePixels.rgba.begin(), whitePixels.rgba.end(), 255);
  const Texture white(whitePixels);
  renderer.beginFrame(frontCamera(), blackBackground());
  // Given near first: only sorting makes the near (red) one end up on top.
  const std::vector<Vec3f> centres = {{0, 0, 2}, {0, 0, -2}};
  const std::vector<Color> colours = {{1, 0, 0, 0.6f}, {0, 0, 1, 0.6f}};
  renderer.drawSprites(centres, colours, 4, &white, Blend::Alpha);
  const image::Image img = renderer.finishFrame();
  // Far blue over black: (0, 0, 0.6); near red over that: (0.6, 0, 0.4 * 0.6).
  expectNear(at(img, 32, 32), {153, 0, 61}, 1, "red over blue");
}

TEST_F(DrawTest, TextureTexelsReachTheScreenUpright) {
  // 8x8 texture, four 4x4 quadrants: inside each, bilinear filtering sees one colour only.
  image::Image quadrants(8, 8);
  const std::uint8_t colours[4][4] = {
      {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {200, 150, 50, 255}};
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const std::uint8_t* c = colours[(y / 4) * 2 + x / 4];  // top-left, top-right, ...
      std::copy(c, c + 4, quadrants.pixel(x, y));
    }
  }
  const Texture tex(quadrants);
  renderer.beginFrame(frontCamera(), blackBackground());
  MeshData quad;
  quad.positions = {{-8, -8, 0}, {8, -8, 0}, {8, 8, 0}, {-8, 8, 0}};
  quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // uv (0, 0) = the picture's bottom-left
  quad.indices = {0, 1, 2, 0, 2, 3};
  Material m;
  m.texture = &tex;
  m.lit = false;
  renderer.drawMesh(quad, m);
  const image::Image img = renderer.finishFrame();
  expectNear(at(img, column(-4), row(4)), {255, 0, 0}, 1, "top-left texel");
  expectNear(at(img, column(4), row(4)), {0, 255, 0}, 1, "top-right texel");
  expectNear(at(img, column(-4), row(-4)), {0, 0, 255}, 1, "bottom-left texel");
  expectNear(at(img, column(4), row(-4)), {200, 150, 50}, 1, "bottom-right texel");
}

TEST_F(DrawTest, LitSurfaceFollowsLambertInLinearLight) {
  // A white unit-normal quad facing +z, light along -z at 60 degrees: diffuse = cos 60 = 0.5.
  renderer.beginFrame(frontCamera(), blackBackground(),
                      Light{Vec3f(0, -std::sqrt(3.f) / 2, -0.5f), Vec3f(1, 1, 1), 0});
  MeshData quad;
  quad.positions = {{-8, -8, 0}, {8, -8, 0}, {8, 8, 0}, {-8, 8, 0}};
  quad.normals.assign(4, Vec3f::UnitZ());
  quad.indices = {0, 1, 2, 0, 2, 3};
  Material m;
  m.specular = 0;
  renderer.drawMesh(quad, m);
  const image::Image img = renderer.finishFrame();
  // Linear 0.5 encodes to sRGB 0.7354 -> 187.5; a gamma-unaware shader would give 128.
  expectNear(at(img, 32, 32), {188, 188, 188}, 1, "half-lit white");
}

TEST_F(DrawTest, GroundIsLitUnderTheTargetAndFadesOutAtItsRim) {
  // Looking straight down from 30 units with a 45 degree field of view: 64 px span
  // 2 * 30 tan 22.5 = 24.9 units, 2.58 px a unit. Light straight down, no ambient.
  renderer.beginFrame(Camera::orbit({0, 0, 0}, 30, 0, 90), blackBackground(),
                      Light{Vec3f(0, -1, 0), Vec3f(1, 1, 1), 0});
  renderer.drawGround(0, 10, 0, {0.5f, 0.5f, 0.5f, 1});
  const image::Image img = renderer.finishFrame();
  // Blinn-Phong in linear light: diffuse 1 times the colour, plus the ground's specular
  // 0.05 (the half vector is the normal when light and eye are both overhead).
  const auto toLinear = [](double c) { return std::pow((c + 0.055) / 1.055, 2.4); };
  const auto toSrgb = [](double c) { return 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
  const int lit = static_cast<int>(std::lround(255 * toSrgb(toLinear(0.5) + 0.05)));  // 140
  expectNear(at(img, 32, 32), {lit, lit, lit}, 1, "fully lit");
  // 23 px diagonally off the centre is (8.9, 8.9) units: inside the 20x20 square but
  // 12.6 units out, beyond the fading rim at radius 10.
  for (const auto& [x, y] : {std::pair{55, 55}, {9, 9}, {55, 9}, {9, 55}}) {
    expectNear(at(img, x, y), {0, 0, 0}, 0, "beyond the rim");
  }
  // 3.9 units out the highlight has dropped to cos(3.7 deg)^32 = 0.93 of its peak.
  expectNear(at(img, 32 + 10, 32), {lit, lit, lit}, 1, "3.9 units out: before the fade");
}

TEST_F(DrawTest, SpheresPointsLinesAndTextCoverWhereTheyAre) {
  renderer.beginFrame(frontCamera(), blackBackground());
  const std::vector<Vec3f> sphere = {{-5, 5, 0}};
  renderer.drawSpheres(sphere, 2, {1, 1, 1, 1});
  const std::vector<Vec3f> point = {{5, 5, 0}};
  renderer.drawPoints(point, 6, {0, 1, 0, 1});
  const std::vector<Vec3f> line = {{-8, -3, 0}, {8, -3, 0}};
  renderer.drawLines(line, {1, 0, 0, 1}, 3);
  renderer.drawText(2, 50, "HI", 12, {1, 1, 1, 1});  // a 12 px line
  const image::Image img = renderer.finishFrame();
  EXPECT_GT(img.pixel(column(-5), row(5))[0], 40) << "sphere centre is lit";
  EXPECT_EQ(at(img, column(-5), row(8.5f)).r, 0) << "above the sphere";
  expectNear(at(img, column(5), row(5)), {0, 255, 0}, 0, "point centre");
  expectNear(at(img, column(5) + 6, row(5)), {0, 0, 0}, 0, "beside the 6 px point");
  expectNear(at(img, 32, row(-3)), {255, 0, 0}, 0, "on the 3 px line");
  expectNear(at(img, 32, row(-3) + 4), {0, 0, 0}, 0, "4 px below the line");
  int textPixels = 0;
  for (int y = 50; y < 62; ++y) {
    for (int x = 2; x < 16; ++x) textPixels += img.pixel(x, y)[1] > 128;
  }
  EXPECT_GT(textPixels, 6) << "the letters drew";
}

TEST(PointsTest, PointsAreRoundWithAndWithoutMsaa) {
  for (int samples : {1, 4}) {
    OffscreenContext context({kSize, kSize, samples});
    Renderer renderer(context, OPENSIM_SHADER_DIR);
    renderer.beginFrame(frontCamera(), blackBackground());
    const Vec3f centre(0, 0, 0);  // lands on pixel corner (32, 32)
    renderer.drawPoints(std::span(&centre, 1), 12, {1, 1, 1, 1});
    const image::Image img = renderer.finishFrame();
    // Radius 6 px: a pixel 2.5 px from the centre is inside; the bounding square's corner
    // pixel (centre 5.5 px off in x and y, 7.8 px away) is outside the disk.
    EXPECT_EQ(img.pixel(34, 34)[0], 255) << samples << " samples";
    EXPECT_EQ(img.pixel(37, 37)[0], 0) << samples << " samples";
    EXPECT_EQ(img.pixel(26, 26)[0], 0) << samples << " samples";
  }
}

TEST(DeterminismTest, SameStateTwiceGivesIdenticalBytes) {
  OffscreenContext context({160, 90, 4});
  Renderer renderer(context, OPENSIM_SHADER_DIR);
  testing::ShowcaseScene scene(renderer);
  scene.draw(0.5);
  const image::Image first = renderer.finishFrame();
  scene.draw(1.5);  // something else in between
  renderer.finishFrame();
  scene.draw(0.5);
  const image::Image second = renderer.finishFrame();
  EXPECT_EQ(first.rgba, second.rgba);

  OffscreenContext otherContext({160, 90, 4});
  Renderer otherRenderer(otherContext, OPENSIM_SHADER_DIR);
  testing::ShowcaseScene otherScene(otherRenderer);
  otherScene.draw(0.5);
  EXPECT_EQ(first.rgba, otherRenderer.finishFrame().rgba) << "a fresh context and renderer";
}

}  // namespace
}  // namespace opensim::render
