// The water demo (thesis 5.2.1) against theory: the pinned border never moves, the energy
// (kinetic + springs) is conserved to RK4's error, which shrinks with the step as RK4's order
// says, and the stiffness sets the time scale as 1/sqrt(ks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "demos/particle_demo.h"
#include "sim/simulation.h"
#include "tests/demos/pinned_solver.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;

std::unique_ptr<Demo> makeWater(const std::vector<std::string>& settings = {}) {
  // The bounds below are RK4's at dt 1/60.
  return makeWithSolver("water", "rk4", "0.016666666666666666", settings);
}

const sim::Simulation& simOf(const Demo& d) {
  return static_cast<const ParticleDemo&>(d).simulation();
}

double energy(const Demo& d) {
  return simOf(d).kineticEnergy() + simOf(d).potentialEnergy();
}

std::string assign(const char* key, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.17g", key, value);
  return buf;
}

bool onBorder(int i) {
  return i < 16 || i >= 240 || i % 16 == 0 || i % 16 == 15;
}

// |E(t) - E(0)| at the end of `frames` frames with solver step dt.
double energyDrift(double dt, int frames) {
  auto demo = makeWater({assign("dt", dt)});
  const double e0 = energy(*demo);
  for (int f = 0; f < frames; ++f) demo->step(kFrame);
  return std::abs(energy(*demo) - e0);
}

TEST(WaterDemo, BorderStaysFixedAndParticle135StartsPulled) {
  auto demo = makeWater();
  const auto& ps = demo->particles();
  ASSERT_EQ(ps.size(), 256);
  // The mesh's vertex 16 row + col is at x = -75 + 10 col, z = -75 + 10 row (assets/README).
  EXPECT_DOUBLE_EQ(ps.position(135).x(), -5);
  EXPECT_DOUBLE_EQ(ps.position(135).z(), 5);
  EXPECT_DOUBLE_EQ(ps.position(135).y(), 30);
  const Eigen::Matrix3Xd start = ps.positions();
  int blocked = 0;
  for (int i = 0; i < 256; ++i) blocked += ps.isBlocked(i) ? 1 : 0;
  EXPECT_EQ(blocked, 60);  // 4 sides of 16, corners counted once
  for (int f = 0; f < 300; ++f) {
    demo->step(kFrame);
    for (int i = 0; i < 256; ++i) {
      ASSERT_EQ(ps.isBlocked(i), onBorder(i)) << "particle " << i;
      // A blocked particle is never moved by any integrator: exactly where it started.
      if (onBorder(i)) {
        ASSERT_EQ(ps.position(i), Eigen::Vector3d(start.col(i))) << i;
      }
    }
  }
  // The inner particles did move: the waves reached the rest of the surface.
  double moved = 0;
  for (int i = 0; i < 256; ++i)
    if (!onBorder(i) && i != 135) moved = std::max(moved, std::abs(ps.position(i).y()));
  EXPECT_GT(moved, 1.0);
}

TEST(WaterDemo, EnergyIsConservedWithinRk4Error) {
  // No damping, no gravity: E = kinetic + sum ks/2 (|l| - r)^2 is a constant of the motion.
  // RK4 on an oscillator of frequency w loses a fraction (w h)^6 / 72 of its energy per step,
  // so (w h)^6 / 72 * T / h over T. Gershgorin bounds the highest frequency: a particle has
  // 6 springs, each adds at most ks to the stiffness along any direction (tension T/L < ks),
  // so w^2 <= 2 * 6 ks / m. At the default step (1/60) over 10 s:
  const double ks = 10, m = 1, h = 1.0 / 60, T = 10;
  const double wMax = std::sqrt(12 * ks / m);
  const double bound = std::pow(wMax * h, 6) / 72 * (T / h);
  auto demo = makeWater();
  const double e0 = energy(*demo);
  ASSERT_GT(e0, 1e4);  // the pulled particle's six stretched springs
  double worst = 0;
  for (int f = 0; f < 300; ++f) {
    demo->step(kFrame);
    worst = std::max(worst, std::abs(energy(*demo) - e0) / e0);
  }
  EXPECT_LT(worst, bound);
  EXPECT_GT(simOf(*demo).kineticEnergy(), 0.1 * e0);  // it is moving, not stuck
}

TEST(WaterDemo, EnergyErrorShrinksAsRk4Order) {
  // Halving h divides RK4's energy error by 2^p: p = 4 for the error of a general step,
  // p = 5 for the secular drift of an oscillation ((w h)^6 per step, T/h steps). The waves
  // are in between, so the observed order must lie in [4, 5] up to half an order of slack
  // for the not-yet-asymptotic coarse step.
  const double coarse = energyDrift(1.0 / 60, 300), fine = energyDrift(1.0 / 120, 300);
  ASSERT_GT(fine, 0);
  const double order = std::log2(coarse / fine);
  EXPECT_GT(order, 3.5) << "coarse " << coarse << " fine " << fine;
  EXPECT_LT(order, 5.5) << "coarse " << coarse << " fine " << fine;
}

TEST(WaterDemo, StiffnessSetsTheTimeScale) {
  // m x'' = ks F(x) with F independent of ks (kd = 0): x_{4 ks}(t) = x_{ks}(2 t), so the
  // frequencies go as sqrt(ks). RK4 with step h/2 on 4 ks retraces RK4 with step h on ks
  // exactly (the factors 2 and 4 are exact in binary), so the states agree to rounding.
  auto slow = makeWater({"ks=10", assign("dt", 1.0 / 120)});  // 4 steps a frame
  auto fast = makeWater({"ks=40", assign("dt", 1.0 / 240)});  // 8 steps a frame
  for (int f = 0; f < 120; ++f) slow->step(kFrame);           // 4 s
  for (int f = 0; f < 60; ++f) fast->step(kFrame);            // 2 s
  const Eigen::Matrix3Xd& xs = slow->particles().positions();
  const Eigen::Matrix3Xd& xf = fast->particles().positions();
  EXPECT_LT((xs - xf).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(
      (2 * slow->particles().velocities() - fast->particles().velocities()).cwiseAbs().maxCoeff(),
      1e-8);

  // And the stiffness does change the motion: at equal times the two differ.
  auto same = makeWater({"ks=10", assign("dt", 1.0 / 120)});
  for (int f = 0; f < 60; ++f) same->step(kFrame);
  EXPECT_GT((same->particles().positions() - xf).cwiseAbs().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace opensim::demos
