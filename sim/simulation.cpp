#include "sim/simulation.h"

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
  lastCollisions_ = colliders_.apply(system_, xBefore_, vBefore_);
  const double t = system_.time();

  const Eigen::Matrix3Xd& x = system_.positions();
  const Eigen::Matrix3Xd& v = system_.velocities();
  if (!(x.allFinite() && v.allFinite())) {
    int bad = 0;
    while (bad < system_.size() && x.col(bad).allFinite() && v.col(bad).allFinite()) ++bad;
    std::ostringstream msg;
    msg << "simulation state became non-finite in the step from t = " << t << " to t = " << t + dt
        << ": particle " << bad << " has position (" << x.col(bad).transpose() << ") and velocity ("
        << v.col(bad).transpose() << ") under the " << name(solver_.method())
        << " integrator with dt = " << dt
        << "; try a smaller step or another integrator (e.g. rk4), or check for coincident "
           "particles under a pairwise force";
    system_.positions() = xBefore_;
    system_.velocities() = vBefore_;
    throw SimulationError(msg.str(), t, bad);
  }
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
