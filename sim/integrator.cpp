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

// The explicit stages (sim/ode_core.h) on a particle system: y = (x, v) and the rate
// (v_s, a_s), whose x part is the stage's own velocity (kx points at it: nothing copied).
struct Solver::ParticleStages {
  Solver& solver;
  const ParticleSystem& system;
  const ForceSet& forces;
  Eigen::Matrix3Xd &x, &v;
  const Eigen::Matrix3Xd* kx;
  void rateAtY(double t) {
    solver.accelerations(system, forces, x, v, t, solver.acc_);
    kx = &v;
  }
  void rateAtStage(double t) {
    solver.accelerations(system, forces, solver.xs_, solver.vs_, t, solver.acc_);
    kx = &solver.vs_;
  }
  void toStage(double c) {  // xs_ first: kx may be vs_
    solver.xs_ = x + c * *kx;
    solver.vs_ = v + c * solver.acc_;
  }
  void advance(double c) {
    x += c * *kx;
    v += c * solver.acc_;
  }
  void startSum() {
    solver.sumX_ = *kx;
    solver.sumV_ = solver.acc_;
  }
  void addToSum(double w) {
    solver.sumX_ += w * *kx;
    solver.sumV_ += w * solver.acc_;
  }
  void finish(double c) {
    x += c * (solver.sumX_ + *kx);
    v += c * (solver.sumV_ + solver.acc_);
  }
};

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
  ParticleStages stages{*this, system, forces, x, v, &v};
  switch (method) {
    case Integrator::Euler:
      explicit_stages::euler(stages, t, h);
      break;
    case Integrator::Midpoint:
      explicit_stages::midpoint(stages, t, h);
      break;
    case Integrator::RK4:
      explicit_stages::rk4(stages, t, h);
      break;
    case Integrator::Heun:  // k2 at (t + h, y + k1); y+ = y + (k1 + k2)/2
      // Not explicit_stages::heun: v takes its two half kicks one at a time (one rounding
      // more than v += h/2 (a1 + a2)), which the demos' state hashes keep.
      accelerations(system, forces, x, v, t, acc_);
      xs_ = x + h * v;
      vs_ = v + h * acc_;
      x += (0.5 * h) * (v + vs_);
      v += (0.5 * h) * acc_;
      accelerations(system, forces, xs_, vs_, t + h, acc_);
      v += (0.5 * h) * acc_;
      break;
    case Integrator::SymplecticEuler:
      accelerations(system, forces, x, v, t, acc_);
      v += h * acc_;
      x += h * v;
      break;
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

}  // namespace opensim::sim
