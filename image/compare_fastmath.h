// Branch-free float helpers for the perceptual metrics' per-pixel loops (internal).
//
// The project builds without -ffast-math, so GCC will not vectorise loops that call
// std::sqrt / std::pow / std::cbrt (errno) or contain float selects (trapping math).
// These replacements use only +, *, / and integer bit operations, which it
// does vectorise. Accuracy (tests/image/fastmath_test.cpp): exp2, sqrt, cbrt within 1e-6
// relative, log2 within 1e-7 + 6e-8 |log2 x| absolute, pow accordingly; far finer than
// the metrics' own meaning (FLIP and SSIM are read to about 3 digits).
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

// Hot loops are compiled twice and picked at load time: x86-64-v3 (AVX2 + FMA) when the
// CPU has it, the baseline otherwise. No effect on other compilers or architectures.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define OPENSIM_IMAGE_HOT __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define OPENSIM_IMAGE_HOT
#endif

namespace opensim::image::detail {

// c ? a : b without a branch (the vectoriser turns it into a blend).
inline float select(bool c, float a, float b) {
  const std::int32_t mask = -static_cast<std::int32_t>(c);
  return std::bit_cast<float>((std::bit_cast<std::int32_t>(a) & mask) |
                              (std::bit_cast<std::int32_t>(b) & ~mask));
}

// min and max through select: std::min/max on floats sometimes stay branches.
inline float minf(float a, float b) {
  return select(a < b, a, b);
}
inline float maxf(float a, float b) {
  return select(a > b, a, b);
}

// log2(x) for normal positive x: exponent plus the atanh series of the mantissa,
// reduced to [sqrt(1/2), sqrt(2)) so |t| <= 0.1716 and five terms leave < 1e-9.
inline float fastLog2(float x) {
  const std::int32_t bits = std::bit_cast<std::int32_t>(x);
  float m = std::bit_cast<float>((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
  const bool high = m > 1.41421356f;
  const float e = static_cast<float>((bits >> 23) - 127) + select(high, 1.0f, 0.0f);
  m = select(high, m * 0.5f, m);
  const float t = (m - 1.0f) / (m + 1.0f);
  const float t2 = t * t;
  // 2/ln2 * (t + t^3/3 + t^5/5 + t^7/7 + t^9/9)
  const float p =
      t * (2.88539008f +
           t2 * (0.961796694f + t2 * (0.577078016f + t2 * (0.412198583f + t2 * 0.320598898f))));
  return e + p;
}

// 2^x for x in [-126, 126]: integer part into the exponent field, 2^f for
// f in [-0.5, 0.5) by its Taylor series to degree 7 (remainder < 6e-9).
inline float fastExp2(float x) {
  x = minf(maxf(x, -126.0f), 126.0f);
  const std::int32_t n = static_cast<std::int32_t>(x + 128.5f) - 128;  // round(x)
  const float u = (x - static_cast<float>(n)) * 0.693147181f;
  const float p =
      1.0f +
      u * (1.0f + u * (0.5f + u * (1.0f / 6 +
                                   u * (1.0f / 24 +
                                        u * (1.0f / 120 + u * (1.0f / 720 + u * (1.0f / 5040)))))));
  return p * std::bit_cast<float>((n + 127) << 23);
}

// x^y for x >= 0 (0^y = 0 for the y > 0 used here).
inline float fastPow(float x, float y) {
  const float r = fastExp2(y * fastLog2(maxf(x, 1e-30f)));
  return select(x > 0.0f, r, 0.0f);
}

// sqrt(x) for x >= 0 without a division: 1/sqrt by the bit-level first guess (error
// < 3.5%) and three Newton steps y <- y (1.5 - 0.5 x y^2) (3.5% -> 2e-3 -> 5e-6 -> 4e-11),
// then sqrt(x) = x / sqrt(x).
inline float fastSqrt(float x) {
  const float s = maxf(x, 1e-30f);
  float y = std::bit_cast<float>(0x5f3759df - (std::bit_cast<std::int32_t>(s) >> 1));
  const float h = 0.5f * s;
  y = y * (1.5f - h * y * y);
  y = y * (1.5f - h * y * y);
  y = y * (1.5f - h * y * y);
  return select(x > 0.0f, s * y, 0.0f);
}

// Cube root of x in [1e-30, 1e30] without a division: y ~ x^(-1/3) from a bit-level first
// guess (error < 3.5%), then two third-order steps y <- y (1 + e/3 + 2e^2/9), e = 1 - x y^3
// (the series of (1 - e)^(-1/3); error 3.5% -> 2e-4 -> float rounding), cbrt(x) = x y^2.
inline float fastCbrt(float x) {
  const float s = maxf(x, 1e-30f);
  // Dividing the bits by 3 in float (24 bits are plenty for a guess) vectorises better.
  const float third = static_cast<float>(std::bit_cast<std::int32_t>(s)) * (1.0f / 3.0f);
  float y = std::bit_cast<float>(0x54a21d2a - static_cast<std::int32_t>(third));
  for (int i = 0; i < 2; ++i) {
    const float e = 1.0f - s * y * y * y;
    y = y + y * e * ((1.0f / 3.0f) + e * (2.0f / 9.0f));
  }
  return select(x > 0.0f, s * y * y, 0.0f);
}

}  // namespace opensim::image::detail
