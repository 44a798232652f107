// Pictures of a difference, and the blank-golden guard.
#include <algorithm>
#include <array>
#include <cmath>

#include "image/compare.h"
#include "image/compare_pixels.h"
#include "image/ssim.h"

namespace opensim::image {

namespace {

// The magma colour map (matplotlib, CC0) at nine evenly spaced stops, linearly interpolated.
constexpr std::array<std::array<float, 3>, 9> kMagma = {{{0.001462f, 0.000466f, 0.013866f},
                                                         {0.113094f, 0.065492f, 0.276784f},
                                                         {0.316654f, 0.071690f, 0.485380f},
                                                         {0.512831f, 0.148179f, 0.507648f},
                                                         {0.716387f, 0.214982f, 0.475290f},
                                                         {0.904281f, 0.319610f, 0.388137f},
                                                         {0.986700f, 0.535582f, 0.382210f},
                                                         {0.996898f, 0.769591f, 0.534892f},
                                                         {0.987053f, 0.991438f, 0.749504f}}};

void magma(double t, std::uint8_t* out) {
  t = std::clamp(std::isnan(t) ? 1.0 : t, 0.0, 1.0) * (kMagma.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), kMagma.size() - 2);
  const double f = t - static_cast<double>(i);
  for (int c = 0; c < 3; ++c) {
    const double v = kMagma[i][c] * (1 - f) + kMagma[i + 1][c] * f;
    out[c] = static_cast<std::uint8_t>(std::lround(255 * v));
  }
  out[3] = 255;
}

void requireSameSize(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) {
    throw CompareError("image sizes differ: expected is " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + ", actual is " + std::to_string(b.width) + "x" +
                       std::to_string(b.height));
  }
}

}  // namespace

Image diffImage(const Image& expected, const Image& actual, double amplify) {
  requireSameSize(expected, actual);
  Image out(expected.width, expected.height);
  const size_t n = static_cast<size_t>(out.width) * out.height;
  for (size_t i = 0; i < n; ++i) {
    const std::uint8_t* e = &expected.rgba[4 * i];
    std::uint8_t* o = &out.rgba[4 * i];
    const float err = detail::pixelError(e, &actual.rgba[4 * i]);
    if (err == 0) {
      for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(detail::associated(e, c) / 4);
      o[3] = 255;
    } else {
      // Start a quarter up the scale so that the faintest difference is not black.
      magma(0.25 + 0.75 * std::min(1.0, err * amplify), o);
    }
  }
  return out;
}

Image perceptualImage(const Image& expected, const Image& actual, Metric metric,
                      double flipPixelsPerDegree) {
  requireSameSize(expected, actual);
  if (metric == Metric::Pixel) return diffImage(expected, actual);
  const bool flip = metric == Metric::FLIP;
  const std::vector<float> map =
      flip ? flipErrorMap(expected, actual, flipPixelsPerDegree) : ssimMap(expected, actual);
  Image out(expected.width, expected.height);
  for (size_t i = 0; i < map.size(); ++i) {
    magma(flip ? map[i] : (1.0 - map[i]) / 2, &out.rgba[4 * i]);
  }
  return out;
}

bool isBlankOrUniform(const Image& image, int tolerance) {
  if (image.empty()) return true;
  std::array<int, 4> lo{255, 255, 255, 255}, hi{0, 0, 0, 0};
  const size_t n = static_cast<size_t>(image.width) * image.height;
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 4; ++c) {
      const int v = image.rgba[4 * i + c];
      lo[c] = std::min(lo[c], v);
      hi[c] = std::max(hi[c], v);
    }
  }
  if (hi[3] == 0) return true;  // fully transparent: nothing would show
  for (int c = 0; c < 4; ++c) {
    if (hi[c] - lo[c] > tolerance) return false;
  }
  return true;
}

}  // namespace opensim::image
