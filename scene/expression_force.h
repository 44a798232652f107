// A user force written in the scene as three muParser expressions of the particle's state
// (x, y, z, vx, vy, vz, m, q, i), the time t and the scene's [params]. Each is compiled once
// at load and evaluated for all particles in one bulk call per component (muParser's bulk
// mode), not re-parsed per particle.
#pragma once

#include <muParser.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "scene/diagnostics.h"
#include "sim/force.h"

namespace opensim::scene {

// An expression that does not compile: the place is the expression's column in the file.
class ExpressionError : public std::invalid_argument {
 public:
  ExpressionError(const std::string& message, Place p, std::string k)
      : std::invalid_argument(message), place(std::move(p)), key(std::move(k)) {}
  Place place;
  std::string key;
};

class ExpressionForce : public sim::Force {
 public:
  struct Component {
    std::string expression;
    Place place;      // where it is written (for errors)
    std::string key;  // e.g. "forces.wind.fx"
  };
  // Throws ExpressionError for an expression that does not compile or names an unknown variable.
  ExpressionForce(const std::vector<Component>& fxyz, const std::map<std::string, double>& params);

  void accumulate(const sim::ParticleSystem& system, const Eigen::Matrix3Xd& x,
                  const Eigen::Matrix3Xd& v, double t, Eigen::Matrix3Xd& f) const override;
  std::string name() const override { return "ExpressionForce"; }

 private:
  static constexpr int kVariables = 10;  // x y z vx vy vz m q i t
  void bind(int n) const;                // points the parsers' variables at arrays of n

  std::map<std::string, double> params_;
  std::vector<std::string> expressions_;
  mutable std::vector<std::unique_ptr<mu::Parser>> parsers_;
  // Scratch: one array per variable (muParser's bulk mode reads variable k of particle i
  // at arrays_[k][i]), and the results.
  mutable std::vector<std::vector<double>> arrays_;
  mutable std::vector<double> result_;
  mutable int bound_ = -1;
};

}  // namespace opensim::scene
