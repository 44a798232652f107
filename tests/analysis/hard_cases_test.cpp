// The hard cases of the accuracy report, asserted against theory: observed orders, bounded
// energy of the symplectic methods, implicit Euler on stiff springs at the frame step, no
// tunnelling, Rutherford's angle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "analysis/cases.h"
#include "analysis/report.h"
#include "analysis/tunnelling.h"

namespace opensim::analysis {
namespace {

using sim::Integrator;

constexpr double kOrderTolerance = 0.15;
constexpr double kFrame = 1.0 / 30.0;

// A coarsest step in each method's asymptotic regime yet well above round-off, over one
// period of the unit spring: the error is C h^p with C ~ 0.1 .. 1.
double coarsestStep(Integrator m) {
  switch (sim::order(m)) {
    case 1:
      return 0.01;
    case 2:
      return 0.02;
    case 4:
      return 0.1;
    default:
      return 0.2;
  }
}

// Every integrator, dopri5 at fixed steps (5) and implicit Euler (1) included, on the
// undamped and the damped spring (a velocity-dependent force), over 4 halvings.
TEST(HardCases, ObservedOrdersAreWithinTolerancesOfTheory) {
  for (const Oscillator o : {Oscillator{1.0, 0.0}, Oscillator{1.0, 0.1}}) {
    HardCase c = oscillatorCase(o, 1.0, 4);
    for (Integrator m : sim::allIntegrators()) {
      c.plan.methods = {m};
      c.plan.coarsestStep = coarsestStep(m);
      c.plan.minSeconds = 0.0;
      const auto points = sweep(c.name, c.plan, c.run);
      const std::string label = SolverSetting{m, 1.0, 0.0}.label();
      const auto estimate = observedOrder(series(points, c.name, label), 1e-13, 1.0);
      ASSERT_TRUE(estimate.has_value()) << label << " on " << c.name;
      EXPECT_EQ(estimate->points, 5) << label;
      EXPECT_NEAR(estimate->order, sim::order(m), kOrderTolerance) << label << " on " << c.name;
    }
  }
}

// Backward error analysis: a symplectic method conserves a modified energy within O(h^p)
// for exponentially long times, so its energy error over the last 100 of 1000 orbits is no
// larger than over the first 100 (the first window already holds every phase; 1.2 allows
// the sampling). RK4's grows linearly in time: ~10x between the windows.
TEST(HardCases, SymplecticEnergyErrorStaysBoundedOverAThousandKeplerOrbits) {
  const KeplerOrbit orbit;  // e = 0.9
  const double T = orbit.period();
  for (Integrator m : {Integrator::SymplecticEuler, Integrator::VelocityVerlet}) {
    const DriftRow d = keplerDrift(orbit, 1000, {m, T / 2000.0, 0.0}, 100);
    ASSERT_TRUE(d.stable) << d.note;
    EXPECT_LE(d.energyLastWindow, 1.2 * d.energyFirstWindow) << sim::name(m);
    EXPECT_LT(d.momentumDrift, 1e-10) << sim::name(m) << " conserves angular momentum exactly";
  }
  const DriftRow rk4 = keplerDrift(orbit, 1000, {Integrator::RK4, T / 1000.0, 0.0}, 100);
  ASSERT_TRUE(rk4.stable) << rk4.note;
  EXPECT_GT(rk4.energyLastWindow, 5.0 * rk4.energyFirstWindow) << "the contrast: RK4 drifts";
}

// The stiff rope (ks 20000) and cloth (ks 20000) at the frame step for 5 s: implicit Euler
// stays finite with every spring within 2% of its rest length; every explicit method at
// that fixed step blows up or stretches past 2% (omega h = 2 sqrt(ks) h ~ 9.4 on the rope,
// beyond every explicit stability limit).
TEST(HardCases, ImplicitEulerHoldsStiffRopeAndClothAtTheFrameStepWhereExplicitMethodsFail) {
  const double seconds = 5.0;
  for (int scene = 0; scene < 2; ++scene) {
    const auto make = [&](Integrator m) {
      return scene == 0 ? ropeScene(2e4, m) : clothScene(2e4, m);
    };
    const std::string label = scene == 0 ? "rope" : "cloth";
    const FrameStepRow implicit = runAtFrameStep(label, make(Integrator::ImplicitEuler),
                                                 {Integrator::ImplicitEuler, kFrame, 0.0}, seconds);
    EXPECT_TRUE(implicit.finite) << label << ": " << implicit.note;
    EXPECT_LE(implicit.maxStrain, 0.02) << label;
    for (Integrator m : sim::allIntegrators()) {
      if (m == Integrator::ImplicitEuler) continue;
      const FrameStepRow row = runAtFrameStep(label, make(m), {m, kFrame, 0.0}, seconds);
      EXPECT_TRUE(!row.finite || row.maxStrain > 0.02)
          << sim::name(m) << " on the " << label << " held: strain " << row.maxStrain;
    }
  }
}

// Under the sanitizers (OPENSIM_SANITIZED, the CI's second pass) a tenth of the shots: the
// same code paths, at a cost the pass can afford; the Release pass shoots them all.
namespace {
int shots(int full) {
  const char* sanitized = std::getenv("OPENSIM_SANITIZED");
  return sanitized && *sanitized == '1' ? full / 10 : full;
}
}  // namespace

TEST(HardCases, NoTunnellingThroughTheThinTriangleThePlaneABoxOrAMesh) {
  const int n = shots(10000);
  for (Target target : kAllTargets) {
    for (Integrator m : sim::allIntegrators()) {
      const TunnellingResult r = shootAt(target, m, n, 7u);
      EXPECT_EQ(r.signFlips, 0) << sim::name(m) << " " << targetName(target);
      EXPECT_GE(r.responses, n) << "every shot hits " << targetName(target);
      EXPECT_GE(r.maxStepOverDistance, 500.0) << "some steps are far longer than the distance";
    }
  }
}

// 10^5 shots on each target with the thesis's RK4, at speeds up to 150 km/s.
TEST(HardCases, NoTunnellingInAHundredThousandShots) {
  const int n = shots(100000);
  for (Target target : kAllTargets) {
    const TunnellingResult r = shootAt(target, Integrator::RK4, n, 11u);
    EXPECT_EQ(r.signFlips, 0) << targetName(target);
    EXPECT_GE(r.responses, n) << targetName(target);
  }
}

// Rutherford's angle to a tolerance derived from the step: for a method of order p, the
// error of theta(h/2) is about |theta(h) - theta(h/2)| / (2^p - 1) (Richardson); the test
// allows twice that estimate. The adaptive method: within 1000 times its tolerance (the
// same safety factor as on Arenstorf).
TEST(HardCases, RutherfordAngleWithinAToleranceDerivedFromTheStep) {
  const RutherfordShot shot;
  HardCase c = rutherfordCase(shot, 1);
  // Steps in each method's asymptotic regime (the encounter takes about 1/100 of the run).
  for (const auto& [m, steps] : {std::pair{Integrator::RK4, 800},
                                 {Integrator::VelocityVerlet, 6400},
                                 {Integrator::Dopri5, 1600}}) {
    const double h = shot.duration() / steps;
    const RunResult coarse = c.run({m, h, 0.0}), fine = c.run({m, h / 2, 0.0});
    ASSERT_TRUE(coarse.stable && fine.stable) << coarse.note << fine.note;
    const double p = sim::order(m);
    const double estimate = std::abs(coarse.error - fine.error) / (std::pow(2.0, p) - 1.0);
    EXPECT_LE(fine.error, 2.0 * estimate) << sim::name(m);
    EXPECT_LE(fine.error, 1e-5) << sim::name(m) << " resolves the encounter";
  }
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    const RunResult r = c.run({Integrator::Dopri5, shot.duration(), tol});
    ASSERT_TRUE(r.stable) << r.note;
    EXPECT_LE(r.error, 1000.0 * tol) << "tol " << tol;
  }
}

}  // namespace
}  // namespace opensim::analysis
