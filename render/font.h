// A TrueType font rasterised with stb_truetype: anti-aliased glyph bitmaps and metrics at
// any pixel size, for the renderer's text. No GL here. The default is DejaVu Sans (Debian
// fonts-dejavu-core), which covers the Greek, sub/superscripts and arrows the overlays use.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace opensim::render {

// One glyph's coverage (0..255), rows top to bottom. (left, top) is the bitmap's top-left
// corner relative to the pen on the baseline, in pixels (top < 0: above the baseline).
struct GlyphBitmap {
  int width = 0, height = 0, left = 0, top = 0;
  std::vector<std::uint8_t> coverage;
};

class Font {
 public:
  // Throws RenderError naming the file if it is missing or not a TrueType font.
  explicit Font(const std::filesystem::path& ttf);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // DejaVu Sans from $OPENSIM_FONT or /usr/share/fonts/truetype/dejavu/, loaded once.
  static const Font& sans();

  bool hasGlyph(char32_t codepoint) const;
  // Pixel sizes are line heights: ascent - descent = pixelHeight.
  float ascent(float pixelHeight) const;
  // The pen's advance after `codepoint` when `next` follows (kerning included; next 0: none).
  float advance(char32_t codepoint, char32_t next, float pixelHeight) const;
  float width(std::u32string_view text, float pixelHeight) const;
  GlyphBitmap rasterize(char32_t codepoint, float pixelHeight) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// UTF-8 to code points; a malformed sequence becomes U+FFFD (the text still shows).
std::u32string decodeUtf8(std::string_view text);

}  // namespace opensim::render
