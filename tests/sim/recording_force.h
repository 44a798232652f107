// A force that adds nothing and records the time of every evaluation: tests count a method's
// evaluations and check that its stages are evaluated at their nodes.
#pragma once

#include <string>
#include <vector>

#include "sim/force.h"

namespace opensim::sim {

class RecordingForce : public Force {
 public:
  mutable std::vector<double> times;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd&, const Eigen::Matrix3Xd&, double t,
                  Eigen::Matrix3Xd&) const override {
    times.push_back(t);
  }
  std::string name() const override { return "Recording"; }
};

}  // namespace opensim::sim
