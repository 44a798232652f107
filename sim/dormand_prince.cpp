#include "sim/dormand_prince.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "sim/integrator.h"

namespace opensim::sim {
namespace {

// The Butcher tableau (Hairer et al., Table II.5.2). Row s: a_{s+1, 1..s}.
constexpr double kC[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
constexpr double kA[7][6] = {
    {},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
// b = the last row (5th order, b_7 = 0); e = b - b_hat (the 4th-order embedded weights).
constexpr double kE[7] = {71.0 / 57600,      0.0,        -71.0 / 16695, 71.0 / 1920,
                          -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10.0;

// The few state operations the method needs, for a single array and for (x, v) pairs.
template <class M, class K>
void combineArray(M& out, const M& y, double h, const double* a, const K& k, int count) {
  out = y;
  for (int j = 0; j < count; ++j)
    if (a[j] != 0.0) out += (h * a[j]) * k(j);
}
template <class M, class K>
void weightedArray(M& out, double h, const double* a, const K& k, int count) {
  out = (h * a[0]) * k(0);
  for (int j = 1; j < count; ++j)
    if (a[j] != 0.0) out += (h * a[j]) * k(j);
}
// Sum of (v_i / sc_i)^2, sc_i = atol + rtol max(|y0_i|, |y1_i|).
template <class M>
double scaledSquares(const M& v, const M& y0, const M& y1, const Tolerances& tol) {
  return (v.array() / (tol.atol + tol.rtol * y0.array().abs().max(y1.array().abs())))
      .square()
      .sum();
}

// out = y + h sum_j a_j k_j
void combine(Eigen::VectorXd& out, const Eigen::VectorXd& y, double h, const double* a,
             const std::array<Eigen::VectorXd, 7>& k, int count) {
  combineArray(
      out, y, h, a, [&](int j) -> const Eigen::VectorXd& { return k[j]; }, count);
}
void combine(PhaseState& out, const PhaseState& y, double h, const double* a,
             const std::array<PhaseState, 7>& k, int count) {
  combineArray(
      out.x, y.x, h, a, [&](int j) -> const Eigen::Matrix3Xd& { return k[j].x; }, count);
  combineArray(
      out.v, y.v, h, a, [&](int j) -> const Eigen::Matrix3Xd& { return k[j].v; }, count);
}
// out = h sum_j a_j k_j
void weighted(Eigen::VectorXd& out, double h, const double* a,
              const std::array<Eigen::VectorXd, 7>& k, int count) {
  weightedArray(
      out, h, a, [&](int j) -> const Eigen::VectorXd& { return k[j]; }, count);
}
void weighted(PhaseState& out, double h, const double* a, const std::array<PhaseState, 7>& k,
              int count) {
  weightedArray(
      out.x, h, a, [&](int j) -> const Eigen::Matrix3Xd& { return k[j].x; }, count);
  weightedArray(
      out.v, h, a, [&](int j) -> const Eigen::Matrix3Xd& { return k[j].v; }, count);
}
// sqrt(mean((v_i / sc_i)^2))
double scaledRms(const Eigen::VectorXd& v, const Eigen::VectorXd& y0, const Eigen::VectorXd& y1,
                 const Tolerances& tol) {
  return std::sqrt(scaledSquares(v, y0, y1, tol) / double(v.size()));
}
double scaledRms(const PhaseState& v, const PhaseState& y0, const PhaseState& y1,
                 const Tolerances& tol) {
  const double sum = scaledSquares(v.x, y0.x, y1.x, tol) + scaledSquares(v.v, y0.v, y1.v, tol);
  return std::sqrt(sum / double(v.x.size() + v.v.size()));
}
void swapState(Eigen::VectorXd& a, Eigen::VectorXd& b) {
  a.swap(b);
}
void swapState(PhaseState& a, PhaseState& b) {
  a.x.swap(b.x);
  a.v.swap(b.v);
}

// The particle system's derivative: (v, F(x, v, t) / m).
struct ParticleRhs {
  const ParticleSystem& system;
  const ForceSet& forces;
  SolverStats& stats;
  void operator()(double t, const PhaseState& y, PhaseState& dy) const {
    dy.x = y.v;
    forces.evaluate(system, y.x, y.v, t, dy.v);
    dy.v.array().rowwise() *= system.inverseMasses().transpose().array();
    ++stats.evaluations;
  }
};

struct PlainRhs {
  const OdeRhs& f;
  SolverStats& stats;
  void operator()(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) const {
    dy.resize(y.size());
    f(t, y, dy);
    ++stats.evaluations;
    if (dy.size() != y.size()) {
      std::ostringstream msg;
      msg << "DormandPrince: the right-hand side resized dydt to " << dy.size()
          << " entries; the state has " << y.size();
      throw std::invalid_argument(msg.str());
    }
  }
};

// Stages 2..6 from k[0] = f(t, y), then y_new = the 5th-order solution.
template <class State, class Rhs>
void stages(const Rhs& f, double t, const State& y, double h, std::array<State, 7>& k,
            State& yNew) {
  for (int s = 1; s < 6; ++s) {
    combine(yNew, y, h, kA[s], k, s);
    f(t + kC[s] * h, yNew, k[s]);
  }
  combine(yNew, y, h, kA[6], k, 6);
}

// Hairer's starting step (Solving ODEs I, II.4): from the sizes of y, f and f's change.
template <class State, class Rhs>
double startingStep(const Rhs& f, double t, const State& y, const std::array<State, 7>& k,
                    State& y1, State& f1, double duration, const Tolerances& tol) {
  const double d0 = scaledRms(y, y, y, tol), d1 = scaledRms(k[0], y, y, tol);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min({h0, duration, tol.maxStep});
  constexpr double one = 1.0;
  combine(y1, y, h0, &one, k, 1);  // y1 = y + h0 f0
  f(t + h0, y1, f1);
  combine(y1, f1, -1.0, &one, k, 1);  // y1 = f1 - f0
  const double d2 = scaledRms(y1, y, y, tol) / h0;
  const double d = std::max(d1, d2);
  const double h1 = d <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / d, 1.0 / 5.0);
  return std::min({100.0 * h0, h1, tol.maxStep});
}

std::string describe(double t, double h, const Tolerances& tol) {
  std::ostringstream msg;
  msg << "at t = " << t << " (step " << h << ", rtol " << tol.rtol << ", atol " << tol.atol << ")";
  return msg.str();
}

// Adaptive integration over [t0, t0 + duration]; returns the step to try next.
template <class State, class Rhs>
double advanceAdaptive(const Rhs& f, double t0, State& y, double duration, double h,
                       const Tolerances& tol, SolverStats& stats, std::array<State, 7>& k,
                       State& yNew, State& err) {
  const double tEnd = t0 + duration;
  double t = t0;
  f(t, y, k[0]);
  if (!(h > 0.0)) {
    h = tol.initialStep > 0.0 ? tol.initialStep
                              : startingStep(f, t, y, k, yNew, err, duration, tol);
  }
  h = std::min(h, tol.maxStep);
  bool rejectedLast = false;
  for (long long attempts = 0;; ++attempts) {
    if (attempts >= tol.maxSteps) {
      throw std::runtime_error("DormandPrince: more than " + std::to_string(tol.maxSteps) +
                               " steps " + describe(t, h, tol) +
                               "; loosen the tolerances or raise Tolerances::maxSteps");
    }
    // Land exactly on the end; stretch by up to 1% rather than leave a sliver.
    const bool last = t + 1.01 * h >= tEnd;
    const double hs = last ? tEnd - t : h;
    stages(f, t, y, hs, k, yNew);
    f(t + hs, yNew, k[6]);  // the error estimate's 7th stage, next step's first (FSAL)
    weighted(err, hs, kE, k, 7);
    const double e = scaledRms(err, y, yNew, tol);
    if (e <= 1.0) {  // false for NaN: a non-finite stage is a rejection
      ++stats.accepted;
      t = last ? tEnd : t + hs;
      swapState(y, yNew);
      swapState(k[0], k[6]);
      double factor =
          e == 0.0 ? kMaxFactor : std::clamp(kSafety * std::pow(e, -0.2), kMinFactor, kMaxFactor);
      if (rejectedLast) factor = std::min(factor, 1.0);
      rejectedLast = false;
      const double hNew = std::min(hs * factor, tol.maxStep);
      if (last) return hs < h ? std::max(h, hNew) : hNew;
      h = hNew;
    } else {
      ++stats.rejected;
      rejectedLast = true;
      h = hs * (std::isfinite(e) ? std::max(kMinFactor, kSafety * std::pow(e, -0.2)) : kMinFactor);
      if (h <= 1e-14 * std::max({std::abs(t), std::abs(tEnd), duration})) {
        throw std::runtime_error("DormandPrince: step size underflow " + describe(t, h, tol) +
                                 ": the tolerance cannot be met (a singularity, a non-finite "
                                 "force, or a problem too stiff for an explicit method)");
      }
    }
  }
}

}  // namespace

void Tolerances::validate(std::string_view where) const {
  std::ostringstream msg;
  msg << where << ": ";
  if (!(std::isfinite(rtol) && rtol >= 0.0) || !(std::isfinite(atol) && atol >= 0.0) ||
      rtol + atol == 0.0) {
    msg << "tolerances rtol and atol must be finite, >= 0 and not both 0; got rtol " << rtol
        << ", atol " << atol;
  } else if (!(std::isfinite(initialStep) && initialStep >= 0.0)) {
    msg << "initialStep must be finite and >= 0 (0 picks one), got " << initialStep;
  } else if (!(maxStep > 0.0)) {
    msg << "maxStep must be > 0, got " << maxStep;
  } else if (maxSteps <= 0) {
    msg << "maxSteps must be > 0, got " << maxSteps;
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

SolverStats& SolverStats::operator+=(const SolverStats& o) {
  accepted += o.accepted;
  rejected += o.rejected;
  evaluations += o.evaluations;
  jacobians += o.jacobians;
  linearIterations += o.linearIterations;
  return *this;
}

void DormandPrince::noteSize(Eigen::Index size) {
  if (size != size_) nextStep_ = 0.0;  // a new problem: pick a starting step afresh
  size_ = size;
}

void DormandPrince::step(ParticleSystem& system, const ForceSet& forces, double h,
                         SolverStats& stats) {
  checkStep(h, "DormandPrince::step");
  const ParticleRhs f{system, forces, stats};
  phaseY_.x = system.positions();
  phaseY_.v = system.velocities();
  f(system.time(), phaseY_, phaseK_[0]);
  stages(f, system.time(), phaseY_, h, phaseK_, phaseNew_);
  system.positions() = phaseNew_.x;
  system.velocities() = phaseNew_.v;
  ++stats.accepted;
}

void DormandPrince::advance(ParticleSystem& system, const ForceSet& forces, double duration,
                            const Tolerances& tolerances, SolverStats& stats) {
  checkStep(duration, "DormandPrince::advance");
  tolerances.validate("DormandPrince::advance");
  noteSize(6 * Eigen::Index(system.size()));
  if (system.empty()) return;
  const ParticleRhs f{system, forces, stats};
  phaseY_.x = system.positions();
  phaseY_.v = system.velocities();
  try {
    nextStep_ = advanceAdaptive(f, system.time(), phaseY_, duration, nextStep_, tolerances, stats,
                                phaseK_, phaseNew_, phaseErr_);
  } catch (...) {
    system.positions() = phaseY_.x;  // the last kept step
    system.velocities() = phaseY_.v;
    nextStep_ = 0.0;
    throw;
  }
  system.positions() = phaseY_.x;
  system.velocities() = phaseY_.v;
}

void DormandPrince::step(const OdeRhs& f, double t, Eigen::VectorXd& y, double h,
                         SolverStats& stats) {
  checkStep(h, "DormandPrince::step");
  const PlainRhs rhs{f, stats};
  rhs(t, y, odeK_[0]);
  stages(rhs, t, y, h, odeK_, odeNew_);
  y.swap(odeNew_);
  ++stats.accepted;
}

void DormandPrince::advance(const OdeRhs& f, double t, Eigen::VectorXd& y, double duration,
                            const Tolerances& tolerances, SolverStats& stats) {
  checkStep(duration, "DormandPrince::advance");
  tolerances.validate("DormandPrince::advance");
  noteSize(y.size());
  if (y.size() == 0) return;
  try {
    nextStep_ = advanceAdaptive(PlainRhs{f, stats}, t, y, duration, nextStep_, tolerances, stats,
                                odeK_, odeNew_, odeErr_);
  } catch (...) {
    nextStep_ = 0.0;
    throw;
  }
}

}  // namespace opensim::sim
