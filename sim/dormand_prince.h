// The adaptive embedded Runge-Kutta method of Dormand and Prince, 5(4) (J. Comp. Appl. Math. 6,
// 1980; Hairer, Norsett & Wanner, Solving ODEs I, II.4-5): 7 stages, the last one also the
// first of the next step (FSAL), the 5th-order solution carried on (local extrapolation) and
// the embedded 4th-order one giving the error estimate. For particle systems (the (x, v)
// state and a = F/m) and for plain ODEs y' = f(t, y).
//
// Error control: sc_i = atol + rtol max(|y_i|, |y_new_i|) per component (positions and
// velocities alike), err = sqrt(mean((e_i / sc_i)^2)), the mean over the components that
// move (free particles' coordinates, on the axes where some free particle's position,
// velocity or acceleration is not 0 when advance() starts); a step is kept when err <= 1 and
// redone smaller otherwise; the next step is h min(10, max(0.2, 0.9 err^(-1/5))) (no growth
// right after a rejection). The controller works on err^2 (no square root), with the weights
// 1 / sc_i formed before the last stage and err^(-1/5) from a table and a polynomial (to
// ~1.4e-6, not pow): every step's next stages wait on it (sim/ode_core.h). advance() never
// steps past its end: the step that would reach it (or come within 1% of it) is cut to land
// exactly there, and the step it would have taken is carried to the next call, so frame
// boundaries do not shrink the steps.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "sim/force.h"
#include "sim/ode_core.h"
#include "sim/particle_system.h"

namespace opensim::sim {

// dydt = f(t, y), written into dydt (sized like y by the caller): no allocation per call.
using OdeRhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;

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
  // A checkpoint's continuation: the step to try next for a problem of `size` components
  // (6 per particle), as nextStep() and the size were when it was saved.
  void resume(double nextStep, Eigen::Index size) {
    nextStep_ = nextStep;
    size_ = size;
  }

 private:
  void noteSize(Eigen::Index size);
  void load(const ParticleSystem& system);
  void store(ParticleSystem& system) const;

  DormandPrinceCore<Eigen::Matrix3Xd> particles_;  // state: x then v, 2n columns
  DormandPrinceCore<Eigen::VectorXd> ode_;
  Eigen::Matrix3Xd state_, x_, v_, a_, free_;
  double nextStep_ = 0.0;
  Eigen::Index size_ = -1;
};

}  // namespace opensim::sim
