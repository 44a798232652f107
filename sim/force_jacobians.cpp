// Analytic Jacobians of the built-in forces (sim/forces.h), for the implicit Euler step.
#include <algorithm>
#include <cmath>

#include "sim/force_jacobian.h"
#include "sim/forces.h"

namespace opensim::sim {
namespace {

// d/dd of c d / (|d|^2 + eps^2)^(3/2): c (I / s^(3/2) - 3 d d^T / s^(5/2)), s = |d|^2 + eps^2.
template <class Coupling>
void addInverseSquareJacobians(const Eigen::Matrix3Xd& x, double softening2, Coupling coupling,
                               ForceJacobian& jacobian) {
  for (int i = 0; i < x.cols(); ++i) {
    for (int j = i + 1; j < x.cols(); ++j) {
      const Eigen::Vector3d d = x.col(j) - x.col(i);
      const double s = d.squaredNorm() + softening2;
      const double inv3 = 1.0 / (s * std::sqrt(s));
      const Eigen::Matrix3d K =
          coupling(i, j) * inv3 * (Eigen::Matrix3d::Identity() - (3.0 / s) * d * d.transpose());
      jacobian.addPairPosition(i, j, K);
    }
  }
}

}  // namespace

bool ConstantAcceleration::addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd&,
                                        const Eigen::Matrix3Xd&, double, ForceJacobian&) const {
  return true;  // m g depends on neither x nor v
}

bool Viscosity::addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x,
                             const Eigen::Matrix3Xd&, double, ForceJacobian& jacobian) const {
  if (k == 0.0) return true;
  const Eigen::Matrix3d block = -k * Eigen::Matrix3d::Identity();
  for (int i = 0; i < x.cols(); ++i) jacobian.addVelocity(i, i, block);
  return true;
}

bool PairwiseGravitation::addJacobians(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                       const Eigen::Matrix3Xd&, double,
                                       ForceJacobian& jacobian) const {
  const double* m = system.masses().data();
  const double G_ = G;
  addInverseSquareJacobians(
      x, softening * softening, [m, G_](int i, int j) { return -G_ * m[i] * m[j]; }, jacobian);
  return true;
}

bool PairwiseCoulomb::addJacobians(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                   const Eigen::Matrix3Xd&, double, ForceJacobian& jacobian) const {
  const double* q = system.charges().data();
  const double C_ = C;
  addInverseSquareJacobians(
      x, softening * softening, [q, C_](int i, int j) { return C_ * q[i] * q[j]; }, jacobian);
  return true;
}

bool SpringForce::addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd& x,
                               const Eigen::Matrix3Xd& v, double, ForceJacobian& jacobian) const {
  const bool definite = jacobian.symmetricDefinite();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (const Spring& s : springs.springs()) {
    const Eigen::Vector3d l = x.col(s.j) - x.col(s.i);
    const double length = l.norm();
    if (length == 0.0) continue;  // accumulate adds nothing there either
    const Eigen::Vector3d u = l / length;
    const Eigen::Matrix3d uu = u * u.transpose();
    const Eigen::Matrix3d across = I - uu;
    // Stretching along u; across it, the rotation of a tensioned spring (geometric
    // stiffness), negative, i.e. destabilising, when the spring is compressed.
    double geometric = 1.0 - s.rest / length;
    if (definite) geometric = std::max(geometric, 0.0);
    Eigen::Matrix3d K = -s.ks * (uu + geometric * across);
    if (s.kd != 0.0) {
      if (!definite) {
        const Eigen::Vector3d dv = v.col(s.j) - v.col(s.i);
        const Eigen::Vector3d w = across * dv;
        K -= (s.kd / length) * (u * w.transpose() + dv.dot(u) * across);
      }
      jacobian.addPairVelocity(s.i, s.j, -s.kd * uu);
    }
    jacobian.addPairPosition(s.i, s.j, K);
  }
  return true;
}

bool VoxelFieldForce::addJacobians(const ParticleSystem&, const Eigen::Matrix3Xd&,
                                   const Eigen::Matrix3Xd&, double, ForceJacobian&) const {
  return true;  // constant inside each cell
}

}  // namespace opensim::sim
