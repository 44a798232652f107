// The branch-free maths of the perceptual loops against the standard library.
#include <gtest/gtest.h>

#include <cmath>

#include "image/compare_fastmath.h"

namespace opensim::image::detail {
namespace {

// compare_fastmath.h promises relative error below 1e-6 (float itself resolves 6e-8).
constexpr double kRelative = 1e-6;

// Geometric sweep over [lo, hi].
template <class F>
void sweep(double lo, double hi, F&& check) {
  for (double x = lo; x <= hi; x *= 1.0137) check(static_cast<float>(x));
}

TEST(FastMath, Log2IsAccurateToTheFloatResolutionOfItsResult) {
  // The result is a float sum: half an ulp is 6e-8 of |log2 x|, plus ~1e-7 from the series.
  sweep(1e-30, 1e30, [](float x) {
    const double exact = std::log2(double(x));
    ASSERT_NEAR(fastLog2(x), exact, 1e-7 + 6e-8 * std::abs(exact)) << x;
  });
}

TEST(FastMath, Exp2IsRelativelyAccurate) {
  for (double x = -125; x <= 125; x += 0.01) {
    const double exact = std::exp2(double(static_cast<float>(x)));
    ASSERT_NEAR(fastExp2(static_cast<float>(x)) / exact, 1.0, kRelative) << x;
  }
}

TEST(FastMath, PowCbrtAndSqrtAreRelativelyAccurate) {
  sweep(1e-8, 1e3, [](float x) {
    for (float y : {1.0f / 3, 0.5f, 0.7f, 0.05f, 1.0f}) {
      // log2 carries <= 1e-7 * |log2 x| absolute into the exponent: relative error of x^y.
      const double tol = 2e-7 + 1e-7 * std::abs(y * std::log2(double(x)));
      ASSERT_NEAR(fastPow(x, y) / std::pow(double(x), double(y)), 1.0, tol) << x << "^" << y;
    }
    ASSERT_NEAR(fastSqrt(x) / std::sqrt(double(x)), 1.0, kRelative) << x;
  });
  sweep(1e-30, 1e30, [](float x) {
    ASSERT_NEAR(fastCbrt(x) / std::cbrt(double(x)), 1.0, kRelative) << x;
    ASSERT_NEAR(fastSqrt(x) / std::sqrt(double(x)), 1.0, kRelative) << x;
  });
  EXPECT_EQ(fastPow(0.0f, 0.7f), 0.0f);
  EXPECT_EQ(fastSqrt(0.0f), 0.0f);
  EXPECT_EQ(fastCbrt(0.0f), 0.0f);
}

TEST(FastMath, SelectMinMax) {
  EXPECT_EQ(select(true, 1.5f, -2.0f), 1.5f);
  EXPECT_EQ(select(false, 1.5f, -2.0f), -2.0f);
  EXPECT_EQ(minf(-0.5f, 3.0f), -0.5f);
  EXPECT_EQ(maxf(-0.5f, 3.0f), 3.0f);
}

}  // namespace
}  // namespace opensim::image::detail
