// Curl noise (Bridson, Hourihan and Nordenstam 2007): the velocity field v = curl psi of a
// smooth vector potential psi, three independent gradient-noise fields (Perlin's improved
// noise, quintic fade, so C2). The curl is taken from psi's analytic gradient, so div v = 0
// exactly up to rounding: smoke advected by it neither bunches nor thins. The potential
// drifts through time along its fourth "axis" (an offset growing with t) so the flow evolves.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "sim/force.h"

namespace opensim::sim {

// Gradient noise in [-1, 1]-ish with its gradient, from a seeded permutation.
class GradientNoise {
 public:
  explicit GradientNoise(std::uint64_t seed);
  double value(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const;

 private:
  std::array<int, 512> perm_;
};

struct CurlNoiseParams {
  double scale = 1.0;   // length of the swirls: psi is sampled at x / scale
  double speed = 1.0;   // velocity scale (length/s)
  double evolve = 0.2;  // how fast the pattern changes (1/s)
  std::uint64_t seed = 1;
};

class CurlNoiseField {
 public:
  explicit CurlNoiseField(const CurlNoiseParams& params);
  Eigen::Vector3d velocity(const Eigen::Vector3d& x, double t) const;
  const CurlNoiseParams& params() const { return params_; }

 private:
  CurlNoiseParams params_;
  std::array<GradientNoise, 3> psi_;
};

// Drag towards the flow: f = m k (v_field(x, t) - v), k >= 0 (1/s). Large k: the particles
// follow the field like smoke; small k: they drift through it.
class CurlNoiseForce : public Force {
 public:
  CurlNoiseForce(const CurlNoiseParams& params, double k);
  CurlNoiseField field;
  double k;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::string name() const override { return "CurlNoise"; }
};

}  // namespace opensim::sim
