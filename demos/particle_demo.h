// The base most demos build on: a sim::Simulation stepped in equal sub-steps that fit a
// video frame exactly (so frame i is always at t = i / fps), plus the solver parameters
// every demo exposes (`integrator`, `dt`).
#pragma once

#include <string>

#include "demos/demo.h"
#include "sim/simulation.h"

namespace opensim::demos {

// `integrator` parameter: the choices are every integrator, the demo's default first.
ParamSpec integratorParam(sim::Integrator defaultMethod);
// `dt` parameter: the largest solver step; a frame is split into equal steps no larger.
ParamSpec stepParam(double defaultDt);

class ParticleDemo : public Demo {
 public:
  // Reads `integrator` and `dt` from params.
  explicit ParticleDemo(const Params& params);

  void step(double frameSeconds) override;
  const sim::ParticleSystem& particles() const override { return sim_.particles(); }
  double time() const override { return sim_.time(); }
  std::string solverLabel() const override;

  const sim::Simulation& simulation() const { return sim_; }

 protected:
  // Called after every solver step (lifetimes, timelines); the default does nothing.
  virtual void afterStep(double /*dt*/) {}

  sim::Simulation sim_;
  double maxDt_;
};

}  // namespace opensim::demos
