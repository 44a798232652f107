#include "sim/simulation.h"

#include <cmath>
#include <sstream>

namespace opensim::sim {

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    hash ^= p[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

namespace {

// Pinned particles never move, but an infinite force times their zero inverse mass is NaN:
// they get their state back, and only free particles count as blown up.
int firstNonFiniteFreeParticle(ParticleSystem& system, const Eigen::Matrix3Xd& xBefore,
                               const Eigen::Matrix3Xd& vBefore) {
  Eigen::Matrix3Xd& x = system.positions();
  Eigen::Matrix3Xd& v = system.velocities();
  if (x.allFinite() && v.allFinite()) return -1;
  int first = -1;
  for (int i = 0; i < system.size(); ++i) {
    if (x.col(i).allFinite() && v.col(i).allFinite()) continue;
    if (!system.isBlocked(i)) {
      if (first < 0) first = i;
      continue;
    }
    x.col(i) = xBefore.col(i);
    v.col(i) = vBefore.col(i);
  }
  return first;
}

// Names the step and the particle, and suggests the methods stable at a larger omega h
// than this one (sim/integrator.h, IntegratorFacts::stableOmegaHDamped).
std::string blowUpMessage(Integrator method, int particle, const Eigen::Vector3d& x,
                          const Eigen::Vector3d& v, double t, double dt, long long step) {
  const double limit = facts(method).stableOmegaHDamped;
  std::ostringstream msg;
  msg << "simulation state became non-finite in step " << step << " (from t = " << t
      << " to t = " << t + dt << "): particle " << particle << " has position (" << x.transpose()
      << ") and velocity (" << v.transpose() << ") under the " << name(method)
      << " integrator with dt = " << dt << "; try a smaller step";
  std::string others;
  for (Integrator m : allIntegrators()) {
    const double other = facts(m).stableOmegaHDamped;
    if (m == method || !(other > limit)) continue;
    std::ostringstream item;
    item << name(m) << " (stable to omega h = ";
    if (std::isinf(other))
      item << "any";
    else
      item << other;
    item << ")";
    others += (others.empty() ? "" : ", ") + item.str();
  }
  if (!others.empty())
    msg << ", or an integrator stable at larger steps than " << name(method)
        << " (omega h <= " << limit << " on a damped oscillator, zeta = 0.1): " << others;
  msg << "; or check for coincident particles under a pairwise force";
  return msg.str();
}

}  // namespace

void Simulation::step(double dt) {
  checkStep(dt, "Simulation::step");
  if (validatedSize_ != system_.size() || validatedForces_ != forces_.size()) {
    forces_.validate(system_);
    validatedSize_ = system_.size();
    validatedForces_ = forces_.size();
  }
  // The state before the step: the segment colliders test, and what we restore if the
  // step goes non-finite.
  xBefore_ = system_.positions();
  vBefore_ = system_.velocities();
  try {
    solver_.advance(system_, forces_, dt);
  } catch (...) {
    system_.positions() = xBefore_;
    system_.velocities() = vBefore_;
    throw;
  }
  lastContacts_.clear();
  lastCollisions_ = colliders_.apply(system_, xBefore_, vBefore_, dt,
                                     facts(solver_.method()).endVelocityWeight, &lastContacts_);
  try {
    for (const auto& hook : afterStep_) hook(system_, dt);
  } catch (...) {
    system_.positions() = xBefore_;
    system_.velocities() = vBefore_;
    throw;
  }
  const double t = system_.time();
  const int bad = firstNonFiniteFreeParticle(system_, xBefore_, vBefore_);
  if (bad >= 0) {
    const Eigen::Vector3d x = system_.positions().col(bad), v = system_.velocities().col(bad);
    system_.positions() = xBefore_;
    system_.velocities() = vBefore_;
    throw SimulationError(blowUpMessage(solver_.method(), bad, x, v, t, dt, steps_), t, bad);
  }
  ++steps_;
  system_.setTime(t + dt);
}

void Simulation::run(int steps, double dt) {
  for (int s = 0; s < steps; ++s) step(dt);
}

double Simulation::kineticEnergy() const {
  // sum m |v|^2 / 2 (blocked particles have v = 0)
  return 0.5 * system_.velocities().colwise().squaredNorm().dot(system_.masses());
}

double Simulation::potentialEnergy() const {
  return forces_.potentialEnergy(system_, system_.positions());
}

std::uint64_t Simulation::stateHash() const {
  const auto& x = system_.positions();
  const auto& v = system_.velocities();
  std::uint64_t h = fnv1a(x.data(), sizeof(double) * static_cast<std::size_t>(x.size()));
  return fnv1a(v.data(), sizeof(double) * static_cast<std::size_t>(v.size()), h);
}

}  // namespace opensim::sim
