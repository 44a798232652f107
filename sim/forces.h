// The concrete forces of the thesis (3.4, 3.5; SPEC 2.3, 2.4). Each evaluates the whole
// system in one tight loop; pairwise forces give particle 1 exactly minus particle 2's
// force, so momentum is conserved (Newton's third law).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/force.h"
#include "sim/spring.h"
#include "sim/voxel_grid.h"

namespace opensim::sim {

// f = m g on every particle (the weight; the demos use g = (0, -9, 0)).
// Potential -m g.x. Jacobians: zero (the implicit step's force at the start is exact).
class ConstantAcceleration : public Force {
 public:
  explicit ConstantAcceleration(const Eigen::Vector3d& g);
  Eigen::Vector3d g;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::optional<double> potentialEnergy(const ParticleSystem&,
                                        const Eigen::Matrix3Xd& x) const override;
  bool addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    double t, ForceJacobian& jacobian) const override;
  bool hasJacobians() const override { return true; }
  std::string name() const override { return "ConstantAcceleration"; }
};
using Weight = ConstantAcceleration;

// f = -k v (air drag), k >= 0. dF/dv = -k I.
class Viscosity : public Force {
 public:
  explicit Viscosity(double k);
  double k;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  bool addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    double t, ForceJacobian& jacobian) const override;
  bool hasJacobians() const override { return true; }
  std::string name() const override { return "Viscosity"; }
};

// On particle 2 from 1: f = -G m1 m2 / r^2 * (x2 - x1)/r, every pair (C(n,2) evaluations).
// `softening` eps replaces r^2 by r^2 + eps^2 (0 = the thesis's law; coincident particles
// then give a non-finite state, which Simulation reports). Potential -G m1 m2 / r.
// dF_j/dx_j = c (I / r^3 - 3 d d^T / r^5), d = x2 - x1, c = -G m1 m2: exact, indefinite.
class PairwiseGravitation : public Force {
 public:
  explicit PairwiseGravitation(double G = 1.0, double softening = 0.0);
  double G, softening;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::optional<double> potentialEnergy(const ParticleSystem&,
                                        const Eigen::Matrix3Xd& x) const override;
  bool addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    double t, ForceJacobian& jacobian) const override;
  bool hasJacobians() const override { return true; }
  std::string name() const override { return "PairwiseGravitation"; }
};

// On particle 2 from 1: f = C q1 q2 / r^2 * (x2 - x1)/r (like charges repel); the demo
// uses C = 200, q = 1. Softening as above. Potential C q1 q2 / r. Jacobian as gravitation's
// with c = C q1 q2.
class PairwiseCoulomb : public Force {
 public:
  explicit PairwiseCoulomb(double C = 200.0, double softening = 0.0);
  double C, softening;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::optional<double> potentialEnergy(const ParticleSystem&,
                                        const Eigen::Matrix3Xd& x) const override;
  bool addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    double t, ForceJacobian& jacobian) const override;
  bool hasJacobians() const override { return true; }
  std::string name() const override { return "PairwiseCoulomb"; }
};

// Damped springs: on particle j, f = -[ks(|l| - r) + kd (vj - vi).l/|l|] l/|l|, l = xj - xi;
// particle i gets -f. A spring of zero current length adds nothing (no direction).
// Potential sum ks/2 (|l| - r)^2. Jacobians (Baraff & Witkin 1998, with u = l/|l|):
// dF_j/dx_j = -ks [u u^T + (1 - r/|l|)(I - u u^T)] - kd/|l| [u w^T + (w.u)(I - u u^T)],
// w = (I - u u^T)(v_j - v_i), and dF_j/dv_j = -kd u u^T. ForceJacobian's symmetric-
// definite form drops the damping's position term and clamps 1 - r/|l| at 0 (compressed).
class SpringForce : public Force {
 public:
  explicit SpringForce(SpringList springs);
  SpringList springs;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::optional<double> potentialEnergy(const ParticleSystem&,
                                        const Eigen::Matrix3Xd& x) const override;
  void validate(const ParticleSystem& system) const override;
  bool addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    double t, ForceJacobian& jacobian) const override;
  bool hasJacobians() const override { return true; }
  std::string name() const override { return "SpringForce"; }
};

// A voxel field: each particle gets the FORCE vector stored in the cell it is in (the
// thesis's convention, independent of mass), nothing outside the grid. Piecewise constant,
// so its Jacobians are zero (the jump at a cell face is not linearised).
class VoxelFieldForce : public Force {
 public:
  explicit VoxelFieldForce(VectorField field);
  VectorField field;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  bool addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    double t, ForceJacobian& jacobian) const override;
  bool hasJacobians() const override { return true; }
  std::string name() const override { return "VoxelFieldForce"; }
};

// A behaviour function C(x_1, ..., x_m) of dimension d over m particles (SPEC 2.4): it is
// zero at the configuration the scene wants. Implementations give C and its Jacobian.
class BehaviourFunction {
 public:
  virtual ~BehaviourFunction() = default;
  virtual int dimension() const = 0;  // d
  virtual int arity() const = 0;      // m
  // xs: 3 x m positions of the involved particles. Writes c (d) and jacobian (d x 3m,
  // column block 3a..3a+2 = dC/dx_a); both arrive sized.
  virtual void evaluate(const Eigen::Matrix3Xd& xs, Eigen::VectorXd& c,
                        Eigen::MatrixXd& jacobian) const = 0;
  virtual std::string name() const = 0;
};

// C = x1 - x2 (d = 3): a damped spring of rest length zero.
class ZeroLengthSpringBehaviour : public BehaviourFunction {
 public:
  int dimension() const override { return 3; }
  int arity() const override { return 2; }
  void evaluate(const Eigen::Matrix3Xd& xs, Eigen::VectorXd& c,
                Eigen::MatrixXd& jacobian) const override;
  std::string name() const override { return "ZeroLengthSpring"; }
};

// C = |x1 - x2| - r (d = 1): the damped spring of SPEC 2.3 written as a behaviour.
class DistanceConstraintBehaviour : public BehaviourFunction {
 public:
  explicit DistanceConstraintBehaviour(double restLength);
  double restLength;
  int dimension() const override { return 1; }
  int arity() const override { return 2; }
  void evaluate(const Eigen::Matrix3Xd& xs, Eigen::VectorXd& c,
                Eigen::MatrixXd& jacobian) const override;
  std::string name() const override { return "DistanceConstraint"; }
};

// f_a = -(ks C + kd dC/dt)^T dC/dx_a for each involved particle a, with dC/dt = J v.
// Energy ks/2 C.C. `particles` lists the m particles in the function's argument order.
// No analytic Jacobian (a behaviour function gives only its first derivative): the implicit
// step differentiates it numerically.
class BehaviourForce : public Force {
 public:
  BehaviourForce(std::shared_ptr<const BehaviourFunction> function, std::vector<int> particles,
                 double ks, double kd);
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::optional<double> potentialEnergy(const ParticleSystem&,
                                        const Eigen::Matrix3Xd& x) const override;
  void validate(const ParticleSystem& system) const override;
  std::string name() const override { return "BehaviourForce(" + function_->name() + ")"; }

  double ks, kd;

 private:
  void gather(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& out) const;

  std::shared_ptr<const BehaviourFunction> function_;
  std::vector<int> particles_;
  // Scratch reused across calls (no allocation per step); makes accumulate non-reentrant.
  mutable Eigen::Matrix3Xd xs_, vs_;
  mutable Eigen::VectorXd c_, cdot_;
  mutable Eigen::MatrixXd jacobian_;
};

}  // namespace opensim::sim
