// Observed order of convergence by halving dt, against each method's theoretical order:
// on the thesis's test problem (plain ODE path) and on oscillators (particle-system path).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim/forces.h"
#include "sim/integrator.h"

namespace opensim::sim {
namespace {

constexpr double kOrderTolerance = 0.15;

// Observed order from the errors at steps h and h/2: log2(e(h) / e(h/2)).
double observedOrder(const std::function<double(int steps)>& errorWithSteps, int steps) {
  return std::log2(errorWithSteps(steps) / errorWithSteps(2 * steps));
}

// The step counts (over the interval) where each method is in its asymptotic regime yet
// well above round-off: RK4's error is ~1e-9 at 40 steps.
int baseSteps(Integrator m) {
  return order(m) >= 4 ? 20 : 200;
}

// Thesis 3.3: y' = -2t - y, y(0) = -1, exact y = -3 e^-t - 2t + 2.
TEST(IntegratorConvergence, ThesisTestProblemEveryFirstOrderSolverMethod) {
  const OdeFunction f = [](double t, const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return Eigen::VectorXd::Constant(1, -2.0 * t - y[0]);
  };
  const double T = 2.0;
  const double exact = -3.0 * std::exp(-T) - 2.0 * T + 2.0;
  for (Integrator m : allIntegrators()) {
    if (needsSecondOrderSystem(m)) continue;
    const auto error = [&](int steps) {
      const Eigen::VectorXd y =
          solveOde(m, f, 0.0, Eigen::VectorXd::Constant(1, -1.0), T / steps, steps);
      return std::abs(y[0] - exact);
    };
    for (int steps : {baseSteps(m), 2 * baseSteps(m)}) {
      EXPECT_NEAR(observedOrder(error, steps), order(m), kOrderTolerance)
          << name(m) << " from " << steps << " steps";
    }
  }
}

// A time-dependent force checks that each stage is evaluated at its own time.
class DrivingForce : public Force {
 public:
  void accumulate(const ParticleSystem& s, const Eigen::Matrix3Xd&, const Eigen::Matrix3Xd&,
                  double t, Eigen::Matrix3Xd& f) const override {
    for (int i = 0; i < s.size(); ++i) f(0, i) += s.mass(i) * std::cos(t);
  }
  std::string name() const override { return "Driving"; }
};

struct Scenario {
  const char* label;
  double viscosity;  // c in x'' + c x' + x = 0 (unit mass, unit stiffness)
  bool driven;       // adds cos(t) along x instead of the spring
};

// Exact state at time T of one particle at x0 = (1, 0, 0), v0 = (0, 0.5, 0).
Eigen::Matrix<double, 6, 1> exactState(const Scenario& s, double T) {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  if (s.driven) {  // x'' = cos t: x = x0 + v0 t + 1 - cos t
    out << 1.0 + 1.0 - std::cos(T), 0.5 * T, 0.0, std::sin(T), 0.5, 0.0;
    return out;
  }
  // x'' + c x' + x = 0 per axis, underdamped: e^(-ct/2) (A cos wt + B sin wt).
  const double c = s.viscosity, w = std::sqrt(1.0 - 0.25 * c * c), e = std::exp(-0.5 * c * T);
  const auto axis = [&](double x0, double v0, double& x, double& v) {
    const double A = x0, B = (v0 + 0.5 * c * x0) / w;
    const double cs = std::cos(w * T), sn = std::sin(w * T);
    x = e * (A * cs + B * sn);
    v = -0.5 * c * x + e * w * (-A * sn + B * cs);
  };
  axis(1.0, 0.0, out[0], out[3]);
  axis(0.0, 0.5, out[1], out[4]);
  return out;
}

double dynamicsError(Integrator m, const Scenario& s, double T, int steps) {
  ParticleSystem system;
  ForceSet forces;
  const int anchor = system.add(Eigen::Vector3d::Zero());
  system.block(anchor);
  const int p = system.add({1.0, 0.0, 0.0}, {0.0, 0.5, 0.0}, 1.0);
  if (s.driven) {
    forces.add<DrivingForce>();
  } else {
    SpringList springs;
    springs.add(anchor, p, 0.0, 1.0, 0.0);  // zero rest length: a linear restoring force
    forces.add<SpringForce>(springs);
    if (s.viscosity > 0.0) forces.add<Viscosity>(s.viscosity);
  }
  Solver solver(m);
  const double h = T / steps;
  for (int k = 0; k < steps; ++k) {
    solver.step(system, forces, h);
    system.setTime(system.time() + h);
  }
  const auto exact = exactState(s, T);
  return std::max((system.position(p) - exact.head<3>()).norm(),
                  (system.velocity(p) - exact.tail<3>()).norm());
}

TEST(IntegratorConvergence, OscillatorsThroughTheParticleSystemPath) {
  const Scenario scenarios[] = {{"harmonic oscillator", 0.0, false},
                                {"damped oscillator (velocity-dependent force)", 0.3, false},
                                {"driven particle (time-dependent force)", 0.0, true}};
  const double T = 3.0;
  for (const Scenario& s : scenarios) {
    for (Integrator m : allIntegrators()) {
      const auto error = [&](int steps) { return dynamicsError(m, s, T, steps); };
      for (int steps : {baseSteps(m), 2 * baseSteps(m)}) {
        EXPECT_NEAR(observedOrder(error, steps), order(m), kOrderTolerance)
            << name(m) << " on the " << s.label << " from " << steps << " steps";
      }
    }
  }
}

}  // namespace
}  // namespace opensim::sim
