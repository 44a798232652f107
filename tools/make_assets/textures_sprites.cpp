// Billboard sprites for additive blending: fire puff and spark. Alpha reaches 0 well inside the
// square, so the quad's edges never show.
#include <cmath>

#include "tools/make_assets/procedural.h"
#include "tools/make_assets/textures.h"

namespace opensim::assets {

image::Image makeFireSprite() {
  constexpr int kSize = 128;
  image::Image img(kSize, kSize);
  // Saturated red-orange where the puff is thin, so faint rims glow red rather than brown.
  const Rgb stops[] = {{0.85, 0.12, 0.0},
                       {1.0, 0.32, 0.02},
                       {1.0, 0.58, 0.08},
                       {1.0, 0.84, 0.32},
                       {1.0, 0.98, 0.88}};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      // Centred coordinates in [-1, 1], y up.
      const double dx = (x + 0.5) / kSize * 2 - 1, dy = 1 - (y + 0.5) / kSize * 2;
      const double r = std::hypot(dx, dy);
      // Turbulence makes the rim ragged (flame tongues) and the inside flicker.
      const double turb = fbm3(dx * 2.0, dy * 2.0, 0.5, 5, 0.55, 61);
      const double swirl = fbm3(dx * 4.5 + 3.1, dy * 4.5, 1.7, 4, 0.6, 62);
      const double ragged = r * (1.0 + 0.5 * turb) + 0.12 * swirl;
      double heat = std::pow(clamp01(1.0 - ragged / 0.85), 1.2);
      heat *= 0.6 + 0.4 * clamp01(0.5 + 0.9 * swirl);
      heat += 0.18 * std::exp(-(r * r) / 0.05);  // a hot core, broad so overlapping puffs merge
      heat *= 1.0 - smoothstep(0.78, 0.97, r);   // exactly 0 before the border, whatever the noise
      heat = clamp01(heat);
      const Rgb colour = ramp(stops, 5, heat);
      // Premultiplied look: the colour fades with the alpha, so the rim adds little light.
      putPixel(img, x, y, colour * std::pow(heat, 0.25), heat);
    }
  }
  return img;
}

image::Image makeSparkSprite() {
  constexpr int kSize = 64;
  image::Image img(kSize, kSize);
  const Rgb hot{1.0, 0.98, 0.92}, warm{1.0, 0.85, 0.6};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double dx = (x + 0.5) / kSize * 2 - 1, dy = 1 - (y + 0.5) / kSize * 2;
      const double r = std::hypot(dx, dy);
      const double core = std::exp(-(r * r) / 0.008);
      const double halo = 0.45 * std::exp(-(r * r) / 0.09);
      // Rays: thin along the axes, fainter on the diagonals, thinning towards their tips.
      auto ray = [](double along, double across, double width) {
        return std::exp(-(across * across) / (width * width)) *
               std::pow(clamp01(1.0 - std::fabs(along) / 0.95), 2.5);
      };
      const double u = (dx + dy) * 0.70710678, v = (dx - dy) * 0.70710678;
      const double rays = 0.8 * (ray(dx, dy, 0.035) + ray(dy, dx, 0.035)) +
                          0.35 * (ray(u, v, 0.03) + ray(v, u, 0.03));
      double glow = clamp01(core + halo + rays);
      glow *= 1.0 - smoothstep(0.85, 0.99, r);
      const Rgb colour = mix(warm, hot, clamp01(core * 1.5 + 0.3));
      putPixel(img, x, y, colour * std::sqrt(glow), glow);
    }
  }
  return img;
}

}  // namespace opensim::assets
