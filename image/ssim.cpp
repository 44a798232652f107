#include "image/ssim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "image/compare_fastmath.h"
#include "image/compare_filter.h"
#include "image/compare_pixels.h"

namespace opensim::image {

namespace {

constexpr int kRadius = 5;  // 11 taps, the paper's window

std::vector<float> gaussianKernel() {
  std::vector<double> w(2 * kRadius + 1);
  double sum = 0;
  for (int i = -kRadius; i <= kRadius; ++i) {
    sum += w[static_cast<size_t>(i + kRadius)] = std::exp(-i * i / (2 * kSsimSigma * kSsimSigma));
  }
  std::vector<float> k(w.size());
  for (size_t i = 0; i < w.size(); ++i) k[i] = static_cast<float>(w[i] / sum);
  return k;
}

// Per channel c: rows 5c .. 5c+4 hold a, b, a*a, b*b, a*b, of values centred on 0.5:
// variances are differences of float moments, and centring keeps those moments (and so
// their rounding) four times smaller at worst. The luminance term adds the 0.5 back.
void statsRow(const Image& a, const Image& b, int y, int xStart, int count, float* const* rows) {
  const std::uint8_t* ra = a.pixel(0, y);
  const std::uint8_t* rb = b.pixel(0, y);
  for (int j = 0; j < count; ++j) {
    const size_t x = 4 * static_cast<size_t>(std::clamp(xStart + j, 0, a.width - 1));
    for (int c = 0; c < 3; ++c) {
      const float va = static_cast<float>(detail::associated(ra + x, c)) * (1.0f / 255.0f) - 0.5f;
      const float vb = static_cast<float>(detail::associated(rb + x, c)) * (1.0f / 255.0f) - 0.5f;
      rows[5 * c][j] = va;
      rows[5 * c + 1][j] = vb;
      rows[5 * c + 2][j] = va * va;
      rows[5 * c + 3][j] = vb * vb;
      rows[5 * c + 4][j] = va * vb;
    }
  }
}

OPENSIM_IMAGE_HOT
void ssimRow(const float* const* rows, float* __restrict out, int n) {
  const float c1 = static_cast<float>(kSsimC1), c2 = static_cast<float>(kSsimC2);
  for (int i = 0; i < n; ++i) {
    float lowest = 1.0f;
    for (int c = 0; c < 3; ++c) {
      const float* const* s = rows + 5 * c;
      const float ca = s[0][i], cb = s[1][i];  // centred means
      const float va = s[2][i] - ca * ca, vb = s[3][i] - cb * cb, cov = s[4][i] - ca * cb;
      const float ma = ca + 0.5f, mb = cb + 0.5f;
      const float ssim =
          ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      lowest = detail::minf(lowest, ssim);
    }
    out[i] = lowest;
  }
}

}  // namespace

std::vector<float> ssimMap(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("ssimMap: image sizes differ (" + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
  }
  const int w = a.width, h = a.height;
  std::vector<float> map(static_cast<size_t>(w) * h);
  if (map.empty()) return map;
  const std::vector<float> k = gaussianKernel();
  detail::SeparablePlan plan;
  plan.radius = kRadius;
  plan.inputs = 15;
  for (int i = 0; i < 15; ++i) {
    plan.horizontal.push_back({i, k.data()});
    plan.vertical.push_back({i, k.data()});
  }
  auto source = [&](int y, int xStart, int count, float* const* rows) {
    detail::prefetchRow(a, y + 1, xStart, count);
    detail::prefetchRow(b, y + 1, xStart, count);
    statsRow(a, b, y, xStart, count, rows);
  };
  auto sink = [&](int y, int x0, int n, const float* const* rows) {
    ssimRow(rows, &map[static_cast<size_t>(y) * w + x0], n);
  };
  detail::runSeparable(w, h, plan, source, sink);
  return map;
}

}  // namespace opensim::image
