// Text overlay: glyphs of a TrueType font (render/font.h), rasterised once per size into a
// coverage atlas and drawn as textured quads on whole pixels, so they stay sharp.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "render/font.h"
#include "render/renderer_impl.h"

namespace opensim::render {

struct GlyphAtlas {
  static constexpr int kSize = 1024;
  struct Entry {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels from the pen on the baseline
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
    bool blank = true;  // nothing to draw (a space)
  };
  GLuint texture = 0;
  int shelfX = 0, shelfY = 0, shelfHeight = 0;
  std::map<std::pair<char32_t, float>, Entry> entries;

  GlyphAtlas() {
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    const std::vector<std::uint8_t> zeros(size_t(kSize) * kSize, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kSize, kSize, 0, GL_RED, GL_UNSIGNED_BYTE, zeros.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  ~GlyphAtlas() { glDeleteTextures(1, &texture); }
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  // The glyph's entry, rasterised into the atlas on first use; nullptr when the atlas is full.
  const Entry* find(char32_t c, float pixelHeight) {
    const auto key = std::make_pair(c, pixelHeight);
    if (auto it = entries.find(key); it != entries.end()) return &it->second;
    const GlyphBitmap b = Font::sans().rasterize(c, pixelHeight);
    Entry e;
    if (!b.coverage.empty()) {
      if (b.width + 1 > kSize || b.height + 1 > kSize) {
        throw RenderError("drawText: a glyph of " + std::to_string(b.height) +
                          " px does not fit the glyph atlas");
      }
      if (shelfX + b.width + 1 > kSize) {  // next shelf; one texel of gap against bleeding
        shelfX = 0;
        shelfY += shelfHeight + 1;
        shelfHeight = 0;
      }
      if (shelfY + b.height + 1 > kSize) return nullptr;
      glBindTexture(GL_TEXTURE_2D, texture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexSubImage2D(GL_TEXTURE_2D, 0, shelfX, shelfY, b.width, b.height, GL_RED, GL_UNSIGNED_BYTE,
                      b.coverage.data());
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      const auto f = [](int v) { return static_cast<float>(v); };
      e = {f(b.left),
           f(b.top),
           f(b.left + b.width),
           f(b.top + b.height),
           f(shelfX) / kSize,
           f(shelfY) / kSize,
           f(shelfX + b.width) / kSize,
           f(shelfY + b.height) / kSize,
           false};
      shelfX += b.width + 1;
      shelfHeight = std::max(shelfHeight, b.height);
    }
    return &entries.emplace(key, e).first->second;
  }
  void clear() {
    entries.clear();
    shelfX = shelfY = shelfHeight = 0;
  }
};

namespace {

struct GlyphVertex {
  float x, y, u, v;  // the layout createBuffers gives the text VAO
};

// Quads for `text` with its top-left at (x, y); false when the atlas filled up on the way.
bool layOut(GlyphAtlas& atlas, const std::u32string& text, int x, int y, float pixelHeight,
            std::vector<GlyphVertex>& quads) {
  const Font& font = Font::sans();
  const float baseline = std::round(static_cast<float>(y) + font.ascent(pixelHeight));
  float pen = static_cast<float>(x);
  quads.clear();
  for (size_t i = 0; i < text.size(); ++i) {
    const GlyphAtlas::Entry* e = atlas.find(text[i], pixelHeight);
    if (!e) return false;
    if (!e->blank) {
      const float px = std::round(pen);
      quads.insert(quads.end(), {{px + e->x0, baseline + e->y0, e->u0, e->v0},
                                 {px + e->x1, baseline + e->y0, e->u1, e->v0},
                                 {px + e->x1, baseline + e->y1, e->u1, e->v1},
                                 {px + e->x0, baseline + e->y1, e->u0, e->v1}});
    }
    pen += font.advance(text[i], i + 1 < text.size() ? text[i + 1] : 0, pixelHeight);
  }
  return true;
}

}  // namespace

int Renderer::textWidth(std::string_view text, float pixelHeight) {
  return static_cast<int>(std::ceil(Font::sans().width(decodeUtf8(text), pixelHeight)));
}

void Renderer::drawText(int x, int y, std::string_view text, float pixelHeight,
                        const Color& color) {
  Impl& s = *impl_;
  s.requireFrame("drawText");
  if (!(pixelHeight > 0) || !std::isfinite(pixelHeight)) {
    throw RenderError("drawText: pixelHeight " + std::to_string(pixelHeight) + ", expected > 0");
  }
  if (text.empty()) return;
  if (!s.glyphs) s.glyphs = std::make_shared<GlyphAtlas>();
  const std::u32string codepoints = decodeUtf8(text);
  std::vector<GlyphVertex> quads;
  if (!layOut(*s.glyphs, codepoints, x, y, pixelHeight, quads)) {
    s.glyphs->clear();  // full of other sizes: start again with this string's glyphs only
    if (!layOut(*s.glyphs, codepoints, x, y, pixelHeight, quads)) {
      throw RenderError("drawText: the glyphs of a " + std::to_string(text.size()) +
                        "-byte string at " + std::to_string(pixelHeight) +
                        " px do not fit the glyph atlas");
    }
  }
  const auto quadCount = static_cast<GLsizei>(quads.size() / 4);
  if (quadCount == 0) return;
  const GLsizei indexCount = quadCount * 6;
  glBindVertexArray(s.textVao);
  streamBuffer(GL_ARRAY_BUFFER, s.textVertices, quads.data(), quads.size() * sizeof(GlyphVertex));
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
  s.text->set("atlas", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.glyphs->texture);
  glDisable(GL_DEPTH_TEST);
  s.applyBlend(Blend::Alpha);
  // A shadow down-right keeps light text readable on light backgrounds.
  const float shadow = std::max(1.0f, std::round(pixelHeight / 16));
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
