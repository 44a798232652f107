// A particle system stored as a structure of arrays: one column per particle, so that a
// step over the whole system is a handful of tight loops (thesis 3.2, SPEC 2.1).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace opensim::sim {

class ParticleSystem {
 public:
  ParticleSystem() = default;

  // Appends a particle and returns its index. Throws std::invalid_argument for a mass that
  // is not finite and > 0, or a non-finite position or velocity.
  int add(const Eigen::Vector3d& position,
          const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(), double mass = 1.0,
          double charge = 0.0);
  // Appends one particle per column of `positions`, at rest, all of mass `mass`; returns the
  // index of the first. One resize for the lot (mesh-built systems have many particles).
  int addMany(const Eigen::Matrix3Xd& positions, double mass = 1.0);
  int size() const { return static_cast<int>(x_.cols()); }
  bool empty() const { return size() == 0; }

  // A blocked (pinned) particle never moves under any integrator: its inverse mass and
  // velocity are zero and colliders skip it. Its mass still counts for gravitation.
  void block(int i);
  void unblock(int i);
  bool isBlocked(int i) const { return blocked_[checked(i)] != 0; }

  // Whole-system views (columns = particles).
  const Eigen::Matrix3Xd& positions() const { return x_; }
  const Eigen::Matrix3Xd& velocities() const { return v_; }
  const Eigen::VectorXd& masses() const { return mass_; }
  const Eigen::VectorXd& inverseMasses() const { return inverseMass_; }
  const Eigen::VectorXd& charges() const { return charge_; }
  const Eigen::VectorXd& lifetimes() const { return lifetime_; }
  const std::vector<std::uint8_t>& blockedFlags() const { return blocked_; }
  // Mutable views for integrators and colliders. Writing a non-zero velocity of a blocked
  // particle through these breaks the pinning; use setVelocity() in scene code.
  Eigen::Matrix3Xd& positions() { return x_; }
  Eigen::Matrix3Xd& velocities() { return v_; }
  Eigen::VectorXd& lifetimes() { return lifetime_; }  // emitters age their particles here

  // One particle.
  Eigen::Vector3d position(int i) const { return x_.col(checked(i)); }
  Eigen::Vector3d velocity(int i) const { return v_.col(checked(i)); }
  double mass(int i) const { return mass_[checked(i)]; }
  double inverseMass(int i) const { return inverseMass_[checked(i)]; }
  double charge(int i) const { return charge_[checked(i)]; }
  double lifetime(int i) const { return lifetime_[checked(i)]; }
  void setPosition(int i, const Eigen::Vector3d& x);
  // Throws std::invalid_argument for a non-zero velocity of a blocked particle.
  void setVelocity(int i, const Eigen::Vector3d& v);
  void setMass(int i, double mass);
  void setCharge(int i, double charge);
  void setLifetime(int i, double lifetime) { lifetime_[checked(i)] = lifetime; }

  // Simulated time (advanced by Simulation::step or by the caller of step()).
  double time() const { return time_; }
  void setTime(double t) { time_ = t; }

 private:
  int checked(int i) const;

  Eigen::Matrix3Xd x_, v_;
  Eigen::VectorXd mass_, inverseMass_, charge_, lifetime_;
  std::vector<std::uint8_t> blocked_;
  double time_ = 0.0;
};

}  // namespace opensim::sim
