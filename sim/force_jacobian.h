// The force Jacobians dF/dx and dF/dv of a whole particle system, which the linearly implicit
// Euler step (sim/implicit_euler.h) needs. Kept as sparse 3x3 blocks: block (i, j) of dF/dx is
// dF_i/dx_j, the change of particle i's force when particle j moves.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace opensim::sim {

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
  }
  // dF_i/dx_j += block, dF_i/dv_j += block.
  void addPosition(int i, int j, const Eigen::Matrix3d& block) { add(position_, i, j, block); }
  void addVelocity(int i, int j, const Eigen::Matrix3d& block) { add(velocity_, i, j, block); }
  // The blocks of a pair force F_j = -F_i that depends on x_j - x_i (v_j - v_i): K =
  // dF_j/dx_j goes to (j, j) and (i, i), -K to (i, j) and (j, i).
  void addPairPosition(int i, int j, const Eigen::Matrix3d& K) { addPair(position_, i, j, K); }
  void addPairVelocity(int i, int j, const Eigen::Matrix3d& K) { addPair(velocity_, i, j, K); }
  // One scalar entry, row r and column c of the 3n x 3n matrix (finite differences).
  void addPositionEntry(int r, int c, double value) { position_.emplace_back(r, c, value); }
  void addVelocityEntry(int r, int c, double value) { velocity_.emplace_back(r, c, value); }

  // Entries of the 3n x 3n matrices (coordinate 3 i + a of particle i); duplicates add up.
  const std::vector<Eigen::Triplet<double>>& position() const { return position_; }
  const std::vector<Eigen::Triplet<double>>& velocity() const { return velocity_; }

  // Dense forms for n particles (tests and small systems).
  Eigen::MatrixXd densePosition(int n) const { return dense(position_, n); }
  Eigen::MatrixXd denseVelocity(int n) const { return dense(velocity_, n); }

 private:
  using Triplets = std::vector<Eigen::Triplet<double>>;
  static void add(Triplets& t, int i, int j, const Eigen::Matrix3d& block) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        if (block(r, c) != 0.0) t.emplace_back(3 * i + r, 3 * j + c, block(r, c));
  }
  static void addPair(Triplets& t, int i, int j, const Eigen::Matrix3d& K) {
    add(t, j, j, K);
    add(t, i, i, K);
    add(t, i, j, -K);
    add(t, j, i, -K);
  }
  static Eigen::MatrixXd dense(const Triplets& t, int n) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (const auto& e : t) m(e.row(), e.col()) += e.value();
    return m;
  }

  bool symmetricDefinite_;
  Triplets position_, velocity_;
};

}  // namespace opensim::sim
