#include "render/font.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "render/error.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wcast-qual"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#pragma GCC diagnostic ignored "-Wshadow"
#endif
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace opensim::render {

struct Font::Impl {
  std::vector<unsigned char> data;  // stbtt_fontinfo points into it
  stbtt_fontinfo info{};
  int ascent = 0, descent = 0;

  float scale(float pixelHeight) const { return stbtt_ScaleForPixelHeight(&info, pixelHeight); }
  int glyph(char32_t c) const { return stbtt_FindGlyphIndex(&info, static_cast<int>(c)); }
};

Font::Font(const std::filesystem::path& ttf) : impl_(std::make_unique<Impl>()) {
  std::ifstream in(ttf, std::ios::binary);
  if (!in) {
    throw RenderError("font " + ttf.string() +
                      ": cannot open (install fonts-dejavu-core, or set OPENSIM_FONT)");
  }
  impl_->data.assign(std::istreambuf_iterator<char>(in), {});
  const int offset = stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
  if (impl_->data.empty() || offset < 0 ||
      !stbtt_InitFont(&impl_->info, impl_->data.data(), offset)) {
    throw RenderError("font " + ttf.string() + ": not a TrueType font");
  }
  int lineGap = 0;
  stbtt_GetFontVMetrics(&impl_->info, &impl_->ascent, &impl_->descent, &lineGap);
}

Font::~Font() = default;

const Font& Font::sans() {
  static const Font font([] {
    const char* env = std::getenv("OPENSIM_FONT");
    return std::filesystem::path(env && *env ? env
                                             : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  }());
  return font;
}

bool Font::hasGlyph(char32_t codepoint) const {
  return impl_->glyph(codepoint) != 0;
}

float Font::ascent(float pixelHeight) const {
  return static_cast<float>(impl_->ascent) * impl_->scale(pixelHeight);
}

float Font::advance(char32_t codepoint, char32_t next, float pixelHeight) const {
  const int g = impl_->glyph(codepoint);
  int advance = 0, lsb = 0;
  stbtt_GetGlyphHMetrics(&impl_->info, g, &advance, &lsb);
  if (next != 0) advance += stbtt_GetGlyphKernAdvance(&impl_->info, g, impl_->glyph(next));
  return static_cast<float>(advance) * impl_->scale(pixelHeight);
}

float Font::width(std::u32string_view text, float pixelHeight) const {
  float w = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    w += advance(text[i], i + 1 < text.size() ? text[i + 1] : 0, pixelHeight);
  }
  return w;
}

GlyphBitmap Font::rasterize(char32_t codepoint, float pixelHeight) const {
  const int g = impl_->glyph(codepoint);
  const float s = impl_->scale(pixelHeight);
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  stbtt_GetGlyphBitmapBox(&impl_->info, g, s, s, &x0, &y0, &x1, &y1);
  GlyphBitmap b{x1 - x0, y1 - y0, x0, y0, {}};
  if (b.width <= 0 || b.height <= 0) return GlyphBitmap{};  // a space
  b.coverage.resize(static_cast<size_t>(b.width) * static_cast<size_t>(b.height));
  stbtt_MakeGlyphBitmap(&impl_->info, b.coverage.data(), b.width, b.height, b.width, s, s, g);
  return b;
}

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int extra = lead < 0x80         ? 0
                      : (lead >> 5) == 6  ? 1
                      : (lead >> 4) == 14 ? 2
                      : (lead >> 3) == 30 ? 3
                                          : -1;
    char32_t c = extra <= 0 ? lead : lead & (0x3Fu >> extra);  // the lead byte's payload
    bool valid = extra >= 0 && i + static_cast<size_t>(extra) < text.size();
    for (int k = 1; valid && k <= extra; ++k) {
      const auto cont = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
      if ((cont >> 6) != 2) valid = false;
      c = (c << 6) | (cont & 0x3Fu);
    }
    if (!valid) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(c);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

}  // namespace opensim::render
