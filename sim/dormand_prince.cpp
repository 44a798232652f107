#include "sim/dormand_prince.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/integrator.h"

namespace opensim::sim {
namespace {

// The particle system's derivative on the stacked state [x v]: [v F(x, v, t) / m]. The
// forces take whole Matrix3Xd's, so x and v are copied out of the stack (O(n), as the
// cheapest force is).
struct ParticleRhs {
  const ParticleSystem& system;
  const ForceSet& forces;
  Eigen::Matrix3Xd& x;
  Eigen::Matrix3Xd& v;
  Eigen::Matrix3Xd& a;
  void operator()(double t, const Eigen::Matrix3Xd& y, Eigen::Matrix3Xd& dy) const {
    const Eigen::Index n = system.size();
    x = y.leftCols(n);
    v = y.rightCols(n);
    forces.evaluate(system, x, v, t, a);
    dy.leftCols(n) = v;
    dy.rightCols(n) = a.array().rowwise() * system.inverseMasses().transpose().array();
  }
};

struct PlainRhs {
  const OdeRhs& f;
  void operator()(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) const {
    f(t, y, dy);
    if (dy.size() != y.size()) {
      std::ostringstream msg;
      msg << "DormandPrince: the right-hand side resized dydt to " << dy.size()
          << " entries; the state has " << y.size();
      throw std::invalid_argument(msg.str());
    }
  }
};

}  // namespace

void Tolerances::validate(std::string_view where) const {
  std::ostringstream msg;
  msg << where << ": ";
  if (!(std::isfinite(rtol) && rtol >= 0.0) || !(std::isfinite(atol) && atol >= 0.0) ||
      rtol + atol == 0.0) {
    msg << "tolerances rtol and atol must be finite, >= 0 and not both 0; got rtol " << rtol
        << ", atol " << atol;
  } else if (!(std::isfinite(initialStep) && initialStep >= 0.0)) {
    msg << "initialStep must be finite and >= 0 (0 picks one), got " << initialStep;
  } else if (!(maxStep > 0.0)) {
    msg << "maxStep must be > 0, got " << maxStep;
  } else if (maxSteps <= 0) {
    msg << "maxSteps must be > 0, got " << maxSteps;
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

SolverStats& SolverStats::operator+=(const SolverStats& o) {
  accepted += o.accepted;
  rejected += o.rejected;
  evaluations += o.evaluations;
  jacobians += o.jacobians;
  linearIterations += o.linearIterations;
  return *this;
}

void DormandPrince::noteSize(Eigen::Index size) {
  if (size != size_) nextStep_ = 0.0;  // a new problem: pick a starting step afresh
  size_ = size;
}

void DormandPrince::load(const ParticleSystem& system) {
  const Eigen::Index n = system.size();
  state_.resize(3, 2 * n);
  state_.leftCols(n) = system.positions();
  state_.rightCols(n) = system.velocities();
}

void DormandPrince::store(ParticleSystem& system) const {
  const Eigen::Index n = system.size();
  system.positions() = state_.leftCols(n);
  system.velocities() = state_.rightCols(n);
}

void DormandPrince::step(ParticleSystem& system, const ForceSet& forces, double h,
                         SolverStats& stats) {
  checkStep(h, "DormandPrince::step");
  if (system.empty()) return;
  load(system);
  particles_.step(ParticleRhs{system, forces, x_, v_, a_}, system.time(), state_, h, stats);
  store(system);
}

void DormandPrince::advance(ParticleSystem& system, const ForceSet& forces, double duration,
                            const Tolerances& tolerances, SolverStats& stats) {
  checkStep(duration, "DormandPrince::advance");
  tolerances.validate("DormandPrince::advance");
  noteSize(6 * Eigen::Index(system.size()));
  if (system.empty()) return;
  load(system);
  // Pinned particles never move: their components stay out of the error norm.
  const Eigen::Index n = system.size();
  free_.setOnes(3, 2 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (system.isBlocked(int(i))) free_.col(i).setZero(), free_.col(n + i).setZero();
  try {
    nextStep_ = particles_.advance(ParticleRhs{system, forces, x_, v_, a_}, system.time(), state_,
                                   duration, nextStep_, tolerances, stats, &free_);
  } catch (...) {
    store(system);  // the last kept step
    nextStep_ = 0.0;
    throw;
  }
  store(system);
}

void DormandPrince::step(const OdeRhs& f, double t, Eigen::VectorXd& y, double h,
                         SolverStats& stats) {
  checkStep(h, "DormandPrince::step");
  ode_.step(PlainRhs{f}, t, y, h, stats);
}

void DormandPrince::advance(const OdeRhs& f, double t, Eigen::VectorXd& y, double duration,
                            const Tolerances& tolerances, SolverStats& stats) {
  checkStep(duration, "DormandPrince::advance");
  tolerances.validate("DormandPrince::advance");
  noteSize(y.size());
  if (y.size() == 0) return;
  try {
    nextStep_ = ode_.advance(PlainRhs{f}, t, y, duration, nextStep_, tolerances, stats);
  } catch (...) {
    nextStep_ = 0.0;
    throw;
  }
}

}  // namespace opensim::sim
