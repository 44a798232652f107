// Linearly implicit (backward) Euler for particle systems (Baraff & Witkin, "Large steps in
// cloth simulation", SIGGRAPH 1998). Backward Euler, v1 = v0 + h M^-1 F(x1, v1) and
// x1 = x0 + h v1, with F linearised once about the state at the start of the step:
//   (M - h dF/dv - h^2 dF/dx) dv = h (f0 + h dF/dx v0),   v1 = v0 + dv,   x1 = x0 + h v1.
// One force evaluation and one Jacobian per step; the sparse system is solved by Eigen's
// conjugate gradient (diagonal preconditioner), warm-started from the explicit h f0 / m.
// First order, and stable at steps where explicit methods blow up on stiff springs (it
// damps the fast modes instead). Blocked particles are filtered out: their rows and columns
// are removed, so their dv is exactly 0.
//
// Forces without analytic Jacobians (Force::hasJacobians() false) are differentiated by
// forward differences, 6 evaluations of that force per free particle, in systems of at most
// ImplicitEulerOptions::finiteDifferenceLimit particles; larger systems are refused.
#pragma once

#include <Eigen/Core>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/dormand_prince.h"
#include "sim/force.h"
#include "sim/force_jacobian.h"
#include "sim/particle_system.h"

namespace opensim::sim {

struct ImplicitEulerOptions {
  double relativeResidual = 1e-10;  // CG stops when |r| <= this |b|
  int maxIterations = 0;            // 0: Eigen's default, twice the unknowns
  int finiteDifferenceLimit = 64;   // particles; above it, forces without Jacobians are refused
};

class ImplicitEuler {
 public:
  ImplicitEulerOptions options;

  // One step of h from system.time(), which it leaves unchanged (as Solver::step). Throws
  // std::invalid_argument naming a force it cannot linearise (see above), std::runtime_error
  // when neither conjugate gradient nor, as a fallback for indefinite or unsymmetric
  // matrices (inverse-square pair forces at large steps), BiCGSTAB converges.
  void step(ParticleSystem& system, const ForceSet& forces, double h, SolverStats& stats);

  // Why step() would refuse `forces` in a system of `particles` particles, naming the
  // force; nullopt when it can linearise them all.
  static std::optional<std::string> unsupportedReason(const ForceSet& forces, int particles,
                                                      const ImplicitEulerOptions& options = {});

 private:
  void finiteDifferences(const Force& force, const ParticleSystem& system, double t);
  void solve(const ParticleSystem& system, int unknowns, double h, SolverStats& stats);
  template <class Visit>
  void forEachBlock(const ParticleSystem& system, double h, Visit&& visit) const;
  void assemble(const ParticleSystem& system, int unknowns, double h);

  ForceJacobian jacobian_;
  std::vector<int> free_;  // particle -> unknown block, -1 if blocked
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::SparseMatrix<double> A_;
  std::vector<std::int64_t> keys_;       // (column, row) of each block when A_'s pattern was made
  std::vector<std::int64_t> signature_;  // the same for this step
  std::vector<int> slots_;               // where each block's columns start in A_'s values
  Eigen::VectorXd b_, guess_, dv_;
  Eigen::Matrix3Xd f0_, fd_, perturbed_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg_;
};

}  // namespace opensim::sim
