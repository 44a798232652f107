#include "sim/integrator.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/implicit_euler.h"

namespace opensim::sim {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// Every fact about each method, in the order of the enum. stable: the largest omega h
// at which a step does not amplify the oscillator x'' = -omega^2 x - 2 zeta omega x',
// undamped and at zeta = 0.1 (docs/accuracy/stability.csv; implicit Euler has no limit).
constexpr std::array<IntegratorFacts, 8> kFacts = {{
    {Integrator::Euler, "euler", {}, 1, 1, false, false, 0.0, 0.0, 0.2},
    {Integrator::Heun, "heun", {"modified-euler", "rk2"}, 2, 2, false, false, 0.5, 0.0, 1.049755},
    {Integrator::Midpoint, "midpoint", {}, 2, 2, false, false, 0.5, 0.0, 1.049755},
    {Integrator::RK4, "rk4", {}, 4, 4, false, false, 0.5, 2.828427, 2.950853},
    {Integrator::SymplecticEuler, "symplectic-euler", {}, 1, 1, true, false, 1.0, 2.0, 1.809975},
    {Integrator::VelocityVerlet, "velocity-verlet", {}, 2, 2, true, false, 0.5, 2.0, 1.843512},
    {Integrator::Dopri5, "dopri5", {"dormand-prince"}, 5, 6, false, true, 0.5, 0.997189, 2.681407},
    {Integrator::ImplicitEuler,
     "implicit-euler",
     {"backward-euler"},
     1,
     1,
     true,
     false,
     1.0,
     kUnbounded,
     kUnbounded},
}};

constexpr std::array<Integrator, 8> kAll = [] {
  std::array<Integrator, 8> all{};
  for (std::size_t i = 0; i < kFacts.size(); ++i) all[i] = kFacts[i].method;
  return all;
}();

std::string validNames() {
  std::string names, aliases;
  for (const auto& f : kFacts) {
    names += (names.empty() ? "" : ", ") + std::string(f.name);
    for (std::string_view alias : f.aliases)
      if (!alias.empty())
        aliases +=
            (aliases.empty() ? "" : ", ") + std::string(alias) + " for " + std::string(f.name);
  }
  return names + " (also " + aliases + ")";
}

}  // namespace

const IntegratorFacts& facts(Integrator method) {
  return kFacts[static_cast<std::size_t>(method)];
}

std::span<const Integrator> allIntegrators() {
  return kAll;
}

std::string_view name(Integrator method) {
  return facts(method).name;
}

Integrator parseIntegrator(std::string_view text) {
  std::string key(text);
  for (char& c : key)
    c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& f : kFacts) {
    if (key == f.name) return f.method;
    for (std::string_view alias : f.aliases)
      if (!alias.empty() && key == alias) return f.method;
  }
  throw std::invalid_argument("unknown integrator '" + std::string(text) +
                              "'; valid names: " + validNames());
}

int order(Integrator method) {
  return facts(method).order;
}

int forceEvaluationsPerStep(Integrator method) {
  return facts(method).evaluations;
}

bool needsSecondOrderSystem(Integrator method) {
  return facts(method).needsSecondOrderSystem;
}

bool isAdaptive(Integrator method) {
  return facts(method).adaptive;
}

std::optional<std::string> unsupportedReason(Integrator method, const ForceSet& forces,
                                             int particles) {
  if (method != Integrator::ImplicitEuler) return std::nullopt;
  return ImplicitEuler::unsupportedReason(forces, particles);
}

bool supports(Integrator method, const ForceSet& forces, int particles) {
  return !unsupportedReason(method, forces, particles);
}

std::vector<Integrator> applicableIntegrators(const ForceSet& forces, int particles) {
  std::vector<Integrator> methods;
  for (Integrator m : kAll)
    if (supports(m, forces, particles)) methods.push_back(m);
  return methods;
}

void checkStep(double dt, std::string_view where) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    std::ostringstream msg;
    msg << where << ": dt must be finite and > 0, got " << dt;
    throw std::invalid_argument(msg.str());
  }
}

void Solver::accelerations(const ParticleSystem& system, const ForceSet& forces,
                           const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, double t,
                           Eigen::Matrix3Xd& out) {
  forces.evaluate(system, x, v, t, out);
  ++stats_.evaluations;
  // a = f / m; blocked particles have inverse mass 0, so they never accelerate.
  out.array().rowwise() *= system.inverseMasses().transpose().array();
}

void Solver::setMethod(Integrator method) {
  if (method != method_) dopri_.reset();
  method_ = method;
}

void Solver::setTolerances(const Tolerances& tolerances) {
  tolerances.validate("Solver::setTolerances");
  tolerances_ = tolerances;
  dopri_.reset();
}

ImplicitEuler& Solver::implicitWorkspace() {
  if (!implicit_.workspace) implicit_.workspace = std::make_shared<ImplicitEuler>();
  return *implicit_.workspace;
}

void Solver::step(ParticleSystem& system, const ForceSet& forces, double dt) {
  stepWith(method_, system, forces, dt);
}

void Solver::advance(ParticleSystem& system, const ForceSet& forces, double duration) {
  if (method_ == Integrator::Dopri5 && adaptive_) {
    checkStep(duration, "Solver::advance");
    dopri_.advance(system, forces, duration, tolerances_, stats_);
  } else {
    stepWith(method_, system, forces, duration);
  }
}

void Solver::stepWith(Integrator method, ParticleSystem& system, const ForceSet& forces, double h) {
  checkStep(h, "Solver::step");
  const double t = system.time();
  Eigen::Matrix3Xd& x = system.positions();
  Eigen::Matrix3Xd& v = system.velocities();
  const Eigen::Index n = x.cols();
  if (n == 0) return;
  if (method == Integrator::Dopri5) return dopri_.step(system, forces, h, stats_);
  if (method == Integrator::ImplicitEuler)
    return implicitWorkspace().step(system, forces, h, stats_);
  ++stats_.accepted;
  // Same-size resizes are no-ops: no allocation once the system's size is stable.
  xs_.resize(3, n);
  vs_.resize(3, n);
  switch (method) {
    case Integrator::Euler:
      accelerations(system, forces, x, v, t, acc_);
      x += h * v;
      v += h * acc_;
      break;
    case Integrator::SymplecticEuler:
      accelerations(system, forces, x, v, t, acc_);
      v += h * acc_;
      x += h * v;
      break;
    case Integrator::Heun:  // k2 at (t + h, y + k1); y+ = y + (k1 + k2)/2
      accelerations(system, forces, x, v, t, acc_);
      xs_ = x + h * v;
      vs_ = v + h * acc_;
      x += (0.5 * h) * (v + vs_);
      v += (0.5 * h) * acc_;
      accelerations(system, forces, xs_, vs_, t + h, acc_);
      v += (0.5 * h) * acc_;
      break;
    case Integrator::Midpoint:  // k2 at (t + h/2, y + k1/2); y+ = y + k2
      accelerations(system, forces, x, v, t, acc_);
      xs_ = x + (0.5 * h) * v;
      vs_ = v + (0.5 * h) * acc_;
      accelerations(system, forces, xs_, vs_, t + 0.5 * h, acc_);
      x += h * vs_;
      v += h * acc_;
      break;
    case Integrator::RK4: {
      // k's are position increments h v_s, l's velocity increments h a_s; sumX_ and sumV_
      // hold v1 + 2 v2 + 2 v3 + v4 and a1 + 2 a2 + 2 a3 + a4.
      accelerations(system, forces, x, v, t, acc_);
      sumX_ = v;
      sumV_ = acc_;
      xs_ = x + (0.5 * h) * v;
      vs_ = v + (0.5 * h) * acc_;
      accelerations(system, forces, xs_, vs_, t + 0.5 * h, acc_);
      sumX_ += 2.0 * vs_;
      sumV_ += 2.0 * acc_;
      xs_ = x + (0.5 * h) * vs_;  // uses v2 before vs_ becomes v3
      vs_ = v + (0.5 * h) * acc_;
      accelerations(system, forces, xs_, vs_, t + 0.5 * h, acc_);
      sumX_ += 2.0 * vs_;
      sumV_ += 2.0 * acc_;
      xs_ = x + h * vs_;
      vs_ = v + h * acc_;
      accelerations(system, forces, xs_, vs_, t + h, acc_);
      x += (h / 6.0) * (sumX_ + vs_);  // the last stage's weight-1 terms, fused
      v += (h / 6.0) * (sumV_ + acc_);
      break;
    }
    case Integrator::VelocityVerlet:
      // Kick-drift-kick. The second evaluation needs a velocity at t + h for velocity-
      // dependent forces; the Euler predictor v + h a keeps the method second order there
      // (the half-kick velocity would drop it to first order).
      accelerations(system, forces, x, v, t, acc_);
      x += h * v + (0.5 * h * h) * acc_;
      vs_ = v + h * acc_;
      v += (0.5 * h) * acc_;
      accelerations(system, forces, x, vs_, t + h, acc_);
      v += (0.5 * h) * acc_;
      break;
    case Integrator::Dopri5:
    case Integrator::ImplicitEuler:
      break;  // stepped above
  }
}

void step(Integrator method, ParticleSystem& system, const ForceSet& forces, double dt) {
  thread_local Solver solver;
  solver.setMethod(method);
  solver.step(system, forces, dt);
}

Eigen::VectorXd solveOdeStep(Integrator method, const OdeFunction& f, double t,
                             const Eigen::VectorXd& y, double h) {
  checkStep(h, "solveOdeStep");
  switch (method) {
    case Integrator::Euler:
      return y + h * f(t, y);
    case Integrator::Heun: {
      const Eigen::VectorXd k1 = h * f(t, y);
      const Eigen::VectorXd k2 = h * f(t + h, y + k1);
      return y + 0.5 * (k1 + k2);
    }
    case Integrator::Midpoint: {
      const Eigen::VectorXd k1 = h * f(t, y);
      return y + h * f(t + 0.5 * h, y + 0.5 * k1);
    }
    case Integrator::RK4: {
      const Eigen::VectorXd k1 = h * f(t, y);
      const Eigen::VectorXd k2 = h * f(t + 0.5 * h, y + 0.5 * k1);
      const Eigen::VectorXd k3 = h * f(t + 0.5 * h, y + 0.5 * k2);
      const Eigen::VectorXd k4 = h * f(t + h, y + k3);
      return y + (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    }
    case Integrator::Dopri5: {
      DormandPrince dopri;
      SolverStats stats;
      Eigen::VectorXd out = y;
      dopri.step([&f](double s, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = f(s, z); }, t,
                 out, h, stats);
      return out;
    }
    case Integrator::SymplecticEuler:
    case Integrator::VelocityVerlet:
    case Integrator::ImplicitEuler:
      break;
  }
  throw std::invalid_argument(std::string("solveOdeStep: ") + std::string(name(method)) +
                              " needs a position/velocity system; step a ParticleSystem with "
                              "it, or use euler, heun, midpoint, rk4 or dopri5 for y' = f(t, y)");
}

Eigen::VectorXd solveOde(Integrator method, const OdeFunction& f, double t0,
                         const Eigen::VectorXd& y0, double h, int steps) {
  Eigen::VectorXd y = y0;
  for (int s = 0; s < steps; ++s) y = solveOdeStep(method, f, t0 + s * h, y, h);
  return y;
}

}  // namespace opensim::sim
