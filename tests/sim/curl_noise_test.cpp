// Curl noise is divergence-free: its finite-difference divergence shrinks as h^2 (the central
// difference's order) to nothing against the field's own gradients, where the same measure
// of a field that is not a curl (the noise's gradient) stays of the order of its gradients.
#include "sim/curl_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/random.h"

namespace opensim::sim {
namespace {

template <class Field>
double divergence(const Field& field, const Eigen::Vector3d& x, double h) {
  double div = 0;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(a);
    div += (field(x + e)[a] - field(x - e)[a]) / (2 * h);
  }
  return div;
}

// The largest |dv_a/dx_a| seen: the scale the divergence is compared with.
template <class Field>
double gradientScale(const Field& field, const Eigen::Vector3d& x, double h) {
  double worst = 0;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(a);
    worst = std::max(worst, std::abs((field(x + e)[a] - field(x - e)[a]) / (2 * h)));
  }
  return worst;
}

TEST(CurlNoise, DivergenceFreeToTheDifferenceOrder) {
  const CurlNoiseField curl({0.7, 2.0, 0.3, 9});
  const GradientNoise noise(9);
  auto v = [&](const Eigen::Vector3d& x) { return curl.velocity(x, 1.25); };
  auto gradient = [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d g;
    noise.value(x / 0.7, g);
    return Eigen::Vector3d(g);
  };
  Random rng(2);
  double worstCoarse = 0, worstFine = 0, scale = 0, gradientDiv = 0, gradientScaleSeen = 0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d x = rng.inBox({-3, -3, -3}, {3, 3, 3});
    worstCoarse = std::max(worstCoarse, std::abs(divergence(v, x, 2e-3)));
    worstFine = std::max(worstFine, std::abs(divergence(v, x, 1e-3)));
    scale = std::max(scale, gradientScale(v, x, 1e-3));
    gradientDiv = std::max(gradientDiv, std::abs(divergence(gradient, x, 1e-3)));
    gradientScaleSeen = std::max(gradientScaleSeen, gradientScale(gradient, x, 1e-3));
  }
  EXPECT_GT(scale, 1);                              // the field does vary
  EXPECT_LT(worstFine, 1e-4 * scale);               // O(h^2) with h = 1e-3 of the swirl's size
  EXPECT_GT(worstCoarse / worstFine, 3.0);          // halving h quarters it: the h^2 term,
  EXPECT_LT(worstCoarse / worstFine, 5.0);          // not a divergence of the field itself
  EXPECT_GT(gradientDiv, 0.1 * gradientScaleSeen);  // the control is not divergence-free
}

TEST(CurlNoise, NoiseGradientMatchesItsValues) {
  const GradientNoise noise(3);
  Random rng(5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d p = rng.inBox({-10, -10, -10}, {10, 10, 10});
    Eigen::Vector3d g, unused;
    noise.value(p, g);
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d e = 1e-5 * Eigen::Vector3d::Unit(a);
      const double fd = (noise.value(p + e, unused) - noise.value(p - e, unused)) / 2e-5;
      EXPECT_NEAR(g[a], fd, 1e-6) << "axis " << a;
    }
  }
}

TEST(CurlNoise, DragTowardsTheFlow) {
  ParticleSystem ps;
  ps.add({0.3, -0.2, 1.1}, {0, 0, 0}, 2.0);
  const CurlNoiseForce force({1, 1, 0, 4}, 3);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 1);
  force.accumulate(ps, ps.positions(), ps.velocities(), 0.5, f);
  const Eigen::Vector3d expected = 2.0 * 3 * force.field.velocity(ps.position(0), 0.5);
  EXPECT_TRUE(f.col(0).isApprox(expected));
  EXPECT_GT(expected.norm(), 0);
}

}  // namespace
}  // namespace opensim::sim
