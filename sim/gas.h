// An ideal gas in a box (thesis table of contents, "gases"; no listing): particles bounce
// elastically off the six walls of [lo, hi], and optionally off each other as hard spheres
// of `radius` (found with a NeighbourGrid) so speeds exchange and the Maxwell-Boltzmann
// distribution sets in. The walls record the momentum they take, so the pressure is
// measured as on a real container: P = (total |momentum| given to the walls) / (time x area).
// A particle's centre reflects at the wall (point particles for the wall: V = box volume).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "sim/neighbour_grid.h"
#include "sim/particle_system.h"

namespace opensim::sim {

// Particles as hard spheres of `radius`: after a step, every touching pair that is still
// approaching exchanges normal momentum, v_i -= (1 + e) j w_i n, with the restitution e in
// [0, 1] (1: elastic, energy kept). Pairs are found with a NeighbourGrid, in index order,
// each pair once: the same result on every run. Blocked particles are immovable.
class HardSpheres {
 public:
  // Throws std::invalid_argument unless radius > 0 and restitution in [0, 1].
  explicit HardSpheres(double radius, double restitution = 1);
  void resolve(ParticleSystem& system);
  double radius() const { return radius_; }
  long long contacts() const { return contacts_; }  // collisions resolved so far

 private:
  double radius_, restitution_;
  long long contacts_ = 0;
  NeighbourGrid grid_;
};

class GasBox {
 public:
  // radius 0: no particle-particle contacts (the ideal gas of the textbook).
  GasBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double radius = 0);

  // After an integrator step of dt: contacts first, then the walls; advances the measured time.
  void resolve(ParticleSystem& system, double dt);

  double volume() const { return (hi_ - lo_).prod(); }
  double wallArea() const;
  double pressure() const;  // since construction or resetPressure()
  void resetPressure();
  long long contacts() const { return spheres_ ? spheres_->contacts() : 0; }

 private:
  Eigen::Vector3d lo_, hi_;
  double impulse_ = 0, time_ = 0;
  std::optional<HardSpheres> spheres_;  // radius > 0
};

// The temperature of the gas as k T = m <|v|^2> / 3 (equipartition, 3 degrees of freedom),
// mass-weighted: k T = sum m |v|^2 / (3 n).
double kineticTemperature(const ParticleSystem& system);

// The Maxwell-Boltzmann speed distribution's CDF at speed v, for k T / m = a^2.
double maxwellSpeedCdf(double v, double a);
// The Kolmogorov-Smirnov distance of the speeds from Maxwell-Boltzmann at the gas's own
// temperature (equal masses: k T / m = <|v|^2> / 3): the largest gap between the two CDFs.
double maxwellDistance(const ParticleSystem& system);

}  // namespace opensim::sim
