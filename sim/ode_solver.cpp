// OdeSolver: the plain-ODE path with its stage vectors kept between steps (sim/integrator.h).
#include <stdexcept>
#include <string>

#include "sim/integrator.h"

namespace opensim::sim {

OdeSolver::OdeSolver(Integrator method) : method_(method) {
  if (needsSecondOrderSystem(method)) {
    throw std::invalid_argument("OdeSolver: " + std::string(name(method)) +
                                " needs a position/velocity system; use euler, heun, midpoint, "
                                "rk4 or dopri5 for y' = f(t, y)");
  }
}

void OdeSolver::setTolerances(const Tolerances& tolerances) {
  tolerances.validate("OdeSolver::setTolerances");
  tolerances_ = tolerances;
  dopri_.reset();
}

void OdeSolver::step(const OdeRhs& f, double t, Eigen::VectorXd& y, double h) {
  checkStep(h, "OdeSolver::step");
  const Eigen::Index n = y.size();
  // Same-size resizes are no-ops: nothing is allocated once the size is stable.
  k1_.resize(n);
  k2_.resize(n);
  switch (method_) {
    case Integrator::Euler:
      f(t, y, k1_);
      y += h * k1_;
      stats_.evaluations += 1;
      break;
    case Integrator::Heun:  // y+ = y + h (k1 + k2) / 2, k2 at (t + h, y + h k1)
      f(t, y, k1_);
      tmp_ = y + h * k1_;
      f(t + h, tmp_, k2_);
      y += (0.5 * h) * (k1_ + k2_);
      stats_.evaluations += 2;
      break;
    case Integrator::Midpoint:  // y+ = y + h k2, k2 at (t + h/2, y + h k1 / 2)
      f(t, y, k1_);
      tmp_ = y + (0.5 * h) * k1_;
      f(t + 0.5 * h, tmp_, k2_);
      y += h * k2_;
      stats_.evaluations += 2;
      break;
    case Integrator::RK4:
      k3_.resize(n);
      k4_.resize(n);
      f(t, y, k1_);
      tmp_ = y + (0.5 * h) * k1_;
      f(t + 0.5 * h, tmp_, k2_);
      tmp_ = y + (0.5 * h) * k2_;
      f(t + 0.5 * h, tmp_, k3_);
      tmp_ = y + h * k3_;
      f(t + h, tmp_, k4_);
      y += (h / 6.0) * (k1_ + 2.0 * (k2_ + k3_) + k4_);
      stats_.evaluations += 4;
      break;
    case Integrator::Dopri5:
      dopri_.step(f, t, y, h, stats_);
      return;  // counted its own step
    case Integrator::SymplecticEuler:
    case Integrator::VelocityVerlet:
    case Integrator::ImplicitEuler:
      break;  // refused by the constructor
  }
  ++stats_.accepted;
}

void OdeSolver::advance(const OdeRhs& f, double t, Eigen::VectorXd& y, double duration) {
  if (method_ == Integrator::Dopri5) {
    dopri_.advance(f, t, y, duration, tolerances_, stats_);
  } else {
    step(f, t, y, duration);
  }
}

double OdeSolver::run(const OdeRhs& f, double t0, Eigen::VectorXd& y, double h, long long steps) {
  for (long long s = 0; s < steps; ++s) step(f, t0 + double(s) * h, y, h);
  return t0 + double(steps) * h;
}

}  // namespace opensim::sim
