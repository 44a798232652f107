// The base most demos build on: a sim::Simulation stepped in equal sub-steps that fit a
// video frame exactly (so frame i is always at t = i / fps), plus the solver parameters
// every demo exposes (`integrator`, `dt`).
#pragma once

#include <stdexcept>
#include <string>

#include "demos/demo.h"
#include "sim/mesh.h"
#include "sim/simulation.h"
#include "sim/spring_system.h"

namespace opensim::demos {

// `integrator` parameter: the choices are every integrator, the demo's default first.
ParamSpec integratorParam(sim::Integrator defaultMethod);
// `dt` parameter: the largest solver step; a frame is split into equal steps no larger.
ParamSpec stepParam(double defaultDt);

// A side x side grid mesh from the assets (the thesis's ASE planes), in the file's vertex
// order; throws std::runtime_error naming the file and its vertex count when it is not one.
sim::Mesh loadGrid(const Assets& assets, const std::string& relative, int side);

// The state left float range (what drawing converts it to) or went non-finite: what() names
// the particle, its position and velocity, the time, the solver and every parameter.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParticleDemo : public Demo {
 public:
  // Reads `integrator` and `dt` from params.
  explicit ParticleDemo(const Params& params);

  // Equal sub-steps no larger than dt. Between sub-steps: a SIGINT/SIGTERM throws
  // render::Interrupted, and a state outside float range throws DivergenceError (before
  // anything is drawn from it).
  void step(double frameSeconds) override;
  const sim::ParticleSystem& particles() const override { return sim_.particles(); }
  double time() const override { return sim_.time(); }
  std::string solverLabel() const override;

  const sim::Simulation& simulation() const override { return sim_; }

  // The particle system (every per-particle array, time) and the adaptive solver's next
  // step, then saveExtra: a subclass with state of its own (random generators, timelines,
  // trails) writes it there.
  bool saveState(StateWriter& out) const override;
  void restoreState(StateReader& in) override;

 protected:
  // ss.createFromMesh(mesh, SPRINGSYSTEM_USE_MESH_SIZE, ks, kd): a particle of `mass` per
  // vertex, a spring per unique edge with the edge's mesh length at rest, and their force.
  // Returns the springs (for the overlays).
  sim::SpringList addSpringMesh(const sim::Mesh& mesh, double mass, double ks, double kd);

  // Called after every solver step (lifetimes, timelines); the default does nothing.
  virtual void afterStep(double /*dt*/) {}
  // A subclass's own state for checkpoints, read back in the same order.
  virtual void saveExtra(StateWriter&) const {}
  virtual void restoreExtra(StateReader&) {}

  sim::Simulation sim_;
  double maxDt_;
  std::string parameters_;  // "key=value, ...", for the divergence message

 private:
  void checkState(double dt) const;
};

}  // namespace opensim::demos
