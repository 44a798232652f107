// Numerical integrators (thesis 3.3, SPEC 2.2). Every method steps the whole system at
// once and re-evaluates all forces at every stage; the same methods also solve a plain
// first-order ODE y' = f(t, y), which is how the thesis checks them.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/dormand_prince.h"
#include "sim/force.h"
#include "sim/particle_system.h"

namespace opensim::sim {

enum class Integrator {
  Euler,            // order 1, 1 force evaluation
  Heun,             // RK2 a = b = 1/2, alpha = beta = 1 (thesis: "modified Euler"), order 2
  Midpoint,         // RK2 a = 0, b = 1, alpha = beta = 1/2 (thesis: "Heun"), order 2
  RK4,              // classical Runge-Kutta, order 4, 4 evaluations
  SymplecticEuler,  // v += h a(x, v); x += h v_new; order 1, 1 evaluation
  VelocityVerlet,   // kick-drift-kick, order 2, 2 evaluations (no caching across steps)
  Dopri5,           // Dormand-Prince 5(4), adaptive with error control (sim/dormand_prince.h);
                    // a fixed step of it is order 5, 6 evaluations
  ImplicitEuler,    // linearly implicit backward Euler (Baraff & Witkin), order 1, 1 evaluation
                    // and 1 Jacobian a step, stable on stiff springs (sim/implicit_euler.h)
};

class ImplicitEuler;

// What is known of each method, in one table (sim/integrator.cpp).
struct IntegratorFacts {
  Integrator method;
  std::string_view name;                    // for the command line
  std::array<std::string_view, 2> aliases;  // also accepted by parseIntegrator ("" unused)
  int order;                                // of one step (Dopri5: its fixed step, 5)
  int evaluations;                          // force evaluations per fixed step
  bool needsSecondOrderSystem;              // position/velocity systems only
  bool adaptive;                            // Solver::advance picks its own steps
  // Where the position update takes its velocity within the step, as a share w of the
  // velocity change (x+ - x = h (v + w (v+ - v)) under constant acceleration): 0 Euler,
  // 1 symplectic and implicit Euler, 1/2 the rest. Colliders use it (ColliderList::apply).
  double endVelocityWeight;
  // The largest omega h at which the oscillator x'' = -omega^2 x - 2 zeta omega x' does not
  // grow, at zeta = 0 and at zeta = 0.1 (measured: docs/accuracy/stability.csv).
  double stableOmegaH, stableOmegaHDamped;
};
const IntegratorFacts& facts(Integrator method);

// Every integrator, in the order above.
std::span<const Integrator> allIntegrators();
// Lower-case names for the command line: euler, heun, midpoint, rk4, symplectic-euler,
// velocity-verlet, dopri5, implicit-euler.
std::string_view name(Integrator method);
// Accepts the names above (case-insensitive, '_' for '-'), plus "modified-euler" (= heun)
// and "rk2" (= heun), "dormand-prince" (= dopri5), "backward-euler" (= implicit-euler).
// Throws std::invalid_argument listing the valid names.
Integrator parseIntegrator(std::string_view text);
// The order of one step of the method (Dopri5: its fixed step, 5).
int order(Integrator method);
// Per fixed step (an adaptive Dopri5 advance uses 6 per tried step + 1: see Solver::stats()).
int forceEvaluationsPerStep(Integrator method);
// True for methods that only apply to position/velocity systems (symplectic Euler,
// velocity Verlet, implicit Euler): solveOdeStep refuses them.
bool needsSecondOrderSystem(Integrator method);
// Dopri5: Solver::advance (so Simulation::step) chooses its own steps inside the interval.
bool isAdaptive(Integrator method);

// Whether `method` can step a system of `particles` particles under `forces`: every method
// can, except implicit Euler with a force it cannot linearise (sim/implicit_euler.h). The
// reason names the force. Demos list the applicable methods with applicableIntegrators().
std::optional<std::string> unsupportedReason(Integrator method, const ForceSet& forces,
                                             int particles);
bool supports(Integrator method, const ForceSet& forces, int particles);
std::vector<Integrator> applicableIntegrators(const ForceSet& forces, int particles);

// Throws std::invalid_argument unless dt is finite and > 0; `where` names the caller.
void checkStep(double dt, std::string_view where);

// Steps particle systems; owns the stage buffers so that a step allocates nothing once
// the system's size is stable. One Solver per simulation (not shared across threads).
class Solver {
 public:
  explicit Solver(Integrator method = Integrator::RK4) : method_(method) {}
  Integrator method() const { return method_; }
  void setMethod(Integrator method);

  // Advances positions and velocities by ONE step of dt from system.time() (which it does
  // NOT change: Simulation advances it after collisions). Blocked particles never move.
  // Dopri5 takes one fixed step (order 5) here; advance() is its adaptive form.
  void step(ParticleSystem& system, const ForceSet& forces, double dt);
  // Advances by `duration`: Dopri5 (when adaptive(), the default) in steps of its own
  // choosing under tolerances(), landing exactly on the end; every other method (and a
  // non-adaptive Dopri5) in one step, as step(). Simulation::step calls this.
  void advance(ParticleSystem& system, const ForceSet& forces, double duration);

  // Error control of the adaptive method; throws std::invalid_argument for bad values.
  void setTolerances(const Tolerances& tolerances);
  const Tolerances& tolerances() const { return tolerances_; }
  void setAdaptive(bool adaptive) { adaptive_ = adaptive; }
  bool adaptive() const { return adaptive_; }
  // The adaptive method's memory between advances (its next trial step), for checkpoints:
  // resumeAdaptive(adaptiveStep(), n) makes the next advance of n particles the same as here.
  double adaptiveStep() const { return dopri_.nextStep(); }
  void resumeAdaptive(double nextStep, int particles) {
    dopri_.resume(nextStep, 6 * Eigen::Index(particles));
  }

  // Steps, rejections, force evaluations and Jacobians since construction or resetStats().
  const SolverStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 private:
  struct ParticleStages;  // the explicit stages on x and v (sim/integrator.cpp)
  void stepWith(Integrator method, ParticleSystem& system, const ForceSet& forces, double dt);
  // a = F(x, v, t) / m into acc_ (blocked particles have inverse mass 0).
  void accelerations(const ParticleSystem& system, const ForceSet& forces,
                     const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, double t,
                     Eigen::Matrix3Xd& out);
  ImplicitEuler& implicitWorkspace();

  // The implicit step's sparse workspace, made on first use; a copied Solver makes its own.
  struct ImplicitSlot {
    ImplicitSlot() = default;
    ImplicitSlot(const ImplicitSlot&) {}
    ImplicitSlot& operator=(const ImplicitSlot&) { return *this; }
    std::shared_ptr<ImplicitEuler> workspace;
  };

  Integrator method_;
  Eigen::Matrix3Xd xs_, vs_, acc_, sumX_, sumV_;  // stage state, acceleration, RK sums
  DormandPrince dopri_;
  ImplicitSlot implicit_;
  Tolerances tolerances_;
  bool adaptive_ = true;
  SolverStats stats_;
};

// One step (as Solver::step) with a temporary Solver's method (a thread-local workspace).
void step(Integrator method, ParticleSystem& system, const ForceSet& forces, double dt);

// A plain first-order ODE y' = f(t, y).
using OdeFunction = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& y)>;
// y(t + h) by one step of `method` (Dopri5: one fixed step), on an OdeSolver. Throws
// std::invalid_argument for the position/velocity methods (symplectic Euler, velocity Verlet,
// implicit Euler) and for a bad h.
Eigen::VectorXd solveOdeStep(Integrator method, const OdeFunction& f, double t,
                             const Eigen::VectorXd& y, double h);
// `steps` steps of size h from (t0, y0).
Eigen::VectorXd solveOde(Integrator method, const OdeFunction& f, double t0,
                         const Eigen::VectorXd& y0, double h, int steps);
// The plain-ODE path without allocation per step: f writes dy/dt into a buffer (OdeRhs), and
// the stage vectors are kept between steps. For loops that step an ODE many times.
class OdeSolver {
 public:
  // Throws std::invalid_argument for the position/velocity-only methods.
  explicit OdeSolver(Integrator method = Integrator::RK4);
  Integrator method() const { return method_; }
  // One step of h from (t, y), y in place.
  void step(const OdeRhs& f, double t, Eigen::VectorXd& y, double h);
  // Over `duration` from t: Dopri5 adaptively under tolerances(), landing on the end; the
  // others in one step.
  void advance(const OdeRhs& f, double t, Eigen::VectorXd& y, double duration);
  // `steps` steps of h from (t0, y); returns the final time.
  double run(const OdeRhs& f, double t0, Eigen::VectorXd& y, double h, long long steps);
  void setTolerances(const Tolerances& tolerances);
  const Tolerances& tolerances() const { return tolerances_; }
  const SolverStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 private:
  Integrator method_;
  ExplicitCore<Eigen::VectorXd> explicit_;
  DormandPrince dopri_;
  Tolerances tolerances_;
  SolverStats stats_;
};

}  // namespace opensim::sim
