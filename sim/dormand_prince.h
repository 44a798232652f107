// The adaptive embedded Runge-Kutta method of Dormand and Prince, 5(4) (J. Comp. Appl. Math. 6,
// 1980; Hairer, Norsett & Wanner, Solving ODEs I, II.4-5): 7 stages, the last one also the
// first of the next step (FSAL), the 5th-order solution carried on (local extrapolation) and
// the embedded 4th-order one giving the error estimate. For particle systems (the (x, v)
// state and a = F/m) and for plain ODEs y' = f(t, y).
//
// Error control: sc_i = atol + rtol max(|y_i|, |y_new_i|) per component (positions and
// velocities alike), err = sqrt(mean((e_i / sc_i)^2)); a step is kept when err <= 1 and
// redone smaller otherwise; the next step is h min(10, max(0.2, 0.9 err^(-1/5))) (no growth
// right after a rejection). advance() never steps past its end: the step that would reach
// it (or come within 1% of it) is cut to land exactly there, and the step it would have
// taken is carried to the next call, so frame boundaries do not shrink the steps.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <string_view>

#include "sim/force.h"
#include "sim/particle_system.h"

namespace opensim::sim {

struct Tolerances {
  double rtol = 1e-6;
  double atol = 1e-6;
  double initialStep = 0.0;  // first trial step; 0 picks one (Hairer et al., II.4)
  double maxStep = std::numeric_limits<double>::infinity();
  long long maxSteps = 10'000'000;  // per advance(); more throws std::runtime_error
  // Throws std::invalid_argument naming `where` and the field unless rtol, atol >= 0 (not
  // both 0), initialStep >= 0, maxStep > 0 and maxSteps > 0.
  void validate(std::string_view where) const;
};

// What a solver did, summed over its calls (Solver::stats(), OdeSolver::stats()).
struct SolverStats {
  long long accepted = 0;          // steps kept (every step of a fixed-step method)
  long long rejected = 0;          // adaptive steps over the tolerance, redone smaller
  long long evaluations = 0;       // evaluations of the whole force set (or of f)
  long long jacobians = 0;         // Jacobian assemblies (implicit Euler)
  long long linearIterations = 0;  // conjugate-gradient iterations (implicit Euler)
  SolverStats& operator+=(const SolverStats& o);
};

// dydt = f(t, y), written into dydt (sized like y by the caller): no allocation per call.
using OdeRhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;

// A particle system's (x, v), or its derivative (v, a), as the stages see it.
struct PhaseState {
  Eigen::Matrix3Xd x, v;
};

class DormandPrince {
 public:
  // Particle systems, from system.time(), which they leave unchanged (as Solver::step).
  // One step of h: the 5th-order solution, 6 force evaluations.
  void step(ParticleSystem& system, const ForceSet& forces, double h, SolverStats& stats);
  // Adaptive over [t, t + duration], landing exactly on its end. Throws std::runtime_error
  // (naming the time, step and tolerances) when the step underflows or maxSteps is exceeded;
  // the system is then left where the last kept step put it.
  void advance(ParticleSystem& system, const ForceSet& forces, double duration,
               const Tolerances& tolerances, SolverStats& stats);

  // The same for y' = f(t, y), y updated in place from time t.
  void step(const OdeRhs& f, double t, Eigen::VectorXd& y, double h, SolverStats& stats);
  void advance(const OdeRhs& f, double t, Eigen::VectorXd& y, double duration,
               const Tolerances& tolerances, SolverStats& stats);

  // The step the next advance() tries first (0: it picks one); reset() forgets it.
  double nextStep() const { return nextStep_; }
  void reset() { nextStep_ = 0.0; }

 private:
  void noteSize(Eigen::Index size);

  std::array<PhaseState, 7> phaseK_;
  PhaseState phaseY_, phaseNew_, phaseErr_;
  std::array<Eigen::VectorXd, 7> odeK_;
  Eigen::VectorXd odeNew_, odeErr_;
  double nextStep_ = 0.0;
  Eigen::Index size_ = -1;
};

}  // namespace opensim::sim
