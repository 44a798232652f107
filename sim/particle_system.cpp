#include "sim/particle_system.h"

#include <cmath>
#include <sstream>
#include <string>

namespace opensim::sim {
namespace {

void checkMass(double mass, const char* where) {
  if (!(std::isfinite(mass) && mass > 0.0)) {
    std::ostringstream msg;
    msg << where << ": mass must be finite and > 0, got " << mass;
    throw std::invalid_argument(msg.str());
  }
}

void checkFinite(const Eigen::Vector3d& value, const char* what, const char* where) {
  if (!value.allFinite()) {
    std::ostringstream msg;
    msg << where << ": " << what << " must be finite, got (" << value.transpose() << ")";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

int ParticleSystem::add(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                        double mass, double charge) {
  checkMass(mass, "ParticleSystem::add");
  checkFinite(position, "position", "ParticleSystem::add");
  checkFinite(velocity, "velocity", "ParticleSystem::add");
  const int i = size();
  // conservativeResize reallocs; large blocks are remapped by the C library, not copied.
  x_.conservativeResize(Eigen::NoChange, i + 1);
  v_.conservativeResize(Eigen::NoChange, i + 1);
  mass_.conservativeResize(i + 1);
  inverseMass_.conservativeResize(i + 1);
  charge_.conservativeResize(i + 1);
  lifetime_.conservativeResize(i + 1);
  x_.col(i) = position;
  v_.col(i) = velocity;
  mass_[i] = mass;
  inverseMass_[i] = 1.0 / mass;
  charge_[i] = charge;
  lifetime_[i] = 0.0;
  blocked_.push_back(0);
  return i;
}

int ParticleSystem::addMany(const Eigen::Matrix3Xd& positions, double mass) {
  checkMass(mass, "ParticleSystem::addMany");
  if (!positions.allFinite())
    throw std::invalid_argument("ParticleSystem::addMany: positions must be finite");
  const int first = size();
  const int n = first + static_cast<int>(positions.cols());
  x_.conservativeResize(Eigen::NoChange, n);
  v_.conservativeResize(Eigen::NoChange, n);
  mass_.conservativeResize(n);
  inverseMass_.conservativeResize(n);
  charge_.conservativeResize(n);
  lifetime_.conservativeResize(n);
  const Eigen::Index count = positions.cols();
  x_.rightCols(count) = positions;
  v_.rightCols(count).setZero();
  mass_.tail(count).setConstant(mass);
  inverseMass_.tail(count).setConstant(1.0 / mass);
  charge_.tail(count).setZero();
  lifetime_.tail(count).setZero();
  blocked_.resize(static_cast<size_t>(n), 0);
  return first;
}

void ParticleSystem::block(int i) {
  blocked_[checked(i)] = 1;
  inverseMass_[i] = 0.0;
  v_.col(i).setZero();
}

void ParticleSystem::unblock(int i) {
  blocked_[checked(i)] = 0;
  inverseMass_[i] = 1.0 / mass_[i];
}

void ParticleSystem::setPosition(int i, const Eigen::Vector3d& x) {
  checkFinite(x, "position", "ParticleSystem::setPosition");
  x_.col(checked(i)) = x;
}

void ParticleSystem::setVelocity(int i, const Eigen::Vector3d& v) {
  checkFinite(v, "velocity", "ParticleSystem::setVelocity");
  if (blocked_[checked(i)] && !v.isZero(0.0)) {
    throw std::invalid_argument("ParticleSystem::setVelocity: particle " + std::to_string(i) +
                                " is blocked; unblock it before giving it a velocity");
  }
  v_.col(i) = v;
}

void ParticleSystem::setMass(int i, double mass) {
  checkMass(mass, "ParticleSystem::setMass");
  mass_[checked(i)] = mass;
  inverseMass_[i] = blocked_[i] ? 0.0 : 1.0 / mass;
}

void ParticleSystem::setCharge(int i, double charge) {
  if (!std::isfinite(charge))
    throw std::invalid_argument("ParticleSystem::setCharge: charge must be finite");
  charge_[checked(i)] = charge;
}

int ParticleSystem::checked(int i) const {
  if (i < 0 || i >= size()) {
    throw std::out_of_range("ParticleSystem: particle index " + std::to_string(i) +
                            " is out of range (the system has " + std::to_string(size()) +
                            " particles)");
  }
  return i;
}

}  // namespace opensim::sim
