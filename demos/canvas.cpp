#include "demos/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "render/font.h"

namespace opensim::demos {
namespace {

// Rasterising a glyph costs far more than blending it: the strip redraws the same few
// characters every frame, so each (code point, size) is rasterised once per thread.
const render::GlyphBitmap& glyph(char32_t c, float pixelHeight) {
  thread_local std::map<std::pair<char32_t, int>, render::GlyphBitmap> cache;
  const auto key = std::make_pair(c, int(std::lround(pixelHeight * 8)));
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache.emplace(key, render::Font::sans().rasterize(c, pixelHeight)).first;
  return it->second;
}

}  // namespace

void Canvas::blend(int x, int y, const render::Color& c, float coverage) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
  const float a = std::clamp(c.w() * coverage, 0.0f, 1.0f);
  if (a <= 0) return;
  std::uint8_t* p = image_.pixel(x, y);
  for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::lround(p[k] + (c[k] * 255 - p[k]) * a));
  p[3] = 255;
}

void Canvas::fill(int x, int y, int w, int h, const render::Color& colour) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(image_.width, x + w), y1 = std::min(image_.height, y + h);
  if (colour.w() < 1) {
    for (int py = y0; py < y1; ++py)
      for (int px = x0; px < x1; ++px) blend(px, py, colour, 1);
    return;
  }
  // Opaque (the panels' backgrounds, a fifth of a 720p frame): written, not blended.
  const std::uint8_t pixel[4] = {std::uint8_t(std::lround(colour.x() * 255)),
                                 std::uint8_t(std::lround(colour.y() * 255)),
                                 std::uint8_t(std::lround(colour.z() * 255)), 255};
  for (int py = y0; py < y1; ++py)
    for (int px = x0; px < x1; ++px) std::memcpy(image_.pixel(px, py), pixel, 4);
}

void Canvas::line(double x0, double y0, double x1, double y1, const render::Color& colour,
                  double width) {
  const double r = width / 2, dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  const double reach2 = (r + 0.5) * (r + 0.5);
  const int left = int(std::floor(std::min(x0, x1) - r - 1)),
            right = int(std::ceil(std::max(x0, x1) + r + 1)),
            top = int(std::floor(std::min(y0, y1) - r - 1)),
            bottom = int(std::ceil(std::max(y0, y1) + r + 1));
  for (int py = std::max(0, top); py <= std::min(image_.height - 1, bottom); ++py) {
    for (int px = std::max(0, left); px <= std::min(image_.width - 1, right); ++px) {
      // Distance from the pixel's centre to the segment; coverage falls off over one pixel.
      const double cx = px + 0.5 - x0, cy = py + 0.5 - y0;
      const double t = len2 > 0 ? std::clamp((cx * dx + cy * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = cx - t * dx, ey = cy - t * dy, d2 = ex * ex + ey * ey;
      if (d2 >= reach2) continue;  // most of the box: no square root
      const double coverage = std::clamp(r + 0.5 - std::sqrt(d2), 0.0, 1.0);
      if (coverage > 0) blend(px, py, colour, float(coverage));
    }
  }
}

void Canvas::text(int x, int y, std::string_view utf8, float pixelHeight,
                  const render::Color& colour) {
  const render::Font& font = render::Font::sans();
  const std::u32string text = render::decodeUtf8(utf8);
  const float baseline = float(y) + font.ascent(pixelHeight);
  float pen = float(x);
  for (size_t i = 0; i < text.size(); ++i) {
    const render::GlyphBitmap& g = glyph(text[i], pixelHeight);
    const int gx = int(std::lround(pen)) + g.left, gy = int(std::lround(baseline)) + g.top;
    for (int row = 0; row < g.height; ++row)
      for (int col = 0; col < g.width; ++col) {
        const std::uint8_t cover = g.coverage[size_t(row) * g.width + col];
        if (cover) blend(gx + col, gy + row, colour, cover / 255.0f);
      }
    pen += font.advance(text[i], i + 1 < text.size() ? text[i + 1] : 0, pixelHeight);
  }
}

int Canvas::textWidth(std::string_view utf8, float pixelHeight) {
  return int(std::ceil(render::Font::sans().width(render::decodeUtf8(utf8), pixelHeight)));
}

}  // namespace opensim::demos
