// How the comparison reads a pixel (internal): as OpenImageIO's idiff does, so that our
// numeric verdicts are idiff's. See compare.h for the rule.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace opensim::image::detail {

// Channel c of an RGBA8 pixel with alpha associated the way OpenImageIO's PNG reader does
// it for files without a gamma chunk: integer floor(c * a / 255); alpha itself unchanged.
inline unsigned associated(const std::uint8_t* p, int c) {
  return c == 3 ? p[3] : p[c] * unsigned{p[3]} / 255u;
}

// Byte -> float exactly as OpenImageIO converts uint8 (v * (1.0f / 255), in float).
inline const std::array<float, 256>& byteToFloat() {
  static const std::array<float, 256> lut = [] {
    std::array<float, 256> t{};
    for (int v = 0; v < 256; ++v) t[v] = static_cast<float>(v) * (1.0f / 255.0f);
    return t;
  }();
  return lut;
}

// Difference of channel c between two pixels, as a float (as idiff computes it).
inline float channelError(const std::uint8_t* a, const std::uint8_t* b, int c) {
  const auto& f = byteToFloat();
  return std::fabs(f[associated(a, c)] - f[associated(b, c)]);
}

// The largest channel difference of a pixel: a pixel fails a threshold when this does.
inline float pixelError(const std::uint8_t* a, const std::uint8_t* b) {
  float e = 0;
  for (int c = 0; c < 4; ++c) e = std::max(e, channelError(a, b, c));
  return e;
}

// Asks for the pixels [xStart, xStart + count) of row y (clamped) to be brought into the
// cache. The perceptual metrics read each row in strips of ~1 KB, too short for the
// hardware prefetcher to learn, so they ask for the next row while filtering this one.
template <class ImageT>
inline void prefetchRow(const ImageT& img, int y, int xStart, int count) {
  if (y < 0 || y >= img.height) return;
  const int x0 = std::clamp(xStart, 0, img.width - 1);
  const int x1 = std::clamp(xStart + count, 1, img.width);
  const std::uint8_t* p = img.pixel(x0, y);
  for (int off = 0; off < 4 * (x1 - x0); off += 64) __builtin_prefetch(p + off);
}

}  // namespace opensim::image::detail
