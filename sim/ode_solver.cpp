// OdeSolver: the plain-ODE path with its stage vectors kept between steps (sim/integrator.h),
// and solveOdeStep/solveOde on it.
#include <stdexcept>
#include <string>

#include "sim/integrator.h"

namespace opensim::sim {
namespace {

// "euler, heun, midpoint, rk4 or dopri5": the methods the facts table allows on y' = f(t, y).
std::string plainOdeMethods() {
  std::string list, last;
  for (Integrator m : allIntegrators()) {
    if (needsSecondOrderSystem(m)) continue;
    if (!last.empty()) list += (list.empty() ? "" : ", ") + last;
    last = std::string(name(m));
  }
  return list + " or " + last;
}

}  // namespace

OdeSolver::OdeSolver(Integrator method) : method_(method) {
  if (needsSecondOrderSystem(method)) {
    throw std::invalid_argument("OdeSolver: " + std::string(name(method)) +
                                " needs a position/velocity system; step a ParticleSystem with "
                                "it, or use " +
                                plainOdeMethods() + " for y' = f(t, y)");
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
    default:
      return;  // the position/velocity methods: refused by the constructor
  }
}

void OdeSolver::advance(const OdeRhs& f, double t, Eigen::VectorXd& y, double duration) {
  if (isAdaptive(method_)) {
    dopri_.advance(f, t, y, duration, tolerances_, stats_);
  } else {
    step(f, t, y, duration);
  }
}

double OdeSolver::run(const OdeRhs& f, double t0, Eigen::VectorXd& y, double h, long long steps) {
  for (long long s = 0; s < steps; ++s) step(f, t0 + double(s) * h, y, h);
  return t0 + double(steps) * h;
}

Eigen::VectorXd solveOdeStep(Integrator method, const OdeFunction& f, double t,
                             const Eigen::VectorXd& y, double h) {
  return solveOde(method, f, t, y, h, 1);
}

Eigen::VectorXd solveOde(Integrator method, const OdeFunction& f, double t0,
                         const Eigen::VectorXd& y0, double h, int steps) {
  checkStep(h, "solveOde");
  OdeSolver solver(method);
  Eigen::VectorXd y = y0;
  solver.run([&f](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = f(t, z); }, t0, y,
             h, steps);
  return y;
}

}  // namespace opensim::sim
