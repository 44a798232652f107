// LDR-FLIP written the slow, direct way for the tests: double precision, full 2-D
// kernels straight from the paper's formulas (Andersson et al. 2020, sections 4-5), no
// separable passes, no streaming, no fast maths. The fast implementation must match it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "image/image.h"

namespace opensim::image::testing {

struct Lab {
  double L, a, b;
};

inline double srgbToLinear(double s) {
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

inline void linearToXyz(const double rgb[3], double xyz[3]) {
  // sRGB primaries, D65 (the exact fractions of the FLIP reference code).
  static const double m[3][3] = {
      {10135552.0 / 24577794, 8788810.0 / 24577794, 4435075.0 / 24577794},
      {2613072.0 / 12288897, 8788810.0 / 12288897, 887015.0 / 12288897},
      {1425312.0 / 73733382, 8788810.0 / 73733382, 70074185.0 / 73733382}};
  for (int i = 0; i < 3; ++i) xyz[i] = m[i][0] * rgb[0] + m[i][1] * rgb[1] + m[i][2] * rgb[2];
}

inline constexpr double kWhiteRef[3] = {0.950428545, 1.0, 1.088900371};

// Hunt-adjusted CIELAB of a linear RGB colour.
inline Lab huntLabOf(const double rgb[3]) {
  double xyz[3], f[3];
  linearToXyz(rgb, xyz);
  const double d = 6.0 / 29;
  for (int i = 0; i < 3; ++i) {
    const double t = xyz[i] / kWhiteRef[i];
    f[i] = t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
  }
  const double L = 116 * f[1] - 16;
  return {L, 0.01 * L * 500 * (f[0] - f[1]), 0.01 * L * 200 * (f[1] - f[2])};
}

inline double hyab(const Lab& p, const Lab& q) {
  return std::abs(p.L - q.L) + std::hypot(p.a - q.a, p.b - q.b);
}

inline double remapColour(double hy) {
  const double g[3] = {0, 1, 0}, b[3] = {0, 0, 1};
  const double cmax = std::pow(hyab(huntLabOf(g), huntLabOf(b)), 0.7), pc = 0.4 * cmax;
  const double d = std::pow(hy, 0.7);
  return d < pc ? 0.95 * d / pc : 0.95 + 0.05 * (d - pc) / (cmax - pc);
}

inline std::vector<double> referenceFlip(const Image& ref, const Image& test, double ppd) {
  const double pi = std::numbers::pi;
  const int w = ref.width, h = ref.height;
  // Opponent space YCxCz of each pixel (linear in XYZ), and luminance in [0, 1].
  auto opponent = [&](const Image& img) {
    std::vector<std::array<double, 3>> out(static_cast<size_t>(w) * h);
    for (size_t i = 0; i < out.size(); ++i) {
      double rgb[3], xyz[3];
      for (int c = 0; c < 3; ++c) rgb[c] = srgbToLinear(img.rgba[4 * i + c] / 255.0);
      linearToXyz(rgb, xyz);
      const double y = xyz[1] / kWhiteRef[1];
      out[i] = {116 * y - 16, 500 * (xyz[0] / kWhiteRef[0] - y), 200 * (y - xyz[2] / kWhiteRef[2])};
    }
    return out;
  };
  const auto A = opponent(ref), B = opponent(test);
  auto at = [&](const std::vector<std::array<double, 3>>& p, int x,
                int y) -> const std::array<double, 3>& {
    return p[static_cast<size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
  };
  // Spatial CSF kernels: sum over i of a_i sqrt(pi / b_i) exp(-pi^2 r^2 / b_i), r in degrees.
  const double a1[3] = {1, 1, 34.1}, b1[3] = {0.0047, 0.0053, 0.04};
  const double a2[3] = {0, 0, 13.5}, b2[3] = {1e-5, 1e-5, 0.025};
  const int rs = static_cast<int>(std::ceil(3 * std::sqrt(0.04 / (2 * pi * pi)) * ppd));
  std::vector<double> kernel[3];
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (int v = -rs; v <= rs; ++v)
      for (int u = -rs; u <= rs; ++u) {
        const double r2 = (u * u + v * v) / (ppd * ppd);
        double k = 0;
        for (int g = 0; g < 2; ++g) {
          const double a = g ? a2[c] : a1[c], b = g ? b2[c] : b1[c];
          k += a * std::sqrt(pi / b) * std::exp(-pi * pi * r2 / b);
        }
        kernel[c].push_back(k);
        sum += k;
      }
    for (double& k : kernel[c]) k /= sum;
  }
  // Feature kernels: Gaussian (sigma = 0.5 * 0.082 degrees) and its 1st and 2nd
  // derivatives, positive and negative weights each normalised to +-1.
  const double sigma = 0.5 * 0.082 * ppd;
  const int rf = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> g, dg, ddg;
  for (int x = -rf; x <= rf; ++x) {
    const double e = std::exp(-x * x / (2 * sigma * sigma));
    g.push_back(e), dg.push_back(-x * e), ddg.push_back((x * x / (sigma * sigma) - 1) * e);
  }
  auto normalise = [](std::vector<double>& k) {
    double pos = 0, neg = 0;
    for (double v : k) (v > 0 ? pos : neg) += std::abs(v);
    for (double& v : k) v /= v > 0 ? pos : (neg > 0 ? neg : 1);
  };
  double gs = 0;
  for (double v : g) gs += v;
  for (double& v : g) v /= gs;
  normalise(dg), normalise(ddg);

  std::vector<double> out(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Lab lab[2];
      double edge[2], point[2];
      for (int i = 0; i < 2; ++i) {
        const auto& P = i ? B : A;
        double f[3] = {0, 0, 0};
        size_t k = 0;
        for (int v = -rs; v <= rs; ++v)
          for (int u = -rs; u <= rs; ++u, ++k)
            for (int c = 0; c < 3; ++c) f[c] += kernel[c][k] * at(P, x + u, y + v)[c];
        // Back to linear RGB through XYZ, clamped to [0, 1].
        const double yy = (f[0] + 16) / 116;
        const double xyz[3] = {kWhiteRef[0] * (yy + f[1] / 500), yy,
                               kWhiteRef[2] * (yy - f[2] / 200)};
        static const double inv[3][3] = {{3.241003275, -1.537398934, -0.498615861},
                                         {-0.969224334, 1.875930071, 0.041554224},
                                         {0.055639423, -0.204011202, 1.057148933}};
        double rgb[3];
        for (int c = 0; c < 3; ++c)
          rgb[c] =
              std::clamp(inv[c][0] * xyz[0] + inv[c][1] * xyz[1] + inv[c][2] * xyz[2], 0.0, 1.0);
        lab[i] = huntLabOf(rgb);
        double ex = 0, ey = 0, px = 0, py = 0;
        for (int v = -rf; v <= rf; ++v)
          for (int u = -rf; u <= rf; ++u) {
            const double lum = (at(P, x + u, y + v)[0] + 16) / 116;
            const size_t iu = static_cast<size_t>(u + rf), iv = static_cast<size_t>(v + rf);
            ex += dg[iu] * g[iv] * lum, ey += g[iu] * dg[iv] * lum;
            px += ddg[iu] * g[iv] * lum, py += g[iu] * ddg[iv] * lum;
          }
        edge[i] = std::hypot(ex, ey), point[i] = std::hypot(px, py);
      }
      const double colour = remapColour(hyab(lab[0], lab[1]));
      const double feature = std::sqrt(
          std::max(std::abs(edge[0] - edge[1]), std::abs(point[0] - point[1])) / std::sqrt(2.0));
      out[static_cast<size_t>(y) * w + x] = std::pow(colour, 1 - feature);
    }
  return out;
}

}  // namespace opensim::image::testing
