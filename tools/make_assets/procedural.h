// Building blocks for the procedural textures: colours, a seeded hash, tileable fractal Perlin
// noise and tileable Voronoi cells. Everything is a pure function of its arguments, so the
// textures come out byte-identical on every run.
#pragma once

#include <cstdint>

#include "image/image.h"

namespace opensim::assets {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

inline Rgb operator*(Rgb c, double s) {
  return {c.r * s, c.g * s, c.b * s};
}
inline Rgb operator+(Rgb a, Rgb b) {
  return {a.r + b.r, a.g + b.g, a.b + b.b};
}
inline Rgb operator*(Rgb a, Rgb b) {
  return {a.r * b.r, a.g * b.g, a.b * b.b};
}

double clamp01(double x);
double smoothstep(double edge0, double edge1, double x);
double mix(double a, double b, double t);
Rgb mix(Rgb a, Rgb b, double t);

// A colour ramp through `count` evenly spaced stops, t in [0, 1].
Rgb ramp(const Rgb* stops, int count, double t);

// A well-mixed 64-bit hash (splitmix64 finaliser) of a seed and up to three integers, and the
// same as a double in [0, 1).
std::uint64_t hash64(std::uint64_t seed, std::int64_t a, std::int64_t b = 0, std::int64_t c = 0);
double hashUnit(std::uint64_t seed, std::int64_t a, std::int64_t b = 0, std::int64_t c = 0);

// Fractal Perlin noise over the unit square that tiles with period 1 in s and t: the first
// octave has `cells` lattice cells per period (a power of two), each further octave twice as
// many, weighted by gain^k. Roughly in [-1, 1]. `z` picks a slice (a second, unrelated field).
double tileableFbm(double s, double t, int cells, int octaves, double gain, int seed,
                   double z = 0.0);

// Same, summing |noise| (billowy "turbulence"), roughly in [0, 1].
double tileableTurbulence(double s, double t, int cells, int octaves, double gain, int seed,
                          double z = 0.0);

// Non-tiling fractal Perlin noise in 3D (for textures sampled on a sphere), roughly in [-1, 1].
double fbm3(double x, double y, double z, int octaves, double gain, int seed);

// Distances (in cell units) from (s, t) to the nearest and second-nearest of one jittered point
// per cell of a cells x cells grid on the torus: F2 - F1 is small along the cell borders.
struct VoronoiDistances {
  double f1 = 0, f2 = 0;
};
VoronoiDistances tileableVoronoi(double s, double t, int cells, std::uint64_t seed);

// Stores a colour (clamped to [0, 1], rounded) and an alpha into pixel (x, y).
void putPixel(image::Image& img, int x, int y, Rgb c, double alpha = 1.0);

}  // namespace opensim::assets
