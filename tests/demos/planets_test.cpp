// The planets demo (thesis 5.1.2) against the two-body problem: the period is Kepler's, the
// centre of mass moves uniformly, energy and angular momentum are conserved to RK4's error;
// a slow planet falls in when Kepler's equation says it reaches the sun, a fast one escapes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "demos/particle_demo.h"
#include "sim/simulation.h"
#include "tests/demos/pinned_solver.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30, kPi = std::numbers::pi;
constexpr double kMu = 1.0 * (100 + 1), kStart = 10;  // G (m1 + m2), start distance

std::unique_ptr<Demo> makePlanets(const std::vector<std::string>& settings) {
  // The bounds below are RK4's at dt 0.005.
  return makeWithSolver("planets", "rk4", "0.005", settings);
}

const sim::Simulation& simOf(const Demo& d) {
  return static_cast<const ParticleDemo&>(d).simulation();
}

// The relative orbit from the start (apoapsis for speeds below circular): vis-viva gives
// the semi-major axis a = 1 / (2/r - v^2/mu); angular momentum h = r v.
struct Orbit {
  double a, h, rApo, rPeri, period;
  explicit Orbit(double speed) {
    a = 1 / (2 / kStart - speed * speed / kMu);
    h = kStart * speed;
    rApo = kStart;
    rPeri = 2 * a - kStart;
    period = 2 * kPi * std::sqrt(a * a * a / kMu);  // Kepler's third law, two bodies
  }
};

Eigen::Vector3d angularMomentum(const sim::ParticleSystem& ps) {
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (int i = 0; i < ps.size(); ++i) l += ps.mass(i) * ps.position(i).cross(ps.velocity(i));
  return l;
}

class KeplerPeriod : public testing::TestWithParam<double> {};

TEST_P(KeplerPeriod, MatchesKeplersThirdLawAndConservesTheInvariants) {
  const double speed = GetParam();
  const Orbit orbit(speed);
  auto demo = makePlanets({"speed=" + std::to_string(speed)});
  const auto& sim = simOf(*demo);
  const auto& ps = demo->particles();
  const double e0 = sim.kineticEnergy() + sim.potentialEnergy();
  const Eigen::Vector3d l0 = angularMomentum(ps);
  const Eigen::Vector3d p0 = 100 * ps.velocity(0) + 1 * ps.velocity(1);
  const Eigen::Vector3d com0 = (100 * ps.position(0) + ps.position(1)) / 101;

  // The angle of x1 - x0, unwrapped, grows by 2 pi per revolution; find when it reaches
  // 2 pi, interpolating linearly between frames.
  double angle = 0, lastRaw = 0, previousAngle = 0, previousTime = 0, measured = -1;
  double maxEnergyError = 0, maxMomentumError = 0, maxComError = 0;
  while (measured < 0 && demo->time() < 2 * orbit.period) {
    demo->step(kFrame);
    const Eigen::Vector3d r = ps.position(1) - ps.position(0);
    const double raw = std::atan2(-r.z(), r.x());  // in (-pi, pi]
    double turn = raw - lastRaw;
    if (turn < -kPi) turn += 2 * kPi;
    if (turn > kPi) turn -= 2 * kPi;
    angle += turn;
    lastRaw = raw;
    if (angle >= 2 * kPi) {
      measured = previousTime + (2 * kPi - previousAngle) / (angle - previousAngle) * kFrame;
    }
    previousAngle = angle;
    previousTime = demo->time();
    maxEnergyError =
        std::max(maxEnergyError, std::abs(sim.kineticEnergy() + sim.potentialEnergy() - e0));
    maxMomentumError = std::max(maxMomentumError, (angularMomentum(ps) - l0).norm());
    const Eigen::Vector3d com = (100 * ps.position(0) + ps.position(1)) / 101;
    maxComError = std::max(maxComError, (com - (com0 + p0 / 101 * demo->time())).norm());
  }
  ASSERT_GT(measured, 0) << "no full revolution in two Kepler periods";

  // RK4 commits a relative error of order (w h)^5 per step (local error of an order-4
  // method), w the fastest angular rate, v_peri / r_peri = h / r_peri^2; N steps add up.
  const double h = kFrame / 7, w = orbit.h / (orbit.rPeri * orbit.rPeri);
  const double steps = demo->time() / h, drift = steps * std::pow(w * h, 5);
  EXPECT_LT(maxEnergyError, drift * std::abs(e0));
  EXPECT_LT(maxMomentumError, drift * l0.norm());
  // Momentum is a linear invariant: every Runge-Kutta method keeps it exactly, and with it
  // the uniform motion of the centre of mass (up to rounding).
  EXPECT_LT(maxComError, 1e-9);

  // Period error: a = mu / (2|E|), T ~ a^(3/2), so dT/T = 3/2 dE/|E|; plus the linear
  // interpolation of the angle: error <= frame^2/8 max|angle''|, angle'' = -2 h r' / r^3
  // <= 2 h^2 / r_peri^4, turned into time by the angular rate at apoapsis h / r_apo^2.
  const double interpolation = kFrame * kFrame / 8 * 2 * orbit.h * orbit.h /
                               std::pow(orbit.rPeri, 4) / (orbit.h / (orbit.rApo * orbit.rApo));
  const double tolerance = 1.5 * maxEnergyError / std::abs(e0) * orbit.period + interpolation;
  EXPECT_NEAR(measured, orbit.period, tolerance) << "speed " << speed;
}

// 2.5 is the thesis's; 3.0 shows that `speed` changes the orbit (a 7.2 -> 9.0, T 12.2 -> 17.0).
INSTANTIATE_TEST_SUITE_P(Speeds, KeplerPeriod, testing::Values(2.5, 3.0));

TEST(PlanetsDemo, ASlowPlanetFallsInWhenKeplersEquationSaysItReachesTheSun) {
  const double speed = 0.5, radius = 1;
  const Orbit orbit(speed);
  // From apoapsis (eccentric anomaly pi) to r = radius: r = a (1 - e cos E) and the time
  // from periapsis is sqrt(a^3/mu) (E - e sin E).
  const double e = kStart / orbit.a - 1, E1 = std::acos((1 - radius / orbit.a) / e);
  const double predicted =
      orbit.period / 2 - std::sqrt(std::pow(orbit.a, 3) / kMu) * (E1 - e * std::sin(E1));
  auto demo = makePlanets({"speed=0.5", "impact=1"});
  while (!demo->particles().isBlocked(1) && demo->time() < orbit.period) demo->step(kFrame);
  // The merge is checked after every solver step, so it happens within the frame that
  // crosses r = radius.
  EXPECT_GT(demo->time(), predicted - 1e-6);
  EXPECT_LT(demo->time(), predicted + kFrame + 1e-6);
  const Eigen::Vector3d stuck = demo->particles().position(1);
  for (int f = 0; f < 30; ++f) demo->step(kFrame);
  EXPECT_EQ(demo->particles().position(1), stuck);  // merged: nothing moves any more
}

TEST(PlanetsDemo, AFastPlanetEscapes) {
  // Above the escape speed sqrt(2 mu / r) = 4.49 the energy is positive: the distance
  // grows for ever, and the speed tends to v_inf = sqrt(v^2 - 2 mu / r).
  const double speed = 5, vInf = std::sqrt(speed * speed - 2 * kMu / kStart);
  auto demo = makePlanets({"speed=5"});
  double previous = kStart;
  for (int f = 0; f < 600; ++f) {
    demo->step(kFrame);
    const auto& ps = demo->particles();
    const double r = (ps.position(1) - ps.position(0)).norm();
    ASSERT_GT(r, previous) << "t = " << demo->time();
    previous = r;
  }
  const auto& ps = demo->particles();
  const double relativeSpeed = (ps.velocity(1) - ps.velocity(0)).norm();
  // Still faster than v_inf, by the remaining potential: v^2 = v_inf^2 + 2 mu / r. RK4's
  // drift, (w h)^5 per step with w <= v / r = 0.5, is ~1e-9 over the run: 1e-6 is ample.
  EXPECT_NEAR(relativeSpeed, std::sqrt(vInf * vInf + 2 * kMu / previous), 1e-6);
}

TEST(PlanetsDemo, BadValuesAreRefusedNamingTheParameter) {
  try {
    makePlanets({"speed=-1"});
    FAIL() << "speed=-1 accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'speed'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makePlanets({"G=fast"}), ParamError);
  EXPECT_THROW(makePlanets({"integrator=leapfrog"}), ParamError);
}

}  // namespace
}  // namespace opensim::demos
