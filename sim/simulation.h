// A scene's simulation: a particle system, its forces, an integrator and colliders. One
// step = integrate (forces re-evaluated at every stage), collide, the after-step hooks, advance
// time, then check the state is finite. Reads like the thesis's listings:
//   Simulation sim(Integrator::RK4);
//   sim.particles().add({-10, 0, 0});   ...
//   sim.forces().add<PairwiseCoulomb>(200.0);
//   sim.step(0.01);
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/collision.h"
#include "sim/force.h"
#include "sim/integrator.h"
#include "sim/particle_system.h"

namespace opensim::sim {

// The state became non-finite: what() names the step, the time, the first free particle
// that went non-finite and the integrator, and suggests a smaller step or the integrators
// stable at larger steps than this one.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& message, double time, int particle)
      : std::runtime_error(message), time_(time), particle_(particle) {}
  double time() const { return time_; }
  int particle() const { return particle_; }

 private:
  double time_;
  int particle_;
};

class Simulation {
 public:
  explicit Simulation(Integrator method = Integrator::RK4) : solver_(method) {}

  ParticleSystem& particles() { return system_; }
  const ParticleSystem& particles() const { return system_; }
  ForceSet& forces() { return forces_; }
  const ForceSet& forces() const { return forces_; }
  ColliderList& colliders() { return colliders_; }
  const ColliderList& colliders() const { return colliders_; }

  // Something applied to the state after each step's colliders, in the order added, e.g.
  // contacts between particles (sim/gas.h's HardSpheres): called with the system and dt.
  using AfterStep = std::function<void(ParticleSystem&, double)>;
  void addAfterStep(AfterStep hook) { afterStep_.push_back(std::move(hook)); }

  Integrator integrator() const { return solver_.method(); }
  void setIntegrator(Integrator method) { solver_.setMethod(method); }
  // The solver: Dopri5's tolerances and adaptivity, and the step statistics.
  Solver& solver() { return solver_; }
  const Solver& solver() const { return solver_; }

  // Advances by dt: one step of the integrator, or, for the adaptive Dopri5, as many as its
  // tolerances need, landing exactly on t + dt (so a frame boundary is never overstepped);
  // then collides. Throws std::invalid_argument for dt not finite and > 0 or a force that
  // does not fit the system (or that implicit Euler cannot linearise); SimulationError if
  // the new state is not finite. On any exception the state is left as it was before the
  // step, so nothing non-finite or half-stepped is ever kept.
  void step(double dt);
  // `steps` steps of dt.
  void run(int steps, double dt);
  // Collisions counted during the last step, and each contact (sim/collision.h).
  int lastCollisions() const { return lastCollisions_; }
  const std::vector<Contact>& lastContacts() const { return lastContacts_; }
  // Steps taken since construction (the step a SimulationError names).
  long long steps() const { return steps_; }

  double time() const { return system_.time(); }
  double kineticEnergy() const;
  // Sum over the forces that define a potential (others contribute nothing).
  double potentialEnergy() const;
  // 64-bit FNV-1a over the bytes of x then v (determinism tests).
  std::uint64_t stateHash() const;

 private:
  ParticleSystem system_;
  ForceSet forces_;
  ColliderList colliders_;
  Solver solver_;
  Eigen::Matrix3Xd xBefore_, vBefore_;
  int lastCollisions_ = 0;
  std::vector<Contact> lastContacts_;
  std::vector<AfterStep> afterStep_;
  long long steps_ = 0;
  int validatedSize_ = -1;
  int validatedForces_ = -1;
};

// 64-bit FNV-1a of a byte range, continuing from `hash`.
std::uint64_t fnv1a(const void* data, std::size_t bytes,
                    std::uint64_t hash = 0xcbf29ce484222325ULL);

}  // namespace opensim::sim
