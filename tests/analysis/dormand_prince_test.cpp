// The adaptive Dormand-Prince 5(4): error control, frame boundaries, counts, failures.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/orbits.h"
#include "sim/forces.h"
#include "sim/integrator.h"
#include "sim/simulation.h"
#include "tests/sim/recording_force.h"

namespace opensim::sim {
namespace {

Tolerances tolerance(double tol) {
  Tolerances t;
  t.rtol = t.atol = tol;
  return t;
}

// A frame is never overstepped: no stage is evaluated past t + dt, the step lands exactly on
// it, and the evaluations are 1 (the first stage) + 1 (the starting-step probe, first frame
// only) + 6 per tried step.
TEST(DormandPrince, AdvanceNeverStepsPastTheFrameAndCountsItsWork) {
  Simulation sim(Integrator::Dopri5);
  sim.particles().add({1, 0, 0}, {0, 1, 0});
  SpringList springs;
  const int anchor = sim.particles().add(Eigen::Vector3d::Zero());
  sim.particles().block(anchor);
  springs.add(anchor, 0, 0.0, 50.0, 0.0);
  sim.forces().add<SpringForce>(springs);
  auto& recorder = sim.forces().add<RecordingForce>();
  sim.solver().setTolerances(tolerance(1e-9));
  const double frame = 1.0 / 30.0;
  long long lastEvaluations = 0, lastTried = 0;
  for (int k = 0; k < 30; ++k) {
    recorder.times.clear();
    const double start = sim.time(), end = (k + 1) * frame;
    sim.step(frame);
    EXPECT_EQ(sim.time(), start + frame);
    for (double t : recorder.times) {
      EXPECT_GE(t, start);
      EXPECT_LE(t, start + frame) << "frame " << k;
    }
    EXPECT_NEAR(start + frame, end, 1e-15);
    const SolverStats& s = sim.solver().stats();
    const long long tried = s.accepted + s.rejected - lastTried;
    EXPECT_GE(tried, 2) << "omega = 7 needs several steps a frame at 1e-9";
    EXPECT_EQ(s.evaluations - lastEvaluations, 1 + (k == 0 ? 1 : 0) + 6 * tried) << "frame " << k;
    lastEvaluations = s.evaluations;
    lastTried = s.accepted + s.rejected;
  }
}

// A first trial step far too large is rejected and redone smaller until the error estimate
// meets the tolerance; the result is then accurate to about the tolerance.
TEST(DormandPrince, RejectsStepsOverTheTolerance) {
  const OdeRhs f = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { dy = -50.0 * y; };
  Tolerances t = tolerance(1e-8);
  t.initialStep = 1.0;  // |R(-50)| is huge: certainly rejected
  OdeSolver solver(Integrator::Dopri5);
  solver.setTolerances(t);
  Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
  solver.advance(f, 0.0, y, 0.5);
  EXPECT_GE(solver.stats().rejected, 3);
  EXPECT_GT(solver.stats().accepted, 10);
  // Global error of an exponentially decaying problem: at most the sum of the local errors,
  // each <= tol (1 + |y|) <= 2e-8 per step (the error estimate is of the 4th-order solution,
  // larger than the kept 5th-order one's).
  EXPECT_NEAR(y[0], std::exp(-25.0), 2e-8 * double(solver.stats().accepted));
}

// Arenstorf's orbit returns to its start after one period. The global error of a method that
// controls the local error to tol is the sum of those errors carried to T; along this orbit
// the two close passes by the Moon amplify them by up to ~10^2 (Hairer, Norsett & Wanner I,
// II.4: DOPRI5's error is about 100 times its tolerance there). The stated safety factor:
// return error <= 1000 tol.
TEST(DormandPrince, MeetsItsToleranceOnTheArenstorfOrbit) {
  const Eigen::VectorXd y0 = analysis::ArenstorfOrbit::initial();
  const OdeRhs f = analysis::arenstorfRhs();
  double previousError = std::numeric_limits<double>::infinity();
  for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    OdeSolver solver(Integrator::Dopri5);
    solver.setTolerances(tolerance(tol));
    Eigen::VectorXd y = y0;
    solver.advance(f, 0.0, y, analysis::ArenstorfOrbit::period);
    const double error = (y - y0).head<2>().norm();
    EXPECT_LE(error, 1000.0 * tol) << "tol " << tol;
    EXPECT_LT(error, previousError) << "a tighter tolerance gives a smaller error";
    previousError = error;
  }
}

// The error norm runs over the components that move: the free particle's x, y, v_x, v_y,
// not z and v_z (always 0) nor a pinned sun's. So the particle path takes exactly the steps
// of the plain ODE in (x, y, v_x, v_y) under the same tolerance (it used to divide by all
// 6n components, a tolerance about sqrt(3) looser on Arenstorf and on the pinned-sun orbit).
TEST(DormandPrince, ParticlePathTakesThePlainOdeStepsOnArenstorf) {
  for (double tol : {1e-7, 1e-9}) {
    Simulation sim = analysis::arenstorfScene(Integrator::Dopri5);
    sim.solver().setTolerances(tolerance(tol));
    const double T = analysis::ArenstorfOrbit::period;
    sim.step(T);
    Eigen::VectorXd y = analysis::ArenstorfOrbit::initial();
    OdeSolver solver(Integrator::Dopri5);
    solver.setTolerances(tolerance(tol));
    solver.advance(analysis::arenstorfRhs(), 0.0, y, T);
    EXPECT_EQ(sim.solver().stats().accepted, solver.stats().accepted) << tol;
    EXPECT_EQ(sim.solver().stats().rejected, solver.stats().rejected) << tol;
    // The same steps of the same method: rounding apart, the same orbit.
    EXPECT_NEAR(sim.particles().position(0).x(), y[0], 1e-9);
    EXPECT_NEAR(sim.particles().position(0).y(), y[1], 1e-9);
    EXPECT_EQ(sim.particles().position(0).z(), 0.0);
    // And its return error within the safety factor of the plain-ODE test above.
    const Eigen::VectorXd y0 = analysis::ArenstorfOrbit::initial();
    EXPECT_LE((sim.particles().position(0).head<2>() - y0.head<2>()).norm(), 1000.0 * tol);
  }
}

TEST(DormandPrince, PinnedSunKeplerTakesThePlainOdeSteps) {
  const analysis::KeplerOrbit orbit;  // e = 0.9
  for (double tol : {1e-7, 1e-9}) {
    Simulation sim = analysis::keplerScene(orbit, Integrator::Dopri5);
    sim.solver().setTolerances(tolerance(tol));
    sim.step(orbit.period());
    Eigen::VectorXd y = analysis::keplerOdeState(orbit.initial());
    OdeSolver solver(Integrator::Dopri5);
    solver.setTolerances(tolerance(tol));
    solver.advance(analysis::keplerRhs(orbit.GM), 0.0, y, orbit.period());
    EXPECT_EQ(sim.solver().stats().accepted, solver.stats().accepted) << tol;
    EXPECT_EQ(sim.solver().stats().rejected, solver.stats().rejected) << tol;
    const Eigen::Vector3d x = sim.particles().position(analysis::kPlanet);
    EXPECT_NEAR(x.x(), y[0], 1e-9);
    EXPECT_NEAR(x.y(), y[1], 1e-9);
  }
}

TEST(DormandPrince, StepSizeUnderflowAndTooManyStepsAreClearErrors) {
  // y' = y^2, y(0) = 1 blows up at t = 1.
  const OdeRhs f = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    dy = y.array().square();
  };
  OdeSolver solver(Integrator::Dopri5);
  solver.setTolerances(tolerance(1e-8));
  Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
  try {
    solver.advance(f, 0.0, y, 2.0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("step size underflow at t = "), std::string::npos)
        << e.what();
  }
  Tolerances few = tolerance(1e-8);
  few.maxSteps = 5;
  solver.setTolerances(few);
  y = Eigen::VectorXd::Ones(1);
  try {
    solver.advance(f, 0.0, y, 0.9);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 5 steps"), std::string::npos) << e.what();
  }
}

TEST(DormandPrince, RefusesBadTolerancesNamingTheField) {
  Solver solver(Integrator::Dopri5);
  Tolerances bad;
  bad.rtol = -1.0;
  EXPECT_THROW(solver.setTolerances(bad), std::invalid_argument);
  bad = {};
  bad.rtol = bad.atol = 0.0;
  try {
    solver.setTolerances(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not both 0"), std::string::npos) << e.what();
  }
  bad = {};
  bad.maxStep = 0.0;
  EXPECT_THROW(solver.setTolerances(bad), std::invalid_argument);
}

// A failed adaptive step inside Simulation::step leaves the state as it was.
TEST(DormandPrince, SimulationKeepsTheStateBeforeAFailedAdvance) {
  Simulation sim(Integrator::Dopri5);
  sim.particles().add({1, 0, 0}, Eigen::Vector3d::Zero(), 1.0, 1.0);
  const int fixed = sim.particles().add(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0, 1.0);
  sim.particles().block(fixed);
  sim.forces().add<PairwiseGravitation>(1.0);  // free fall into the origin at t = pi / 2^1.5
  Tolerances t = tolerance(1e-10);
  t.maxSteps = 2000;
  sim.solver().setTolerances(t);
  sim.step(0.5);  // fine
  const Eigen::Vector3d x = sim.particles().position(0), v = sim.particles().velocity(0);
  EXPECT_ANY_THROW(sim.step(2.0));
  EXPECT_EQ(sim.particles().position(0), x);
  EXPECT_EQ(sim.particles().velocity(0), v);
  EXPECT_EQ(sim.time(), 0.5);
}

TEST(DormandPrince, NamesAndOrders) {
  EXPECT_EQ(parseIntegrator("dopri5"), Integrator::Dopri5);
  EXPECT_EQ(parseIntegrator("Dormand_Prince"), Integrator::Dopri5);
  EXPECT_EQ(parseIntegrator("backward-euler"), Integrator::ImplicitEuler);
  EXPECT_EQ(order(Integrator::Dopri5), 5);
  EXPECT_EQ(order(Integrator::ImplicitEuler), 1);
  EXPECT_TRUE(isAdaptive(Integrator::Dopri5));
  EXPECT_FALSE(isAdaptive(Integrator::RK4));
  EXPECT_EQ(allIntegrators().size(), 8u);
}

}  // namespace
}  // namespace opensim::sim
