// Numerical integrators (thesis 3.3, SPEC 2.2). Every method steps the whole system at
// once and re-evaluates all forces at every stage; the same methods also solve a plain
// first-order ODE y' = f(t, y), which is how the thesis checks them.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>
#include <string_view>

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
};

// Every integrator, in the order above.
std::span<const Integrator> allIntegrators();
// Lower-case names for the command line: euler, heun, midpoint, rk4, symplectic-euler,
// velocity-verlet.
std::string_view name(Integrator method);
// Accepts the names above (case-insensitive, '_' for '-'), plus "modified-euler" (= heun)
// and "rk2" (= heun). Throws std::invalid_argument listing the valid names.
Integrator parseIntegrator(std::string_view text);
int order(Integrator method);
int forceEvaluationsPerStep(Integrator method);
// True for methods that only apply to position/velocity systems (symplectic Euler,
// velocity Verlet): solveOdeStep refuses them.
bool needsSecondOrderSystem(Integrator method);

// Throws std::invalid_argument unless dt is finite and > 0; `where` names the caller.
void checkStep(double dt, std::string_view where);

// Steps particle systems; owns the stage buffers so that a step allocates nothing once
// the system's size is stable. One Solver per simulation (not shared across threads).
class Solver {
 public:
  explicit Solver(Integrator method = Integrator::RK4) : method_(method) {}
  Integrator method() const { return method_; }
  void setMethod(Integrator method) { method_ = method; }

  // Advances positions and velocities by dt from system.time() (which it does NOT
  // change: Simulation advances it after collisions). Blocked particles never move.
  void step(ParticleSystem& system, const ForceSet& forces, double dt);

  // The thesis's names: solver.euler(ps, forces, dt), solver.rungeKutta4(...).
  void euler(ParticleSystem& s, const ForceSet& f, double dt) {
    stepWith(Integrator::Euler, s, f, dt);
  }
  void rungeKutta2(ParticleSystem& s, const ForceSet& f, double dt) {
    stepWith(Integrator::Heun, s, f, dt);
  }
  void rungeKutta4(ParticleSystem& s, const ForceSet& f, double dt) {
    stepWith(Integrator::RK4, s, f, dt);
  }

 private:
  void stepWith(Integrator method, ParticleSystem& system, const ForceSet& forces, double dt);
  // a = F(x, v, t) / m into acc_ (blocked particles have inverse mass 0).
  void accelerations(const ParticleSystem& system, const ForceSet& forces,
                     const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, double t,
                     Eigen::Matrix3Xd& out);

  Integrator method_;
  Eigen::Matrix3Xd xs_, vs_, acc_, sumX_, sumV_;  // stage state, acceleration, RK sums
};

// One step with a temporary Solver's method (a thread-local workspace, reused).
void step(Integrator method, ParticleSystem& system, const ForceSet& forces, double dt);

// A plain first-order ODE y' = f(t, y).
using OdeFunction = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& y)>;
// y(t + h) by one step of `method`. Throws std::invalid_argument for the second-order
// methods (symplectic Euler, velocity Verlet) and for a bad h.
Eigen::VectorXd solveOdeStep(Integrator method, const OdeFunction& f, double t,
                             const Eigen::VectorXd& y, double h);
// `steps` steps of size h from (t0, y0).
Eigen::VectorXd solveOde(Integrator method, const OdeFunction& f, double t0,
                         const Eigen::VectorXd& y0, double h, int steps);

}  // namespace opensim::sim
