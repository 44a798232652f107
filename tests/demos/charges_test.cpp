// The charges demo (thesis 5.1.1) against theory: the inner pair oscillates symmetrically
// about the analytic equilibrium, energy is conserved to RK4's error, the outer charges stay.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "demos/particle_demo.h"
#include "sim/simulation.h"
#include "tests/demos/pinned_solver.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;

std::unique_ptr<Demo> makeCharges(const std::vector<std::string>& settings = {}) {
  // The bounds below are RK4's at dt 0.005.
  return makeWithSolver("charges", "rk4", "0.005", settings);
}

// Net Coulomb force (per C q^2) on the right inner charge at x, its mirror image at -x and
// the fixed charges at -10 and 10: 1/(2x)^2 + 1/(10+x)^2 - 1/(10-x)^2.
double netForce(double x) {
  return 1 / (4 * x * x) + 1 / ((10 + x) * (10 + x)) - 1 / ((10 - x) * (10 - x));
}
// Its stiffness -dF/dx for the symmetric mode (the distance 2x changes with x).
double stiffness(double x) {
  return 1 / (2 * x * x * x) + 2 / std::pow(10 + x, 3) + 2 / std::pow(10 - x, 3);
}

// Solves 1/(10-x)^2 = 1/(2x)^2 + 1/(10+x)^2 by bisection: netForce falls from +inf at 0 to
// -inf at 10, so there is exactly one root.
double analyticEquilibrium() {
  double lo = 0.1, hi = 9.9;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (netForce(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string assign(const char* key, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.17g", key, value);
  return buf;
}

TEST(ChargesDemo, InnerChargesOscillateAboutTheAnalyticEquilibrium) {
  const double xe = analyticEquilibrium();
  ASSERT_NEAR(netForce(xe), 0, 1e-15);
  auto demo = makeCharges();
  const auto& sim = static_cast<const ParticleDemo&>(*demo).simulation();
  const double e0 = sim.kineticEnergy() + sim.potentialEnergy();
  double lo = 10, hi = 0, maxEnergyError = 0;
  const int frames = 300;  // 10 s: several periods (the period is about 2-3 s)
  for (int f = 0; f < frames; ++f) {
    demo->step(kFrame);
    const auto& ps = demo->particles();
    const double x1 = ps.position(1).x(), x2 = ps.position(2).x();
    lo = std::min(lo, x2);
    hi = std::max(hi, x2);
    // Mirror symmetry: the same arithmetic on mirrored numbers, up to rounding of sums.
    EXPECT_NEAR(x1, -x2, 1e-9) << "t = " << demo->time();
    EXPECT_NEAR(ps.position(1).y(), 0, 1e-12);
    // The blocked outer charges never move, exactly.
    EXPECT_EQ(ps.position(0).x(), -10);
    EXPECT_EQ(ps.position(3).x(), 10);
    maxEnergyError =
        std::max(maxEnergyError, std::abs(sim.kineticEnergy() + sim.potentialEnergy() - e0));
  }
  // It starts at rest at x = 5, a turning point it returns to (energy is conserved). Frames
  // sample the swing every 1/30 s, so they come within half a frame of the turning point:
  // x = 5 - |a| (dt/2)^2 / 2 there, |a| = C |F(5)| / m. The other turning point lies on the
  // other side of the equilibrium, so the two bracket x_e.
  const double sampling = 200 * std::abs(netForce(5)) * std::pow(kFrame / 2, 2) / 2;
  EXPECT_LE(hi, 5 + 1e-9);
  EXPECT_GT(hi, 5 - 1.1 * sampling);
  EXPECT_LT(lo, xe - 0.1);
  EXPECT_GT(lo, 0.5);
  // RK4 on an oscillator of frequency w loses a fraction (w h)^6 / 72 of its energy per step
  // (|R(iwh)|^2 = 1 - (wh)^6/72 + ...). w is bounded by the stiffest point of the swing; add
  // one rounding error (2^-52 relative) per step, and a factor 10 of margin.
  const double C = 200, h = kFrame / 7;  // dt 0.005 splits a 1/30 s frame into 7 steps
  const double w = std::sqrt(C * stiffness(lo));
  const int steps = frames * 7;
  const double bound = 10 * (steps * std::pow(w * h, 6) / 72 + steps * 2.2e-16) * std::abs(e0);
  EXPECT_LT(maxEnergyError, bound) << "e0 = " << e0 << ", w = " << w;
}

TEST(ChargesDemo, ChargesPlacedAtTheEquilibriumStayThere) {
  const double xe = analyticEquilibrium();
  auto demo = makeCharges({assign("inner", xe)});
  for (int f = 0; f < 150; ++f) demo->step(kFrame);
  // The residual force at the printed x_e is about stiffness * 1e-16; the particle's swing
  // stays at that size (a stable equilibrium), far below this bound.
  EXPECT_NEAR(demo->particles().position(2).x(), xe, 1e-9);
  EXPECT_NEAR(demo->particles().position(1).x(), -xe, 1e-9);
}

TEST(ChargesDemo, CoulombConstantScalesTime) {
  // x'' = C g(x) / m: with 4C the motion is the same, twice as fast: x_4C(t) = x_C(2t).
  auto slow = makeCharges();
  auto fast = makeCharges({"C=800"});
  for (int f = 0; f < 60; ++f) {
    slow->step(kFrame);
    slow->step(kFrame);
    fast->step(kFrame);
    // Both solutions are RK4 with steps ~0.005: their difference is far below 1e-6.
    ASSERT_NEAR(fast->particles().position(2).x(), slow->particles().position(2).x(), 1e-6)
        << "frame " << f;
  }
  // And the change is real: at 2 s the default run is elsewhere.
  auto reference = makeCharges();
  for (int f = 0; f < 60; ++f) reference->step(kFrame);  // 2 s, like fast
  EXPECT_GT(std::abs(reference->particles().position(2).x() - fast->particles().position(2).x()),
            0.1);
}

TEST(ChargesDemo, BadValuesAreRefusedNamingTheParameter) {
  try {
    makeCharges({"inner=12"});
    FAIL() << "inner=12 accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'inner'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0.5, 9.5]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeCharges({"C=abc"}), ParamError);
}

}  // namespace
}  // namespace opensim::demos
