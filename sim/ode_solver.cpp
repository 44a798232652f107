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
  switch (method_) {
    case Integrator::Euler:
      return explicit_.euler(f, t, y, h, stats_);
    case Integrator::Heun:
      return explicit_.heun(f, t, y, h, stats_);
    case Integrator::Midpoint:
      return explicit_.midpoint(f, t, y, h, stats_);
    case Integrator::RK4:
      return explicit_.rk4(f, t, y, h, stats_);
    case Integrator::Dopri5:
      return dopri_.step(f, t, y, h, stats_);
    case Integrator::SymplecticEuler:
    case Integrator::VelocityVerlet:
    case Integrator::ImplicitEuler:
      break;  // refused by the constructor
  }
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
