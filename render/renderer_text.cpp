// Text overlay: stb_easy_font builds each glyph from little rectangles, drawn here as
// triangles in pixel coordinates (MSAA smooths them when scaled).
#include <cmath>
#include <string>
#include <vector>

#include "render/renderer_impl.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace opensim::render {
namespace {

constexpr float kFontLineHeight = 12;  // stb_easy_font's units per line

struct GlyphVertex {
  float x, y, z;
  unsigned char rgba[4];
};

}  // namespace

int Renderer::textWidth(std::string_view text, float pixelHeight) {
  std::string copy(text);
  return static_cast<int>(std::ceil(static_cast<float>(stb_easy_font_width(copy.data())) *
                                    pixelHeight / kFontLineHeight));
}

void Renderer::drawText(int x, int y, std::string_view text, float pixelHeight,
                        const Color& color) {
  Impl& s = *impl_;
  s.requireFrame("drawText");
  if (!(pixelHeight > 0) || !std::isfinite(pixelHeight)) {
    throw RenderError("drawText: pixelHeight " + std::to_string(pixelHeight) + ", expected > 0");
  }
  if (text.empty()) return;
  std::string copy(text);
  std::vector<GlyphVertex> quads(copy.size() * 80 + 64);  // ~270 bytes a character
  const int quadCount = stb_easy_font_print(0, 0, copy.data(), nullptr, quads.data(),
                                            static_cast<int>(quads.size() * sizeof(GlyphVertex)));
  if (quadCount == 0) return;
  const float scale = pixelHeight / kFontLineHeight;
  for (int i = 0; i < quadCount * 4; ++i) {
    quads[i].x = static_cast<float>(x) + quads[i].x * scale;
    quads[i].y = static_cast<float>(y) + quads[i].y * scale;
  }
  const auto indexCount = static_cast<GLsizei>(quadCount * 6);
  glBindVertexArray(s.textVao);
  streamBuffer(GL_ARRAY_BUFFER, s.textVertices, quads.data(),
               static_cast<size_t>(quadCount) * 4 * sizeof(GlyphVertex));
  if (indexCount > s.textIndexCapacity) {
    std::vector<std::uint32_t> indices;
    for (std::uint32_t q = 0; q < static_cast<std::uint32_t>(quadCount); ++q) {
      indices.insert(indices.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
    }
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    s.textIndexCapacity = indexCount;
  }
  s.text->use();
  s.text->set("viewport", s.viewport());
  glDisable(GL_DEPTH_TEST);
  s.applyBlend(Blend::Alpha);
  // A shadow one font pixel down-right keeps light text readable on light backgrounds.
  const float shadow = std::max(1.0f, std::round(scale));
  s.text->set("offset", Eigen::Vector2f(shadow, shadow));
  s.text->set("color", Color(0, 0, 0, 0.6f * color.w()));
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  s.text->set("offset", Eigen::Vector2f(0, 0));
  s.text->set("color", color);
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace opensim::render
