#include "demos/particle_demo.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/mesh_io.h"
#include "sim/forces.h"

namespace opensim::demos {

ParamSpec integratorParam(sim::Integrator defaultMethod) {
  std::vector<std::string> names{std::string(sim::name(defaultMethod))};
  for (sim::Integrator m : sim::allIntegrators()) {
    if (m != defaultMethod) names.emplace_back(sim::name(m));
  }
  return choice("integrator", names, "numerical integrator (thesis 3.3)");
}

ParamSpec stepParam(double defaultDt) {
  return real("dt", defaultDt, 1e-6, 1.0, "largest solver step in seconds (frames are split)");
}

sim::Mesh loadGrid(const Assets& assets, const std::string& relative, int side) {
  const auto file = assets.file(relative);
  sim::Mesh mesh = io::loadMesh(file);
  if (mesh.vertexCount() != side * side) {
    throw std::runtime_error(file.string() + ": expected a " + std::to_string(side) + "x" +
                             std::to_string(side) + " grid (" + std::to_string(side * side) +
                             " vertices), got " + std::to_string(mesh.vertexCount()));
  }
  return mesh;
}

sim::SpringList ParticleDemo::addSpringMesh(const sim::Mesh& mesh, double mass, double ks,
                                            double kd) {
  sim::addParticlesFromMesh(sim_.particles(), mesh, mass);
  sim::SpringList springs = sim::springsFromMesh(mesh, sim::RestLength::edgeLength(), ks, kd);
  sim_.forces().add<sim::SpringForce>(springs);
  return springs;
}

ParticleDemo::ParticleDemo(const Params& params)
    : sim_(sim::parseIntegrator(params.text("integrator"))), maxDt_(params.real("dt")) {}

void ParticleDemo::step(double frameSeconds) {
  const int steps = std::max(1, int(std::ceil(frameSeconds / maxDt_ - 1e-9)));
  const double dt = frameSeconds / steps;
  for (int s = 0; s < steps; ++s) {
    sim_.step(dt);
    afterStep(dt);
  }
}

std::string ParticleDemo::solverLabel() const {
  char buf[96];
  // An adaptive method picks its own steps inside each dt (never past a frame boundary).
  const std::string method(sim::name(sim_.integrator()));
  if (sim::isAdaptive(sim_.integrator())) {
    std::snprintf(buf, sizeof buf, "%s adaptive within Δt %g", method.c_str(), maxDt_);
  } else {
    std::snprintf(buf, sizeof buf, "%s, Δt %g", method.c_str(), maxDt_);
  }
  return buf;
}

}  // namespace opensim::demos
