// The force interface and the ordered set of forces a scene adds (thesis 3.4, SPEC 2.3).
// A force adds its contribution for the WHOLE system in one call (no virtual call per
// particle); integrators call the set at every stage with that stage's state.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/particle_system.h"

namespace opensim::sim {

class ForceJacobian;  // sim/force_jacobian.h

class Force {
 public:
  virtual ~Force() = default;

  // Adds this force's contribution to f (3 x n, already sized and holding other forces)
  // for the state (x, v) at time t. Masses, charges and blocked flags come from `system`;
  // x and v are the integrator's stage state, not necessarily system.positions().
  virtual void accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                          const Eigen::Matrix3Xd& v, double t, Eigen::Matrix3Xd& f) const = 0;

  // Potential energy of the configuration x, for conservative forces; nullopt where the
  // force has none (viscosity, a voxel field, damping terms are not counted).
  virtual std::optional<double> potentialEnergy(const ParticleSystem& /*system*/,
                                                const Eigen::Matrix3Xd& /*x*/) const {
    return std::nullopt;
  }

  // Refuses a force that does not fit the system (e.g. a spring naming particle 17 in a
  // system of 16), with a message naming both. Called by Simulation before stepping.
  virtual void validate(const ParticleSystem& /*system*/) const {}

  // The implicit Euler step's hook: adds dF/dx and dF/dv of this force at (x, v, t) to
  // `jacobian` and returns true, or returns false (the default) when the force gives no
  // analytic Jacobian. The implicit step then differentiates such a force numerically in a
  // small system and refuses it, naming it, in a large one (sim/implicit_euler.h).
  virtual bool addJacobians(const ParticleSystem& /*system*/, const Eigen::Matrix3Xd& /*x*/,
                            const Eigen::Matrix3Xd& /*v*/, double /*t*/,
                            ForceJacobian& /*jacobian*/) const {
    return false;
  }
  // True when addJacobians gives the Jacobians (so it never returns false).
  virtual bool hasJacobians() const { return false; }

  virtual std::string name() const = 0;
};

// An ordered list of forces, evaluated in order at every integrator stage.
class ForceSet {
 public:
  // Constructs a force in place and returns it, so a scene can keep tuning it:
  //   auto& springs = forces.add<SpringForce>(list);
  template <class F, class... Args>
  F& add(Args&&... args) {
    auto force = std::make_shared<F>(std::forward<Args>(args)...);
    F& ref = *force;
    forces_.push_back(std::move(force));
    return ref;
  }
  void add(std::shared_ptr<Force> force);
  void clear() { forces_.clear(); }
  int size() const { return static_cast<int>(forces_.size()); }
  bool empty() const { return forces_.empty(); }
  Force& operator[](int i) { return *forces_.at(i); }
  const Force& operator[](int i) const { return *forces_.at(i); }

  // f = sum of all forces at (x, v, t); f is resized to 3 x n (no allocation once sized).
  void evaluate(const ParticleSystem& system, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                double t, Eigen::Matrix3Xd& f) const;
  // Sum of the potential energies the forces define (0 if none does).
  double potentialEnergy(const ParticleSystem& system, const Eigen::Matrix3Xd& x) const;
  void validate(const ParticleSystem& system) const;

 private:
  std::vector<std::shared_ptr<Force>> forces_;
};

}  // namespace opensim::sim
