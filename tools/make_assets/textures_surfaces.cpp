// Tileable surface textures: water, cloth, checker. Pixel (x, y) samples the unit square at
// ((x + 0.5) / W, (y + 0.5) / H); every ingredient has period 1 there, so the edges meet.
#include <array>
#include <cmath>

#include "tools/make_assets/procedural.h"
#include "tools/make_assets/textures.h"

namespace opensim::assets {

image::Image makeWaterTexture() {
  constexpr int kSize = 512;
  image::Image img(kSize, kSize);
  const Rgb deep{0.02, 0.20, 0.32}, shallow{0.05, 0.46, 0.54}, light{0.75, 0.97, 1.0};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double s = (x + 0.5) / kSize, t = (y + 0.5) / kSize;
      // Domain warp: a smooth, periodic displacement bends the cell borders into ripples.
      const double ws = s + 0.035 * tileableFbm(s, t, 4, 4, 0.5, 11, 0.0);
      const double wt = t + 0.035 * tileableFbm(s, t, 4, 4, 0.5, 12, 3.7);
      // Caustics: light focuses along the borders of cells; two scales make a finer net.
      const VoronoiDistances big = tileableVoronoi(ws, wt, 8, 101);
      const VoronoiDistances small = tileableVoronoi(ws + 0.013, wt - 0.021, 16, 202);
      // Each net: a sharp bright core on the border plus a wider soft glow around it; the
      // brightness wanders along the lines, as real caustics focus unevenly.
      const double e1 = big.f2 - big.f1, e2 = small.f2 - small.f1;
      const double net1 = 0.6 * std::pow(1.0 - smoothstep(0.0, 0.11, e1), 2.0) +
                          0.4 * std::pow(1.0 - smoothstep(0.0, 0.35, e1), 3.0);
      const double net2 = std::pow(1.0 - smoothstep(0.0, 0.14, e2), 3.0);
      const double focus = 0.55 + 0.45 * tileableFbm(s, t, 8, 3, 0.5, 15, 5.3);
      const double caustic = focus * (0.95 * net1 + 0.22 * net2);
      const double depth = 0.5 + 0.6 * tileableFbm(s, t, 2, 5, 0.55, 13, 1.9);
      const double sparkle = std::pow(clamp01(0.5 + tileableFbm(s, t, 32, 2, 0.5, 14, 0.3)), 6);
      Rgb c = mix(deep, shallow, clamp01(depth));
      c = mix(c, light, clamp01(caustic * (0.6 + 0.4 * depth)));
      c = c + Rgb{0.5, 0.6, 0.6} * (0.12 * sparkle);
      putPixel(img, x, y, c);
    }
  }
  return img;
}

namespace {

// Thread colours of a tartan sett: half of a symmetric sett, in threads; mirrored it makes 64.
struct Stripe {
  Rgb colour;
  int threads;
};
constexpr Rgb kRed{0.66, 0.06, 0.08}, kNavy{0.05, 0.07, 0.24}, kGreen{0.04, 0.26, 0.13};
constexpr Rgb kBlack{0.04, 0.04, 0.05}, kYellow{0.92, 0.74, 0.14}, kWhite{0.93, 0.92, 0.88};
constexpr std::array<Stripe, 8> kHalfSett = {{{kRed, 10},
                                              {kNavy, 4},
                                              {kRed, 2},
                                              {kBlack, 3},
                                              {kGreen, 9},
                                              {kYellow, 1},
                                              {kBlack, 2},
                                              {kWhite, 1}}};  // 32 threads

Rgb threadColour(int thread) {
  int i = thread % 64;
  if (i >= 32) i = 63 - i;  // the sett mirrors about its white line
  for (const Stripe& stripe : kHalfSett) {
    if (i < stripe.threads) return stripe.colour;
    i -= stripe.threads;
  }
  return kRed;
}

}  // namespace

image::Image makeClothTexture() {
  constexpr int kSize = 512, kThreadPx = 4;  // 128 threads each way: two repeats of the sett
  image::Image img(kSize, kSize);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int tx = x / kThreadPx, ty = y / kThreadPx;
      const double fx = (x % kThreadPx + 0.5) / kThreadPx, fy = (y % kThreadPx + 0.5) / kThreadPx;
      // 2/2 twill: the warp (vertical thread tx) floats over two weft threads, then under two,
      // shifted by one each row, which draws the weave's diagonal ribs.
      const bool warpOnTop = ((tx - ty) % 4 + 4) % 4 < 2;
      const int thread = warpOnTop ? tx : ty;
      const double across = warpOnTop ? fx : fy;  // 0..1 across the visible thread
      const double along = warpOnTop ? (y + 0.5) / kSize : (x + 0.5) / kSize;
      // Round thread: lit in the middle, shadowed where it meets its neighbours and where it
      // dives under the crossing thread at the ends of its float.
      const int floatPos = warpOnTop ? ((ty - tx) % 4 + 4) % 4 : ((tx - ty + 2) % 4 + 4) % 4;
      const double floatT = ((floatPos % 2) + (warpOnTop ? fy : fx)) / 2.0;  // 0..1 along float
      const double round = std::pow(std::sin(3.14159265358979 * across), 0.6);
      const double dive = 0.75 + 0.25 * std::pow(std::sin(3.14159265358979 * floatT), 0.5);
      // Fibres: fine noise stretched along the thread, and a little brightness per thread.
      const double fibre =
          warpOnTop
              ? tileableFbm(along * 8, fx * 0.05 + tx / 128.0, 16, 3, 0.6, 21 + (tx % 7), 0.0)
              : tileableFbm(along * 8, fy * 0.05 + ty / 128.0, 16, 3, 0.6, 31 + (ty % 7), 0.0);
      const double perThread = 0.92 + 0.16 * hashUnit(5, thread, warpOnTop ? 1 : 2);
      const double mottle =
          1.0 + 0.06 * tileableFbm((x + 0.5) / kSize, (y + 0.5) / kSize, 4, 4, 0.5, 41, 0.0);
      const double shade = (0.45 + 0.55 * round) * dive * perThread * mottle * (1.0 + 0.12 * fibre);
      putPixel(img, x, y, threadColour(thread) * shade);
    }
  }
  return img;
}

image::Image makeCheckerTexture() {
  constexpr int kSize = 256, kSquare = 32;
  image::Image img(kSize, kSize);
  const Rgb lightGrey{0.74, 0.75, 0.76}, darkGrey{0.58, 0.60, 0.62};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool odd = ((x / kSquare) + (y / kSquare)) % 2 == 1;
      const double s = (x + 0.5) / kSize, t = (y + 0.5) / kSize;
      const double grain = 1.0 + 0.035 * tileableFbm(s, t, 16, 3, 0.5, 51, 0.0);
      // A faint bevel at the squares' borders so the pattern reads at a grazing angle.
      const double fx = (x % kSquare + 0.5) / kSquare, fy = (y % kSquare + 0.5) / kSquare;
      const double edge = std::min(std::min(fx, 1 - fx), std::min(fy, 1 - fy));
      const double bevel = 0.93 + 0.07 * smoothstep(0.0, 0.06, edge);
      putPixel(img, x, y, (odd ? darkGrey : lightGrey) * (grain * bevel));
    }
  }
  return img;
}

}  // namespace opensim::assets
