#include "sim/implicit_euler.h"

#include <cmath>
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
  for (int moveVelocity = 0; moveVelocity < 2; ++moveVelocity) {
    perturbed_ = moveVelocity ? v : x;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (free_[j] < 0) continue;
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
        const int column = int(3 * j + a);
        for (Eigen::Index r = 0; r < 3 * n; ++r) {
          const double value = (fd_.data()[r] - f0_.data()[r]) / d;
          if (value == 0.0) continue;
          if (moveVelocity)
            jacobian_.addVelocityEntry(int(r), column, value);
          else
            jacobian_.addPositionEntry(int(r), column, value);
        }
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

// Assembles (M - h dF/dv - h^2 dF/dx) dv = h (f0 + h dF/dx v0) over the free particles and
// solves it into dv_.
void ImplicitEuler::solve(const ParticleSystem& system, int unknowns, double h,
                          SolverStats& stats) {
  const double t = system.time();
  const Eigen::VectorXd& masses = system.masses();
  const Eigen::Index size = 3 * Eigen::Index(unknowns);
  // Row or column of the filtered system for coordinate r of the 3n ones, -1 if blocked.
  const auto row = [&](int r) {
    const int block = free_[size_t(r / 3)];
    return block < 0 ? -1 : 3 * block + r % 3;
  };
  b_.resize(size);
  guess_.resize(size);
  entries_.clear();
  const Eigen::Matrix3Xd& v0 = system.velocities();
  for (size_t i = 0; i < free_.size(); ++i) {
    if (free_[i] < 0) continue;
    const Eigen::Index r = 3 * free_[i];
    b_.segment<3>(r) = h * f0_.col(Eigen::Index(i));
    guess_.segment<3>(r) = (h / masses[Eigen::Index(i)]) * f0_.col(Eigen::Index(i));
    for (int a = 0; a < 3; ++a)
      entries_.emplace_back(int(r) + a, int(r) + a, masses[Eigen::Index(i)]);
  }
  for (const auto& e : jacobian_.position()) {
    const int r = row(e.row()), c = row(e.col());
    if (r < 0 || c < 0) continue;
    b_[r] += h * h * e.value() * v0.data()[e.col()];
    entries_.emplace_back(r, c, -h * h * e.value());
  }
  for (const auto& e : jacobian_.velocity()) {
    const int r = row(e.row()), c = row(e.col());
    if (r >= 0 && c >= 0) entries_.emplace_back(r, c, -h * e.value());
  }
  A_.resize(size, size);
  A_.setFromTriplets(entries_.begin(), entries_.end());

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
