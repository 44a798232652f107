#include "sim/force.h"

#include <stdexcept>

namespace opensim::sim {

void ForceSet::add(std::shared_ptr<Force> force) {
  if (!force) throw std::invalid_argument("ForceSet::add: null force");
  forces_.push_back(std::move(force));
}

void ForceSet::evaluate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                        const Eigen::Matrix3Xd& v, double t, Eigen::Matrix3Xd& f) const {
  f.resize(3, x.cols());  // no-op (no allocation) once sized
  f.setZero();
  for (const auto& force : forces_) force->accumulate(system, x, v, t, f);
}

double ForceSet::potentialEnergy(const ParticleSystem& system, const Eigen::Matrix3Xd& x) const {
  double energy = 0.0;
  for (const auto& force : forces_) {
    if (const auto e = force->potentialEnergy(system, x)) energy += *e;
  }
  return energy;
}

void ForceSet::validate(const ParticleSystem& system) const {
  for (const auto& force : forces_) force->validate(system);
}

}  // namespace opensim::sim
