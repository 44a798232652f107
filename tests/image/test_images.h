// Synthetic images for the comparison tests: a small scene and controlled changes to it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "image/image.h"

namespace opensim::image::testing {

inline std::uint8_t clampByte(int v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0, 255));
}

inline Image uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                     std::uint8_t a = 255) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = a;
    }
  return img;
}

// A dark blue gradient with an orange disc and a pale rectangle, shifted by (dx, dy);
// `discColour` recolours the disc. Hard edges, like a render without antialiasing.
inline Image scene(int w, int h, int dx = 0, int dy = 0,
                   const std::uint8_t (&discColour)[3] = {230, 120, 40}) {
  Image img(w, h);
  const double cx = 0.35 * w + dx, cy = 0.5 * h + dy, radius = 0.2 * h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = clampByte(20 + 40 * y / h), p[1] = clampByte(30 + 60 * x / w), p[2] = 90, p[3] = 255;
      if (std::hypot(x - cx, y - cy) < radius)
        p[0] = discColour[0], p[1] = discColour[1], p[2] = discColour[2];
      if (x >= 0.6 * w + dx && x < 0.85 * w + dx && y >= 0.2 * h + dy && y < 0.45 * h + dy)
        p[0] = 210, p[1] = 210, p[2] = 190;
    }
  return img;
}

// Adds independent uniform integer noise in [-amplitude, amplitude] to R, G and B.
inline Image withNoise(const Image& src, int amplitude, unsigned seed = 7) {
  Image img = src;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(-amplitude, amplitude);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    if (i % 4 != 3) img.rgba[i] = clampByte(img.rgba[i] + d(rng));
  }
  return img;
}

// Adds `delta` to channel c of `count` pixels spread over the image.
inline Image withPixels(const Image& src, int count, int delta, int c = 0) {
  Image img = src;
  for (int i = 0; i < count; ++i) {
    const int x = (7 + 13 * i) % img.width, y = (5 + 11 * i) % img.height;
    std::uint8_t* p = img.pixel(x, y);
    p[c] = clampByte(p[c] + delta);
  }
  return img;
}

}  // namespace opensim::image::testing
