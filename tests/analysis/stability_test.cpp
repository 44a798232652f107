// Stability limits on the spring: each explicit method's measured limit of omega h against
// the one its stability polynomial gives, and those against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/springs.h"
#include "sim/integrator.h"

namespace opensim::analysis {
namespace {

using sim::Integrator;

const Integrator kExplicit[] = {
    Integrator::Euler,           Integrator::Heun,           Integrator::Midpoint, Integrator::RK4,
    Integrator::SymplecticEuler, Integrator::VelocityVerlet, Integrator::Dopri5};

double theoryLimit(Integrator m, double zeta) {
  return stabilityLimit([&](double y) { return theoreticalAmplification(m, zeta, y); });
}
double measuredLimit(Integrator m, double zeta) {
  return stabilityLimit([&](double y) { return spectralRadius(measuredStepMatrix(m, zeta, y)); });
}

// The theory side against closed forms worked out by hand: undamped, Euler |1 + iy| > 1 and
// both RK2s |R(iy)|^2 = 1 + y^4/4 > 1 for every y > 0; RK4 |R(iy)|^2 = 1 - y^6/72 + y^8/576,
// 1 up to y = 2 sqrt 2; symplectic Euler and Verlet have trace 2 - y^2 and determinant 1,
// bounded while y < 2. Damped (zeta): Euler |1 + z|^2 = 1 - 2 zeta y + y^2 <= 1 up to
// y = 2 zeta; symplectic Euler's trace 2 - y^2 - 2 zeta y and determinant 1 - 2 zeta y meet
// Jury's condition tr >= -(1 + det) up to y = 2 (sqrt(1 + zeta^2) - zeta).
TEST(StabilityLimits, TheoryMatchesTheClosedForms) {
  const double zeta = 0.1;
  EXPECT_EQ(theoryLimit(Integrator::Euler, 0.0), 0.0);
  EXPECT_EQ(theoryLimit(Integrator::Heun, 0.0), 0.0);
  EXPECT_EQ(theoryLimit(Integrator::Midpoint, 0.0), 0.0);
  EXPECT_NEAR(theoryLimit(Integrator::RK4, 0.0), 2.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(theoryLimit(Integrator::SymplecticEuler, 0.0), 2.0, 1e-9);
  EXPECT_NEAR(theoryLimit(Integrator::VelocityVerlet, 0.0), 2.0, 1e-9);
  EXPECT_NEAR(theoryLimit(Integrator::Euler, zeta), 2.0 * zeta, 1e-9);
  EXPECT_NEAR(theoryLimit(Integrator::SymplecticEuler, zeta),
              2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta), 1e-9);
  EXPECT_EQ(theoryLimit(Integrator::ImplicitEuler, 0.0), 10.0) << "no limit up to the scan's end";
}

// The criterion: within 5% of theory (0 where theory says unstable for any step).
TEST(StabilityLimits, MeasuredLimitsOfEveryExplicitMethodAreWithinFivePercentOfTheory) {
  for (double zeta : {0.0, 0.1}) {
    for (Integrator m : kExplicit) {
      const double theory = theoryLimit(m, zeta), measured = measuredLimit(m, zeta);
      if (theory == 0.0) {
        EXPECT_EQ(measured, 0.0) << sim::name(m) << " zeta " << zeta;
      } else {
        EXPECT_NEAR(measured / theory, 1.0, 0.05) << sim::name(m) << " zeta " << zeta;
      }
    }
  }
}

double growth(Integrator m, double zeta, double omegaH, int steps) {
  sim::Simulation s = oscillatorScene({1.0, zeta}, m, 1.0, 0.0);
  s.solver().setAdaptive(false);
  double worst = 1.0;
  for (int k = 0; k < steps; ++k) {
    s.step(omegaH);
    const double r = std::hypot(s.particles().position(kBob).x(), s.particles().velocity(kBob).x());
    if (!(r <= 1e6)) return r;  // clearly unbounded (or non-finite)
    worst = std::max(worst, r);
  }
  return worst;
}

// The limits in a long run: 3% inside, the amplitude stays bounded (the symplectic methods'
// step map is non-normal near y = 2, so "bounded" allows the ratio of its eigenvector
// lengths, under 10 there); 3% outside, it grows as the theoretical spectral radius rho
// says, rho^N up to the projection on the growing mode (>= 1/4 here) and the 10^6 cap.
TEST(StabilityLimits, RunsStayBoundedJustInsideAndGrowJustOutside) {
  for (Integrator m : {Integrator::RK4, Integrator::SymplecticEuler, Integrator::VelocityVerlet,
                       Integrator::Dopri5}) {
    const double limit = measuredLimit(m, 0.0);
    EXPECT_LT(growth(m, 0.0, 0.97 * limit, 20000), 10.0) << sim::name(m);
    const double rho = theoreticalAmplification(m, 0.0, 1.03 * limit);
    const double expected = std::pow(rho, 20000.0);
    const double measured = growth(m, 0.0, 1.03 * limit, 20000);
    EXPECT_GE(measured, std::min(1e6, 0.25 * expected)) << sim::name(m);
    EXPECT_GT(measured, 1.2) << sim::name(m) << ": rho^N = " << expected;
  }
}

// Heun (and midpoint) on the undamped spring grow for every step, slowly: |R(iy)| =
// sqrt(1 + y^4/4), so at y = 0.1 the amplitude grows by (1 + 2.5e-5)^(N/2) = e^1.25 = 3.49
// in N = 1e5 steps.
TEST(StabilityLimits, HeunGrowsSlowlyOnTheUndampedSpringAsItsPolynomialSays) {
  for (Integrator m : {Integrator::Heun, Integrator::Midpoint}) {
    sim::Simulation s = oscillatorScene({1.0, 0.0}, m, 1.0, 0.0);
    for (int k = 0; k < 100000; ++k) s.step(0.1);
    const double r = std::hypot(s.particles().position(kBob).x(), s.particles().velocity(kBob).x());
    EXPECT_NEAR(r, std::pow(1.0 + 0.25e-4, 0.5e5), 0.01) << sim::name(m);
  }
}

}  // namespace
}  // namespace opensim::analysis
