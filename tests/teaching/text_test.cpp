// Readable text: the font covers the characters the overlays use, and the title is at least
// 3 % of the frame's height at any resolution.
#include <gtest/gtest.h>

#include "demos/demo.h"
#include "demos/frame_source.h"
#include "render/context.h"
#include "render/font.h"
#include "render/renderer.h"

namespace opensim {
namespace {

TEST(Font, CoversTheOverlaysCharacters) {
  const render::Font& font = render::Font::sans();
  for (char32_t c : std::u32string(U"ωΔt²→—×θ∇")) {
    EXPECT_TRUE(font.hasGlyph(c)) << "U+" << std::hex << static_cast<unsigned>(c);
    EXPECT_FALSE(font.rasterize(c, 24).coverage.empty());
  }
  EXPECT_FALSE(font.hasGlyph(U'\u4E2D')) << "a glyph DejaVu Sans lacks is reported missing";
}

TEST(Font, DecodesUtf8AndReplacesMalformedBytes) {
  EXPECT_EQ(render::decodeUtf8("Δt ω² → x"), U"Δt ω² → x");
  EXPECT_EQ(render::decodeUtf8("a\xC3"), U"a\uFFFD");  // truncated sequence
  EXPECT_EQ(render::decodeUtf8("\xFF"
                               "b"),
            U"\uFFFDb");  // not a lead byte
}

// Rows (top, bottom) holding bright pixels in the image, or (-1, -1).
std::pair<int, int> inkRows(const image::Image& img) {
  int top = -1, bottom = -1;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.pixel(x, y)[0] > 128) {
        if (top < 0) top = y;
        bottom = y;
        break;
      }
    }
  }
  return {top, bottom};
}

image::Image renderText(int width, int height, const std::string& text, float pixelHeight) {
  render::OffscreenContext context({width, height, 4});
  render::Renderer renderer(context, OPENSIM_SHADER_DIR);
  render::Camera camera;
  render::Background black;
  black.top = black.bottom = render::Color(0, 0, 0, 1);
  renderer.beginFrame(camera, black);
  renderer.drawText(4, 4, text, pixelHeight, {1, 1, 1, 1});
  return renderer.finishFrame();
}

TEST(TitleText, CapitalsAreAtLeastThreePercentOfTheHeight) {
  for (auto [w, h] : {std::pair{640, 360}, std::pair{1920, 1080}}) {
    const image::Image img = renderText(w, h, "HTE", demos::titleSizes(h).title);
    const auto [top, bottom] = inkRows(img);
    ASSERT_GE(top, 0) << w << "x" << h << ": nothing drawn";
    EXPECT_GE(bottom - top + 1, 0.03 * h) << w << "x" << h;
    EXPECT_LT(bottom - top + 1, 0.06 * h) << w << "x" << h << ": a title, not a headline";
  }
}

TEST(TitleText, IsAntiAliased) {
  // Coverage between 0 and 1 on the edges of round letters: grey levels, not only two.
  const image::Image img = renderText(320, 180, "ωOo", 40);
  int intermediate = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const int v = img.pixel(x, y)[0];
      intermediate += v > 40 && v < 215;
    }
  }
  EXPECT_GT(intermediate, 30);
}

TEST(TitleText, WidthFollowsTheGlyphs) {
  EXPECT_GT(render::Renderer::textWidth("WWW", 20), render::Renderer::textWidth("iii", 20));
  EXPECT_EQ(render::Renderer::textWidth("", 20), 0);
}

}  // namespace
}  // namespace opensim

namespace opensim {
namespace {

// Pixels in the bottom-left legend corner close to `colour` (the overlay's own colour).
int legendPixels(const demos::Overlays& overlays, const render::Color& colour) {
  const int w = 960, h = 540;
  render::OffscreenContext context({w, h, 4});
  render::Renderer renderer(context, OPENSIM_SHADER_DIR);
  const demos::Assets assets = demos::Assets(OPENSIM_SOURCE_ASSETS);
  const demos::DemoInfo& info = demos::findDemo("rope");
  auto demo = info.make({}, assets);
  const demos::Overlays none;  // the scene without overlays: only the legend differs
  demos::DrawContext dc{renderer, none, assets, w, h};
  demo->draw(dc);
  demos::drawTitle(renderer, info, *demo, h, overlays);
  const image::Image img = renderer.finishFrame();
  int near = 0;
  for (int y = h * 3 / 4; y < h; ++y) {
    for (int x = 0; x < w / 4; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      const float dr = float(p[0]) / 255 - colour.x(), dg = float(p[1]) / 255 - colour.y(),
                  db = float(p[2]) / 255 - colour.z();
      near += dr * dr + dg * dg + db * db < 0.05f;
    }
  }
  return near;
}

TEST(Legend, NamesTheOverlaysThatAreOnInTheirColours) {
  demos::Overlays on;
  on.velocities = on.springs = true;
  EXPECT_GT(legendPixels(on, render::palette::velocity), 20);
  EXPECT_GT(legendPixels(on, render::palette::spring), 20);
  EXPECT_EQ(legendPixels(on, render::palette::force), 0) << "forces are off: no red entry";
  EXPECT_EQ(legendPixels(demos::Overlays{}, render::palette::velocity), 0);
}

}  // namespace
}  // namespace opensim
