// Header-only cores of the explicit methods on y' = f(t, y) over any Eigen dense state (an
// Eigen::VectorXd, a fixed-size Eigen::Vector4d, a Matrix3Xd of particles' (x, v)...) and
// any callable f(t, y, dydt) writing into dydt: each stage is one fused expression, nothing
// is allocated once the buffers are sized, and a lambda is called without indirection.
// OdeSolver, Solver and DormandPrince are built on them; a fixed-size problem can use them
// directly (bench/accuracy does, against Boost.Odeint's fixed-size states).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace opensim::sim {

struct Tolerances {
  double rtol = 1e-6;
  double atol = 1e-6;
  double initialStep = 0.0;  // first trial step; 0 picks one (Hairer et al., II.4)
  double maxStep = std::numeric_limits<double>::infinity();
  long long maxSteps = 10'000'000;  // per advance(); more throws std::runtime_error
  // Throws std::invalid_argument naming `where` and the field unless rtol, atol >= 0 (not
  // both 0), initialStep >= 0, maxStep > 0 and maxSteps > 0.
  void validate(std::string_view where) const;
};

// What a solver did, summed over its calls (Solver::stats(), OdeSolver::stats()).
struct SolverStats {
  long long accepted = 0;          // steps kept (every step of a fixed-step method)
  long long rejected = 0;          // adaptive steps over the tolerance, redone smaller
  long long evaluations = 0;       // evaluations of the whole force set (or of f), and of
                                   // each force implicit Euler differentiates numerically
  long long jacobians = 0;         // Jacobian assemblies (implicit Euler)
  long long linearIterations = 0;  // conjugate-gradient iterations (implicit Euler)
  SolverStats& operator+=(const SolverStats& o);
};

// The explicit Runge-Kutta methods, each written once for every state (thesis 3.3, SPEC
// 2.2). A Stages object holds the state y, a stage state s, the latest rate k and a running
// sum of rates, and does
//   rateAtY(t): k = f(t, y)        rateAtStage(t): k = f(t, s)
//   toStage(c): s = y + c k        advance(c):     y += c k
//   startSum(): sum = k            addToSum(w):    sum += w k     finish(c): y += c (sum + k)
// DenseStages (below, for ExplicitCore) keeps one Eigen state; Solver's ParticleStages
// (sim/integrator.cpp) keeps a particle system's x and v, the x part of whose rate is the
// stage's own velocity, so nothing is copied. Each operation is one fused expression.
namespace explicit_stages {
template <class Stages>
void euler(Stages& s, double t, double h) {
  s.rateAtY(t);
  s.advance(h);
}
template <class Stages>  // y+ = y + h (k1 + k2) / 2, k2 at (t + h, y + h k1)
void heun(Stages& s, double t, double h) {
  s.rateAtY(t);
  s.startSum();
  s.toStage(h);
  s.rateAtStage(t + h);
  s.finish(0.5 * h);
}
template <class Stages>  // y+ = y + h k2, k2 at (t + h/2, y + h k1 / 2)
void midpoint(Stages& s, double t, double h) {
  s.rateAtY(t);
  s.toStage(0.5 * h);
  s.rateAtStage(t + 0.5 * h);
  s.advance(h);
}
template <class Stages>  // y+ = y + h/6 ((k1 + 2 k2 + 2 k3) + k4): the sum kept as it goes
void rk4(Stages& s, double t, double h) {
  s.rateAtY(t);
  s.startSum();
  s.toStage(0.5 * h);
  s.rateAtStage(t + 0.5 * h);
  s.addToSum(2.0);
  s.toStage(0.5 * h);
  s.rateAtStage(t + 0.5 * h);
  s.addToSum(2.0);
  s.toStage(h);
  s.rateAtStage(t + h);
  s.finish(h / 6.0);
}
}  // namespace explicit_stages

// Euler, Heun, midpoint and RK4 steps of y' = f(t, y), y in place, on the stages above.
// flatten: the stages and f inline into one body (in a large translation unit GCC's growth
// limits left the small stage calls out of line: a fixed-size Vector4d RK4 step measured
// 2.3x slower in bench/accuracy, 1.01x odeint's time with it).
template <class State>
class ExplicitCore {
 public:
  template <class Rhs>
  [[gnu::flatten]] void euler(Rhs&& f, double t, State& y, double h, SolverStats& stats) {
    auto s = stages(f, y, stats);
    explicit_stages::euler(s, t, h);
  }
  template <class Rhs>
  [[gnu::flatten]] void heun(Rhs&& f, double t, State& y, double h, SolverStats& stats) {
    auto s = stages(f, y, stats);
    explicit_stages::heun(s, t, h);
  }
  template <class Rhs>
  [[gnu::flatten]] void midpoint(Rhs&& f, double t, State& y, double h, SolverStats& stats) {
    auto s = stages(f, y, stats);
    explicit_stages::midpoint(s, t, h);
  }
  template <class Rhs>
  [[gnu::flatten]] void rk4(Rhs&& f, double t, State& y, double h, SolverStats& stats) {
    auto s = stages(f, y, stats);
    explicit_stages::rk4(s, t, h);
  }

 private:
  template <class Rhs>
  struct DenseStages {
    Rhs& f;
    State& y;
    State &k, &s, &sum;
    SolverStats& stats;
    void rateAtY(double t) { f(t, y, k), ++stats.evaluations; }
    void rateAtStage(double t) { f(t, s, k), ++stats.evaluations; }
    void toStage(double c) { s = y + c * k; }
    void advance(double c) { y += c * k; }
    void startSum() { sum = k; }
    void addToSum(double w) { sum += w * k; }
    void finish(double c) { y += c * (sum + k); }
  };
  // The stages of one step of y (counted as accepted), the buffers sized like y.
  template <class Rhs>
  DenseStages<Rhs> stages(Rhs& f, State& y, SolverStats& stats) {
    k_.resizeLike(y);
    s_.resizeLike(y);
    sum_.resizeLike(y);
    ++stats.accepted;
    return {f, y, k_, s_, sum_, stats};
  }
  State k_, s_, sum_;
};

// The Dormand-Prince 5(4) pair (Hairer, Norsett & Wanner I, Table II.5.2); see
// sim/dormand_prince.h for the error control.
template <class State>
class DormandPrinceCore {
 public:
  // One fixed step of h: the 5th-order solution, 6 evaluations.
  template <class Rhs>
  void step(Rhs&& f, double t, State& y, double h, SolverStats& stats) {
    size(y);
    f(t, y, k_[0]);
    ++stats.evaluations;
    stages(f, t, y, h, stats);
    y.swap(yNew_);
    ++stats.accepted;
  }

  // Adaptive over [t, t + duration], landing exactly on its end; h is the first trial step
  // (<= 0: one is picked). Returns the step to try next. Throws std::runtime_error when the
  // step underflows or tolerances.maxSteps is exceeded; y then holds the last kept step.
  // free: 1 for the components that may move, 0 for the others (nullptr: all may); of
  // these, a row of a 3-row state (an axis) that is 0 in y and in y' counts neither.
  template <class Rhs>
  double advance(Rhs&& f, double t0, State& y, double duration, double h, const Tolerances& tol,
                 SolverStats& stats, const State* free = nullptr) {
    size(y);
    const double tEnd = t0 + duration;
    double t = t0;
    f(t, y, k_[0]);
    ++stats.evaluations;
    const double rootMeanScale = countedComponents(y, free);  // sc_i sqrt(n): err^2 = sum
    if (!(h > 0.0))
      h = tol.initialStep > 0.0 ? tol.initialStep : startingStep(f, t, y, duration, tol, stats);
    h = std::min(h, tol.maxStep);
    bool rejectedLast = false;
    for (long long attempts = 0;; ++attempts) {
      if (attempts >= tol.maxSteps)
        throw std::runtime_error("DormandPrince: more than " + std::to_string(tol.maxSteps) +
                                 " steps " + describe(t, h, tol) +
                                 "; loosen the tolerances or raise Tolerances::maxSteps");
      // Land exactly on the end; stretch by up to 1% rather than leave a sliver.
      const bool last = t + 1.01 * h >= tEnd;
      const double hs = last ? tEnd - t : h;
      stages(f, t, y, hs, stats);
      weights(y, tol, rootMeanScale);  // needs yNew_ only: done while f runs
      f(t + hs, yNew_, k_[6]);         // the error estimate's 7th stage, next step's first (FSAL)
      ++stats.evaluations;
      const double err2 = squaredErrorNorm(hs);
      if (err2 <= 1.0) {  // false for NaN: a non-finite stage is a rejection
        ++stats.accepted;
        t = last ? tEnd : t + hs;
        y.swap(yNew_);
        k_[0].swap(k_[6]);
        double factor =
            err2 == 0.0 ? kMaxFactor : std::clamp(safeFactor(err2), kMinFactor, kMaxFactor);
        if (rejectedLast) factor = std::min(factor, 1.0);
        rejectedLast = false;
        const double hNew = std::min(hs * factor, tol.maxStep);
        if (last) return hs < h ? std::max(h, hNew) : hNew;
        h = hNew;
      } else {
        ++stats.rejected;
        rejectedLast = true;
        h = hs * (std::isfinite(err2) ? std::max(kMinFactor, safeFactor(err2)) : kMinFactor);
        if (h <= 1e-14 * std::max({std::abs(t), std::abs(tEnd), duration}))
          throw std::runtime_error("DormandPrince: step size underflow " + describe(t, h, tol) +
                                   ": the tolerance cannot be met (a singularity, a non-finite "
                                   "force, or a problem too stiff for an explicit method)");
      }
    }
  }

 private:
  static constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10.0;
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656;
  // b (5th order) = the 7th stage's row; b2 = b7 = 0.
  static constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                          b6 = 11.0 / 84;
  // e = b - b_hat (b_hat: the embedded 4th-order weights); e2 = 0.
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                          e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;

  // kSafety err^(-1/5) = 0.9 (err^2)^(-1/10), the step factor a 5th-order local error asks
  // for, to ~1.4e-6 relative (a step factor needs no more). It is on the critical path of
  // every step (the next step's stages wait for h), where powf would cost more than a stage:
  // err2 = 2^k m with m in [1, 2) gives 0.9 (2^k)^(-1/10) from a table and m^(-1/10) from a
  // degree-5 polynomial in m - 3/2.
  static double safeFactor(double err2) {
    const auto bits = std::bit_cast<std::uint64_t>(err2);
    const int k = std::clamp(int(bits >> 52) - 1023, kMinExponent, kMaxExponent);
    const double u = std::bit_cast<double>((bits & kMantissa) | kOne) - 1.5;  // [-1/2, 1/2)
    const double u2 = u * u;
    const double p = (kP[0] + kP[1] * u) + u2 * ((kP[2] + kP[3] * u) + u2 * (kP[4] + kP[5] * u));
    return kSafeTenthRoots[std::size_t(k - kMinExponent)] * p;
  }
  // err^2 outside [2^-40, 2^25) gives a factor outside [0.2, 10] (clamped) either way.
  static constexpr int kMinExponent = -40, kMaxExponent = 24;
  static constexpr std::uint64_t kMantissa = (std::uint64_t(1) << 52) - 1,
                                 kOne = std::uint64_t(1023) << 52;
  // (u + 3/2)^(-1/10) on [-1/2, 1/2]: the degree-5 Chebyshev interpolant, monomial form.
  static constexpr double kP[6] = {0.9602654797026449,   -0.06401820458860745,
                                   0.023402989842648676, -0.010913205880359989,
                                   0.006387141380109251, -0.0035179986972897993};
  // 0.9 (2^k)^(-1/10) for k = kMinExponent..kMaxExponent, from 2^(-1/10) by Newton steps.
  static constexpr std::array<double, kMaxExponent - kMinExponent + 1> kSafeTenthRoots = [] {
    double r = 0.93;  // r^10 = 1/2
    for (int i = 0; i < 8; ++i) {
      const double r3 = r * r * r;
      const double r9 = r3 * r3 * r3;
      r -= (r9 * r - 0.5) / (10.0 * r9);
    }
    std::array<double, kMaxExponent - kMinExponent + 1> t{};
    double v = kSafety;
    for (int k = 0; k <= kMaxExponent; ++k, v *= r) t[std::size_t(k - kMinExponent)] = v;
    v = kSafety / r;
    for (int k = -1; k >= kMinExponent; --k, v /= r) t[std::size_t(k - kMinExponent)] = v;
    return t;
  }();

  void size(const State& y) {
    for (State& k : k_) k.resizeLike(y);
    yNew_.resizeLike(y);
    w_.resizeLike(y);
  }

  // Stages 2..6 from k_[0] = f(t, y), then yNew_ = the 5th-order solution. The weights are
  // multiplied by h once, not once per component, except in the first stage.
  template <class Rhs>
  void stages(Rhs& f, double t, const State& y, double h, SolverStats& stats) {
    auto& k = k_;
    yNew_ = y + h * (a21 * k[0]);  // h arrives last (from the error control): one multiply-add
    f(t + c2 * h, yNew_, k[1]);
    yNew_ = y + (h * a31) * k[0] + (h * a32) * k[1];
    f(t + c3 * h, yNew_, k[2]);
    yNew_ = y + (h * a41) * k[0] + (h * a42) * k[1] + (h * a43) * k[2];
    f(t + c4 * h, yNew_, k[3]);
    yNew_ = y + (h * a51) * k[0] + (h * a52) * k[1] + (h * a53) * k[2] + (h * a54) * k[3];
    f(t + c5 * h, yNew_, k[4]);
    yNew_ = y + (h * a61) * k[0] + (h * a62) * k[1] + (h * a63) * k[2] + (h * a64) * k[3] +
            (h * a65) * k[4];
    f(t + h, yNew_, k[5]);
    yNew_ =
        y + (h * b1) * k[0] + (h * b3) * k[2] + (h * b4) * k[3] + (h * b5) * k[4] + (h * b6) * k[5];
    stats.evaluations += 5;
  }

  // err = sqrt(mean((e_i / sc_i)^2)), e = h sum e_j k_j, sc_i = atol + rtol max(|y_i|,
  // |ynew_i|). weights() sets w_i = 1 / (sc_i sqrt(n)) from y and yNew_ before the 7th stage;
  // squaredErrorNorm() then returns err^2 = sum (e_i w_i)^2, with no division or sqrt after
  // the stage.
  void weights(const State& y, const Tolerances& tol, double rootMeanScale) {
    w_ = ((tol.atol + tol.rtol * y.array().abs().max(yNew_.array().abs())) * rootMeanScale)
             .inverse()
             .matrix();
    if (masked_) w_.array() *= mask_.array();
  }

  // The error norm's mean runs over the components that move: sets mask_ and returns the
  // square root of their count.
  double countedComponents(const State& y, const State* free) {
    masked_ = false;
    if (!free) return std::sqrt(double(y.size()));
    mask_ = *free;
    if constexpr (State::RowsAtCompileTime == 3) {
      for (int r = 0; r < 3; ++r)
        if (((y.row(r).array().abs() + k_[0].row(r).array().abs()) * mask_.row(r).array())
                .maxCoeff() == 0.0)
          mask_.row(r).setZero();
    }
    const double count = mask_.sum();
    if (count == 0.0) return std::sqrt(double(y.size()));  // nothing moves: any norm will do
    masked_ = true;
    return std::sqrt(count);
  }
  double squaredErrorNorm(double h) const {
    const auto& k = k_;
    return (((h * e1) * k[0] + (h * e3) * k[2] + (h * e4) * k[3] + (h * e5) * k[4] +
             (h * e6) * k[5] + (h * e7) * k[6])
                .array() *
            w_.array())
        .square()
        .sum();
  }

  // Hairer's starting step (Solving ODEs I, II.4): from the sizes of y, f and f's change.
  template <class Rhs>
  double startingStep(Rhs& f, double t, const State& y, double duration, const Tolerances& tol,
                      SolverStats& stats) {
    const double count = masked_ ? mask_.sum() : double(y.size());
    const auto scaled = [&](const auto& v) {
      const auto e = (v.array() / (tol.atol + tol.rtol * y.array().abs())).square();
      return std::sqrt((masked_ ? (e * mask_.array()).sum() : e.sum()) / count);
    };
    const double d0 = scaled(y), d1 = scaled(k_[0]);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min({h0, duration, tol.maxStep});
    yNew_ = y + h0 * k_[0];
    f(t + h0, yNew_, k_[1]);
    ++stats.evaluations;
    const double d2 = scaled(k_[1] - k_[0]) / h0;
    const double d = std::max(d1, d2);
    const double h1 = d <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / d, 1.0 / 5.0);
    return std::min({100.0 * h0, h1, tol.maxStep});
  }

  static std::string describe(double t, double h, const Tolerances& tol) {
    std::ostringstream msg;
    msg << "at t = " << t << " (step " << h << ", rtol " << tol.rtol << ", atol " << tol.atol
        << ")";
    return msg.str();
  }

  std::array<State, 7> k_;
  State yNew_, w_;  // w_: the error weights (weights())
  State mask_;      // 1 for the components the norm counts, when masked_
  bool masked_ = false;
};

}  // namespace opensim::sim
