// The force Jacobians dF/dx and dF/dv of a whole particle system, which the linearly implicit
// Euler step (sim/implicit_euler.h) needs, as a list of 3x3 blocks: block (i, j) of dF/dx is
// dF_i/dx_j, the change of particle i's force when particle j moves.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace opensim::sim {

// dF_i/dx_j (or dF_i/dv_j) += value.
struct JacobianBlock {
  int i = 0, j = 0;
  Eigen::Matrix3d value;
};

class ForceJacobian {
 public:
  // symmetricDefinite (what the implicit integrator asks for): a force may drop the terms
  // that would make -dF/dx or -dF/dv indefinite or unsymmetric (a compressed spring's
  // geometric stiffness, the position dependence of a spring's damping), so that
  // M - h dF/dv - h^2 dF/dx stays symmetric positive definite for conjugate gradients. Any
  // matrix keeps a linearly implicit Euler step first order; these keep it stable.
  // false: the exact Jacobian (tests compare it with finite differences).
  explicit ForceJacobian(bool symmetricDefinite = true) : symmetricDefinite_(symmetricDefinite) {}
  bool symmetricDefinite() const { return symmetricDefinite_; }

  void clear() {
    position_.clear();
    velocity_.clear();
    positionPairs_.clear();
    velocityPairs_.clear();
  }
  // dF_i/dx_j += block, dF_i/dv_j += block.
  void addPosition(int i, int j, const Eigen::Matrix3d& block) {
    position_.push_back({i, j, block});
  }
  void addVelocity(int i, int j, const Eigen::Matrix3d& block) {
    velocity_.push_back({i, j, block});
  }
  // The blocks of a pair force F_j = -F_i that depends on x_j - x_i (v_j - v_i): K =
  // dF_j/dx_j goes to (j, j) and (i, i), -K to (i, j) and (j, i).
  // Kept as one entry (i, j, K) rather than four blocks: a quarter of the memory traffic.
  void addPairPosition(int i, int j, const Eigen::Matrix3d& K) {
    positionPairs_.push_back({i, j, K});
  }
  void addPairVelocity(int i, int j, const Eigen::Matrix3d& K) {
    velocityPairs_.push_back({i, j, K});
  }

  // The blocks and pairs in the order they were added; several may share (i, j) and add up.
  const std::vector<JacobianBlock>& position() const { return position_; }
  const std::vector<JacobianBlock>& velocity() const { return velocity_; }
  const std::vector<JacobianBlock>& positionPairs() const { return positionPairs_; }
  const std::vector<JacobianBlock>& velocityPairs() const { return velocityPairs_; }

  // Dense 3n x 3n forms for n particles (tests and small systems).
  Eigen::MatrixXd densePosition(int n) const { return dense(position_, positionPairs_, n); }
  Eigen::MatrixXd denseVelocity(int n) const { return dense(velocity_, velocityPairs_, n); }

 private:
  using Blocks = std::vector<JacobianBlock>;
  static Eigen::MatrixXd dense(const Blocks& blocks, const Blocks& pairs, int n) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (const auto& b : blocks) m.block<3, 3>(3 * b.i, 3 * b.j) += b.value;
    for (const auto& p : pairs) {
      m.block<3, 3>(3 * p.j, 3 * p.j) += p.value;
      m.block<3, 3>(3 * p.i, 3 * p.i) += p.value;
      m.block<3, 3>(3 * p.i, 3 * p.j) -= p.value;
      m.block<3, 3>(3 * p.j, 3 * p.i) -= p.value;
    }
    return m;
  }

  bool symmetricDefinite_;
  Blocks position_, velocity_, positionPairs_, velocityPairs_;
};

}  // namespace opensim::sim
