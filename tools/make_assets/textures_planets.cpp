// Equirectangular maps for the planets demo. Each pixel samples the noise at its point on the
// unit sphere, so the map is seamless in longitude and not pinched at the poles.
#include <cmath>
#include <functional>
#include <numbers>

#include "tools/make_assets/procedural.h"
#include "tools/make_assets/textures.h"

namespace opensim::assets {
namespace {

constexpr int kWidth = 256, kHeight = 128;

// Calls shade(x, y, z, latitude) for each pixel's point on the unit sphere (y is the pole axis).
image::Image sampleSphere(const std::function<Rgb(double, double, double, double)>& shade) {
  image::Image img(kWidth, kHeight);
  for (int row = 0; row < kHeight; ++row) {
    const double lat = std::numbers::pi * (0.5 - (row + 0.5) / kHeight);
    for (int col = 0; col < kWidth; ++col) {
      const double lon = 2 * std::numbers::pi * (col + 0.5) / kWidth;
      const double x = std::cos(lat) * std::cos(lon), z = std::cos(lat) * std::sin(lon);
      putPixel(img, col, row, shade(x, std::sin(lat), z, lat));
    }
  }
  return img;
}

}  // namespace

image::Image makePlanetTexture() {
  const Rgb stops[] = {{0.05, 0.14, 0.38},
                       {0.14, 0.34, 0.66},
                       {0.32, 0.58, 0.84},
                       {0.62, 0.82, 0.94},
                       {0.90, 0.95, 0.98}};
  return sampleSphere([&](double x, double y, double z, double lat) {
    // Belts by latitude, bent by large-scale turbulence; each belt gets its own brightness from
    // a 1D noise in latitude, so they are not all alike.
    const double warp = fbm3(x * 1.6, y * 1.6, z * 1.6, 4, 0.5, 71);
    const double bent = lat + 0.12 * warp;
    const double bands = 0.5 + 0.5 * std::sin(bent * 9.0);
    const double beltTone = fbm3(0.3, bent * 2.5, 0.7, 3, 0.5, 73);
    const double streaks = fbm3(x * 3.0, y * 14.0, z * 3.0, 4, 0.55, 72);
    double t = 0.2 + 0.55 * bands + 0.45 * beltTone + 0.2 * streaks;
    // A storm oval in the southern belts: a dark ring around a pale eye.
    const double lat0 = -0.42, lon0 = 2.0;
    const double sx = x - std::cos(lat0) * std::cos(lon0), sy = y - std::sin(lat0);
    const double sz = z - std::cos(lat0) * std::sin(lon0);
    const double d = std::sqrt((sx * sx + sz * sz) / 0.02 + (sy * sy) / 0.006);
    t = mix(t, 0.1, 0.8 * std::exp(-(d - 1.0) * (d - 1.0) * 6.0));
    t = mix(t, 0.98, std::exp(-d * d * 2.5));
    const double polar = smoothstep(1.05, 1.5, std::fabs(lat));  // darker polar hoods
    return ramp(stops, 5, t) * (1.0 - 0.3 * polar);
  });
}

image::Image makeSunTexture() {
  const Rgb stops[] = {{0.70, 0.22, 0.02},
                       {0.95, 0.45, 0.05},
                       {1.0, 0.70, 0.15},
                       {1.0, 0.88, 0.45},
                       {1.0, 0.98, 0.80}};
  return sampleSphere([&](double x, double y, double z, double) {
    const double granules = fbm3(x * 14.0, y * 14.0, z * 14.0, 3, 0.5, 81);
    const double cells = fbm3(x * 4.0, y * 4.0, z * 4.0, 5, 0.55, 82);
    double t = 0.58 + 0.6 * cells + 0.35 * granules;
    // A few dark spots where a low-frequency field peaks.
    const double spots = smoothstep(0.37, 0.47, fbm3(x * 2.5 + 9, y * 2.5, z * 2.5, 3, 0.5, 83));
    t -= 0.5 * spots;
    return ramp(stops, 5, t);
  });
}

}  // namespace opensim::assets
