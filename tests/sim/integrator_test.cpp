#include "sim/integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/forces.h"
#include "tests/sim/recording_force.h"

namespace opensim::sim {
namespace {

Eigen::VectorXd one(double value) {
  return Eigen::VectorXd::Constant(1, value);
}

const OdeFunction kThesisProblem = [](double t, const Eigen::VectorXd& y) -> Eigen::VectorXd {
  return one(-2.0 * t - y[0]);
};

// SPEC 2.2: y(h) = -1 + h - 1.5 h^2 + 0.5 h^3 - 0.125 h^4 + 0.025 h^5 + O(h^6).
double taylor(double h, int order) {
  const double c[] = {-1.0, 1.0, -1.5, 0.5, -0.125, 0.025};
  double sum = 0.0;
  for (int k = order; k >= 0; --k) sum = sum * h + c[k];
  return sum;
}

TEST(Integrator, FirstStepOnTheTestProblemIsTheTaylorPolynomialOfItsOrder) {
  for (Integrator m :
       {Integrator::Euler, Integrator::Heun, Integrator::Midpoint, Integrator::RK4}) {
    const int p = order(m);
    for (double h : {0.2, 0.1, 0.05}) {
      const double y = solveOdeStep(m, kThesisProblem, 0.0, one(-1.0), h)[0];
      // For this linear problem every listed method reproduces its Taylor polynomial
      // exactly (worked out by hand in the thesis), so only rounding separates them ...
      EXPECT_NEAR(y, taylor(h, p), 1e-15) << name(m) << " h = " << h;
      // ... and the local error is the next Taylor term, c_{p+1} h^{p+1}, to O(h^{p+2}).
      const double exact = -3.0 * std::exp(-h) - 2.0 * h + 2.0;
      const double next = taylor(h, p + 1) - taylor(h, p);
      EXPECT_NEAR(exact - y, next, 2.0 * std::abs(next) * h) << name(m) << " h = " << h;
    }
  }
}

TEST(Integrator, NamesParseBackAndUnknownNamesListTheValidOnes) {
  for (Integrator m : allIntegrators()) EXPECT_EQ(parseIntegrator(name(m)), m);
  EXPECT_EQ(parseIntegrator("Modified_Euler"), Integrator::Heun);
  EXPECT_EQ(parseIntegrator("RK4"), Integrator::RK4);
  try {
    parseIntegrator("leapfrog");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'leapfrog'"), std::string::npos) << what;
    for (Integrator m : allIntegrators()) EXPECT_NE(what.find(name(m)), std::string::npos) << what;
  }
}

TEST(Integrator, PlainOdeRefusesTheSecondOrderMethodsAndBadSteps) {
  for (Integrator m : {Integrator::SymplecticEuler, Integrator::VelocityVerlet}) {
    EXPECT_THROW(
        {
          try {
            solveOdeStep(m, kThesisProblem, 0.0, one(-1.0), 0.1);
          } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("position/velocity"), std::string::npos);
            throw;
          }
        },
        std::invalid_argument);
  }
  for (double h : {0.0, -0.1, double(NAN), double(INFINITY)}) {
    try {
      solveOdeStep(Integrator::RK4, kThesisProblem, 0.0, one(-1.0), h);
      FAIL() << "h = " << h;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("dt must be finite and > 0"), std::string::npos);
    }
  }
}

TEST(Integrator, EvaluatesTheForcesOncePerStageAtTheStageTimes) {
  const double t0 = 1.0, h = 0.5;
  const std::vector<std::pair<Integrator, std::vector<double>>> expected = {
      {Integrator::Euler, {t0}},
      {Integrator::Heun, {t0, t0 + h}},
      {Integrator::Midpoint, {t0, t0 + h / 2}},
      {Integrator::RK4, {t0, t0 + h / 2, t0 + h / 2, t0 + h}},
      {Integrator::SymplecticEuler, {t0}},
      {Integrator::VelocityVerlet, {t0, t0 + h}}};
  for (const auto& [m, times] : expected) {
    ParticleSystem system;
    system.add(Eigen::Vector3d::Zero());
    system.setTime(t0);
    ForceSet forces;
    auto& recorder = forces.add<RecordingForce>();
    step(m, system, forces, h);
    EXPECT_EQ(recorder.times, times) << name(m);
    EXPECT_EQ(static_cast<int>(recorder.times.size()), forceEvaluationsPerStep(m)) << name(m);
    EXPECT_EQ(system.time(), t0) << "the solver leaves time to its caller";
  }
}

TEST(Integrator, BlockedParticlesNeverMoveUnderAnyIntegratorOrForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (Integrator m : allIntegrators()) {
    ParticleSystem system;
    for (int i = 0; i < 12; ++i) {
      system.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 1.0 + std::abs(u(rng)), 1.0);
    }
    for (int i : {0, 5, 11}) system.block(i);
    SpringList springs;
    for (int i = 0; i + 1 < system.size(); ++i) springs.add(i, i + 1, 1.0, 5.0, 0.5);
    ForceSet forces;
    forces.add<Weight>(Eigen::Vector3d(0, -9, 0));
    forces.add<Viscosity>(0.1);
    forces.add<PairwiseCoulomb>(200.0);
    forces.add<PairwiseGravitation>(1.0);
    forces.add<SpringForce>(springs);
    const Eigen::Matrix3Xd start = system.positions();
    for (int s = 0; s < 50; ++s) step(m, system, forces, 1e-3);
    for (int i : {0, 5, 11}) {
      EXPECT_EQ(system.position(i), Eigen::Vector3d(start.col(i))) << name(m) << " particle " << i;
      EXPECT_EQ(system.velocity(i), Eigen::Vector3d::Zero()) << name(m);
    }
    EXPECT_NE(system.position(1), Eigen::Vector3d(start.col(1))) << "free particles do move";
  }
}

TEST(Integrator, SolverRefusesBadSteps) {
  ParticleSystem system;
  system.add(Eigen::Vector3d::Zero());
  ForceSet forces;
  Solver solver(Integrator::RK4);
  for (double dt : {0.0, -1.0, double(NAN), double(INFINITY)}) {
    try {
      solver.step(system, forces, dt);
      FAIL() << "dt = " << dt;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("Solver::step: dt must be finite and > 0"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace opensim::sim
