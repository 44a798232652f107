#include "sim/implicit_euler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sim/integrator.h"

namespace opensim::sim {
namespace {

std::string refusal(const Force& force, int particles, int limit) {
  std::ostringstream msg;
  msg << "implicit-euler: force '" << force.name()
      << "' gives no analytic Jacobian (Force::addJacobians), and differentiating it "
         "numerically in a system of "
      << particles << " particles (limit " << limit << ") would cost " << 6 * particles
      << " evaluations of it per step; implement addJacobians for it, or use an explicit "
         "integrator (dopri5, rk4)";
  return msg.str();
}

}  // namespace

std::optional<std::string> ImplicitEuler::unsupportedReason(const ForceSet& forces, int particles,
                                                            const ImplicitEulerOptions& options) {
  if (particles <= options.finiteDifferenceLimit) return std::nullopt;
  for (int k = 0; k < forces.size(); ++k)
    if (!forces[k].hasJacobians())
      return refusal(forces[k], particles, options.finiteDifferenceLimit);
  return std::nullopt;
}

// Forward differences of one force: column c of dF/dx is (F(x + d e_c) - F(x)) / d, over the
// free particles' coordinates only (the blocked ones' columns are removed anyway).
void ImplicitEuler::finiteDifferences(const Force& force, const ParticleSystem& system, double t) {
  const Eigen::Matrix3Xd& x = system.positions();
  const Eigen::Matrix3Xd& v = system.velocities();
  const Eigen::Index n = x.cols();
  f0_.setZero(3, n);
  force.accumulate(system, x, v, t, f0_);
  const double root = std::sqrt(std::numeric_limits<double>::epsilon());
  Eigen::MatrixXd columns(3 * n, 3);  // dF/d(coordinate a of particle j), a = 0..2
  for (int moveVelocity = 0; moveVelocity < 2; ++moveVelocity) {
    perturbed_ = moveVelocity ? v : x;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (free_[size_t(j)] < 0) continue;
      for (int a = 0; a < 3; ++a) {
        const double original = perturbed_(a, j);
        const double d = root * std::max(1.0, std::abs(original));
        perturbed_(a, j) = original + d;
        fd_.setZero(3, n);
        if (moveVelocity)
          force.accumulate(system, x, perturbed_, t, fd_);
        else
          force.accumulate(system, perturbed_, v, t, fd_);
        perturbed_(a, j) = original;
        columns.col(a) = (fd_.reshaped() - f0_.reshaped()) / d;
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Matrix3d block = columns.block<3, 3>(3 * i, 0);
        if (block.isZero(0.0)) continue;
        if (moveVelocity)
          jacobian_.addVelocity(int(i), int(j), block);
        else
          jacobian_.addPosition(int(i), int(j), block);
      }
    }
  }
}

void ImplicitEuler::step(ParticleSystem& system, const ForceSet& forces, double h,
                         SolverStats& stats) {
  checkStep(h, "ImplicitEuler::step");
  const int n = system.size();
  int unknowns = 0;
  free_.resize(size_t(n));
  for (int i = 0; i < n; ++i) free_[size_t(i)] = system.isBlocked(i) ? -1 : unknowns++;
  if (unknowns == 0) return;  // nothing can move
  const double t = system.time();

  jacobian_.clear();
  for (int k = 0; k < forces.size(); ++k) {
    const Force& force = forces[k];
    if (force.addJacobians(system, system.positions(), system.velocities(), t, jacobian_)) continue;
    if (n > options.finiteDifferenceLimit)
      throw std::invalid_argument(refusal(force, n, options.finiteDifferenceLimit));
    finiteDifferences(force, system, t);
    stats.evaluations += 1 + 6 * unknowns;  // as many evaluations of that force
  }
  ++stats.jacobians;
  forces.evaluate(system, system.positions(), system.velocities(), t, f0_);
  ++stats.evaluations;
  solve(system, unknowns, h, stats);

  // v1 = v0 + dv on the free particles; x1 = x0 + h v1 (blocked ones have v = 0).
  Eigen::Matrix3Xd& v = system.velocities();
  for (int i = 0; i < n; ++i)
    if (free_[size_t(i)] >= 0) v.col(i) += dv_.segment<3>(3 * free_[size_t(i)]);
  system.positions() += h * v;
  ++stats.accepted;
}

// Calls visit(bi, bj, scale, block) for every 3x3 block of A = M - h dF/dv - h^2 dF/dx
// between free particles (bi, bj: their unknown blocks), always in the same order: the
// masses, then the Jacobian's blocks and pairs as the forces added them.
template <class Visit>
void ImplicitEuler::forEachBlock(const ParticleSystem& system, double h, Visit&& visit) const {
  static const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < free_.size(); ++i)
    if (free_[i] >= 0) visit(free_[i], free_[i], system.mass(int(i)), identity);
  const auto blocks = [&](const std::vector<JacobianBlock>& list, double scale) {
    for (const JacobianBlock& e : list) {
      const int fi = free_[size_t(e.i)], fj = free_[size_t(e.j)];
      if (fi >= 0 && fj >= 0) visit(fi, fj, scale, e.value);
    }
  };
  const auto pairs = [&](const std::vector<JacobianBlock>& list, double scale) {
    for (const JacobianBlock& e : list) {
      const int fi = free_[size_t(e.i)], fj = free_[size_t(e.j)];
      if (fj >= 0) visit(fj, fj, scale, e.value);
      if (fi >= 0) visit(fi, fi, scale, e.value);
      if (fi >= 0 && fj >= 0) {
        visit(fi, fj, -scale, e.value);
        visit(fj, fi, -scale, e.value);
      }
    }
  };
  blocks(jacobian_.position(), -h * h);
  blocks(jacobian_.velocity(), -h);
  pairs(jacobian_.positionPairs(), -h * h);
  pairs(jacobian_.velocityPairs(), -h);
}

// A_ for the step. The sparsity pattern is kept while the blocks arrive in the same places
// in the same order (the same springs, step after step): their values are then summed into
// their slots directly, skipping the triplet sort of setFromTriplets.
void ImplicitEuler::assemble(const ParticleSystem& system, int unknowns, double h) {
  const Eigen::Index size = 3 * Eigen::Index(unknowns);
  // The pattern's signature: every visited (bi, bj) in order.
  signature_.clear();
  forEachBlock(system, h, [&](int bi, int bj, double, const Eigen::Matrix3d&) {
    signature_.push_back(std::int64_t(bj) * unknowns + bi);
  });
  if (A_.rows() != size || signature_ != keys_) {
    triplets_.clear();
    forEachBlock(system, h, [&](int bi, int bj, double scale, const Eigen::Matrix3d& m) {
      for (int a = 0; a < 3; ++a)
        for (int r = 0; r < 3; ++r) triplets_.emplace_back(3 * bi + r, 3 * bj + a, scale * m(r, a));
    });
    A_.resize(size, size);
    A_.setFromTriplets(triplets_.begin(), triplets_.end());
    A_.makeCompressed();
    keys_ = signature_;
    slots_.clear();
    const int* outer = A_.outerIndexPtr();
    const int* inner = A_.innerIndexPtr();
    forEachBlock(system, h, [&](int bi, int bj, double, const Eigen::Matrix3d&) {
      for (int a = 0; a < 3; ++a) {
        const int c = 3 * bj + a;
        slots_.push_back(
            int(std::lower_bound(inner + outer[c], inner + outer[c + 1], 3 * bi) - inner));
      }
    });
    return;
  }
  double* values = A_.valuePtr();
  std::fill(values, values + A_.nonZeros(), 0.0);
  size_t slot = 0;
  forEachBlock(system, h, [&](int, int, double scale, const Eigen::Matrix3d& m) {
    for (int a = 0; a < 3; ++a) {
      double* column = values + slots_[slot++];  // rows 3 bi .. 3 bi + 2 are adjacent
      for (int r = 0; r < 3; ++r) column[r] += scale * m(r, a);
    }
  });
}

// Assembles (M - h dF/dv - h^2 dF/dx) dv = h (f0 + h dF/dx v0) over the free particles and
// solves it into dv_.
void ImplicitEuler::solve(const ParticleSystem& system, int unknowns, double h,
                          SolverStats& stats) {
  const double t = system.time();
  const Eigen::Index size = 3 * Eigen::Index(unknowns);
  b_.resize(size);
  guess_.resize(size);
  const Eigen::Matrix3Xd& v0 = system.velocities();
  for (size_t i = 0; i < free_.size(); ++i) {
    const int fi = free_[i];
    if (fi < 0) continue;
    b_.segment<3>(3 * fi) = h * f0_.col(Eigen::Index(i));
    guess_.segment<3>(3 * fi) = (h / system.mass(int(i))) * f0_.col(Eigen::Index(i));
  }
  // + h^2 dF/dx v0 (a blocked particle's v0 is 0, so its columns add nothing)
  const double h2 = h * h;
  for (const JacobianBlock& e : jacobian_.position()) {
    const int fi = free_[size_t(e.i)];
    if (fi >= 0) b_.segment<3>(3 * fi) += h2 * (e.value * v0.col(e.j));
  }
  for (const JacobianBlock& e : jacobian_.positionPairs()) {
    const Eigen::Vector3d d = h2 * (e.value * (v0.col(e.j) - v0.col(e.i)));
    if (const int fj = free_[size_t(e.j)]; fj >= 0) b_.segment<3>(3 * fj) += d;
    if (const int fi = free_[size_t(e.i)]; fi >= 0) b_.segment<3>(3 * fi) -= d;
  }
  assemble(system, unknowns, h);

  cg_.setTolerance(options.relativeResidual);
  if (options.maxIterations > 0) cg_.setMaxIterations(options.maxIterations);
  cg_.compute(A_);
  dv_ = cg_.solveWithGuess(b_, guess_);
  stats.linearIterations += cg_.iterations();
  if (cg_.info() == Eigen::Success && dv_.allFinite()) return;

  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>> bicg;
  bicg.setTolerance(options.relativeResidual);
  if (options.maxIterations > 0) bicg.setMaxIterations(options.maxIterations);
  bicg.compute(A_);
  dv_ = bicg.solveWithGuess(b_, guess_);
  stats.linearIterations += bicg.iterations();
  if (bicg.info() == Eigen::Success && dv_.allFinite()) return;
  std::ostringstream msg;
  msg << "implicit-euler: the linear system of the step from t = " << t << " (h = " << h << ", "
      << size << " unknowns) did not converge: conjugate gradient stopped after "
      << cg_.iterations() << " iterations at relative residual " << cg_.error()
      << ", BiCGSTAB after " << bicg.iterations() << " at " << bicg.error()
      << "; try a smaller step";
  throw std::runtime_error(msg.str());
}

}  // namespace opensim::sim
