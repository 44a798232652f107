// Behaviour-function forces (thesis 3.5, SPEC 2.4).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/forces.h"

namespace opensim::sim {

void ZeroLengthSpringBehaviour::evaluate(const Eigen::Matrix3Xd& xs, Eigen::VectorXd& c,
                                         Eigen::MatrixXd& jacobian) const {
  c = xs.col(0) - xs.col(1);
  jacobian.setZero();
  jacobian.block<3, 3>(0, 0).setIdentity();
  jacobian.block<3, 3>(0, 3) = -Eigen::Matrix3d::Identity();
}

DistanceConstraintBehaviour::DistanceConstraintBehaviour(double rest) : restLength(rest) {
  if (!(std::isfinite(rest) && rest >= 0.0)) {
    std::ostringstream msg;
    msg << "DistanceConstraintBehaviour: rest length must be finite and >= 0, got " << rest;
    throw std::invalid_argument(msg.str());
  }
}

void DistanceConstraintBehaviour::evaluate(const Eigen::Matrix3Xd& xs, Eigen::VectorXd& c,
                                           Eigen::MatrixXd& jacobian) const {
  const Eigen::Vector3d l = xs.col(0) - xs.col(1);
  const double length = l.norm();
  c[0] = length - restLength;
  // dC/dx1 = l/|l|, dC/dx2 = -l/|l|; undefined at |l| = 0, where no force is applied.
  const Eigen::Vector3d u = length > 0.0 ? Eigen::Vector3d(l / length) : Eigen::Vector3d::Zero();
  jacobian.block<1, 3>(0, 0) = u.transpose();
  jacobian.block<1, 3>(0, 3) = -u.transpose();
}

BehaviourForce::BehaviourForce(std::shared_ptr<const BehaviourFunction> function,
                               std::vector<int> particles, double stiffness, double damping)
    : ks(stiffness), kd(damping), function_(std::move(function)), particles_(std::move(particles)) {
  if (!function_) throw std::invalid_argument("BehaviourForce: null behaviour function");
  if (static_cast<int>(particles_.size()) != function_->arity()) {
    std::ostringstream msg;
    msg << "BehaviourForce: " << function_->name() << " takes " << function_->arity()
        << " particles, got " << particles_.size();
    throw std::invalid_argument(msg.str());
  }
  for (size_t a = 0; a < particles_.size(); ++a) {
    if (particles_[a] < 0)
      throw std::invalid_argument("BehaviourForce: particle indices must be >= 0");
    for (size_t b = 0; b < a; ++b)
      if (particles_[a] == particles_[b])
        throw std::invalid_argument("BehaviourForce: particle " + std::to_string(particles_[a]) +
                                    " is listed twice");
  }
  if (!(std::isfinite(ks) && ks >= 0.0 && std::isfinite(kd) && kd >= 0.0))
    throw std::invalid_argument("BehaviourForce: ks and kd must be finite and >= 0");
  const int m = function_->arity(), d = function_->dimension();
  xs_.resize(3, m);
  vs_.resize(3, m);
  c_.resize(d);
  cdot_.resize(d);
  jacobian_.resize(d, 3 * m);
}

void BehaviourForce::gather(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& out) const {
  for (size_t a = 0; a < particles_.size(); ++a)
    out.col(static_cast<Eigen::Index>(a)) = x.col(particles_[a]);
}

void BehaviourForce::accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x,
                                const Eigen::Matrix3Xd& v, double, Eigen::Matrix3Xd& f) const {
  gather(x, xs_);
  gather(v, vs_);
  function_->evaluate(xs_, c_, jacobian_);
  // dC/dt = J * (v_1; ...; v_m); the stacked velocities are vs_'s column-major storage.
  cdot_.noalias() = jacobian_ * Eigen::Map<const Eigen::VectorXd>(vs_.data(), vs_.size());
  // The weight ks C + kd dC/dt, in place (coefficient-wise, so no aliasing problem).
  cdot_ = ks * c_ + kd * cdot_;
  for (size_t a = 0; a < particles_.size(); ++a) {
    const auto block = jacobian_.middleCols<3>(3 * static_cast<Eigen::Index>(a));
    f.col(particles_[a]).noalias() -= block.transpose() * cdot_;
  }
}

std::optional<double> BehaviourForce::potentialEnergy(const ParticleSystem&,
                                                      const Eigen::Matrix3Xd& x) const {
  gather(x, xs_);
  function_->evaluate(xs_, c_, jacobian_);
  return 0.5 * ks * c_.squaredNorm();
}

void BehaviourForce::validate(const ParticleSystem& system) const {
  for (int p : particles_) {
    if (p >= system.size()) {
      std::ostringstream msg;
      msg << "BehaviourForce(" << function_->name() << "): particle " << p
          << " does not exist (the system has " << system.size() << " particles)";
      throw std::invalid_argument(msg.str());
    }
  }
}

}  // namespace opensim::sim
