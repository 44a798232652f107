#include "tools/make_assets/procedural.h"

#include <algorithm>
#include <cmath>

#define STB_PERLIN_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#endif
#include <stb/stb_perlin.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace opensim::assets {

double clamp01(double x) {
  return std::clamp(x, 0.0, 1.0);
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = clamp01((x - edge0) / (edge1 - edge0));
  return t * t * (3 - 2 * t);
}

double mix(double a, double b, double t) {
  return a + (b - a) * t;
}

Rgb mix(Rgb a, Rgb b, double t) {
  return {mix(a.r, b.r, t), mix(a.g, b.g, t), mix(a.b, b.b, t)};
}

Rgb ramp(const Rgb* stops, int count, double t) {
  const double x = clamp01(t) * (count - 1);
  const int i = std::min(static_cast<int>(x), count - 2);
  return mix(stops[i], stops[i + 1], x - i);
}

std::uint64_t hash64(std::uint64_t seed, std::int64_t a, std::int64_t b, std::int64_t c) {
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ull;
  for (std::int64_t v : {a, b, c}) {
    h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
  }
  return h;
}

double hashUnit(std::uint64_t seed, std::int64_t a, std::int64_t b, std::int64_t c) {
  return static_cast<double>(hash64(seed, a, b, c) >> 11) * 0x1.0p-53;
}

namespace {

// One octave of Perlin noise that wraps every `period` lattice cells in x and y.
double wrappedNoise(double x, double y, double z, int period, int seed) {
  return stb_perlin_noise3_seed(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                                period, period, 0, seed);
}

}  // namespace

double tileableFbm(double s, double t, int cells, int octaves, double gain, int seed, double z) {
  double sum = 0, amplitude = 1, norm = 0;
  int period = cells;
  for (int k = 0; k < octaves && period <= 256; ++k, period *= 2, amplitude *= gain) {
    sum += amplitude * wrappedNoise(s * period, t * period, z + 7.31 * k, period, seed + k);
    norm += amplitude;
  }
  return sum / norm;
}

double tileableTurbulence(double s, double t, int cells, int octaves, double gain, int seed,
                          double z) {
  double sum = 0, amplitude = 1, norm = 0;
  int period = cells;
  for (int k = 0; k < octaves && period <= 256; ++k, period *= 2, amplitude *= gain) {
    sum +=
        amplitude * std::fabs(wrappedNoise(s * period, t * period, z + 7.31 * k, period, seed + k));
    norm += amplitude;
  }
  return sum / norm;
}

double fbm3(double x, double y, double z, int octaves, double gain, int seed) {
  double sum = 0, amplitude = 1, norm = 0, frequency = 1;
  for (int k = 0; k < octaves; ++k, frequency *= 2, amplitude *= gain) {
    sum += amplitude * stb_perlin_noise3_seed(static_cast<float>(x * frequency),
                                              static_cast<float>(y * frequency),
                                              static_cast<float>(z * frequency), 0, 0, 0, seed + k);
    norm += amplitude;
  }
  return sum / norm;
}

VoronoiDistances tileableVoronoi(double s, double t, int cells, std::uint64_t seed) {
  const double x = s * cells, y = t * cells;
  const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
  VoronoiDistances d{1e9, 1e9};
  for (int j = -2; j <= 2; ++j) {
    for (int i = -2; i <= 2; ++i) {
      const int gx = cx + i, gy = cy + j;
      // The cell's jittered point depends on the cell modulo the period: the pattern tiles.
      const int wx = ((gx % cells) + cells) % cells, wy = ((gy % cells) + cells) % cells;
      const double px = gx + 0.1 + 0.8 * hashUnit(seed, wx, wy, 0);
      const double py = gy + 0.1 + 0.8 * hashUnit(seed, wx, wy, 1);
      const double dist = std::hypot(px - x, py - y);
      if (dist < d.f1) {
        d.f2 = d.f1;
        d.f1 = dist;
      } else if (dist < d.f2) {
        d.f2 = dist;
      }
    }
  }
  return d;
}

void putPixel(image::Image& img, int x, int y, Rgb c, double alpha) {
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(clamp01(v) * 255.0)); };
  std::uint8_t* p = img.pixel(x, y);
  p[0] = byte(c.r);
  p[1] = byte(c.g);
  p[2] = byte(c.b);
  p[3] = byte(alpha);
}

}  // namespace opensim::assets
