#include "demos/particle_demo.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "demos/checkpoint.h"
#include "io/mesh_io.h"
#include "render/interrupt.h"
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
    : sim_(sim::parseIntegrator(params.text("integrator"))),
      maxDt_(params.real("dt")),
      parameters_(params.describe()) {
  // "k=v\n" lines as one line: "k=v, k=v".
  for (size_t at; (at = parameters_.find('\n')) != std::string::npos;)
    parameters_.replace(at, 1, at + 1 == parameters_.size() ? "" : ", ");
}

void ParticleDemo::step(double frameSeconds) {
  const int steps = std::max(1, int(std::ceil(frameSeconds / maxDt_ - 1e-9)));
  const double dt = frameSeconds / steps;
  for (int s = 0; s < steps; ++s) {
    render::throwIfInterrupted();
    try {
      sim_.step(dt);
    } catch (const sim::SimulationError& e) {
      throw DivergenceError(std::string(e.what()) + "; parameters: " + parameters_);
    }
    checkState(dt);
    afterStep(dt);
  }
}

void ParticleDemo::checkState(double dt) const {
  // Drawing converts to float: a coordinate past FLT_MAX would become inf there. The sim's
  // own check covers non-finite doubles; this one the float range.
  constexpr double kLimit = std::numeric_limits<float>::max();
  const Eigen::Matrix3Xd& x = sim_.particles().positions();
  const Eigen::Matrix3Xd& v = sim_.particles().velocities();
  if (x.size() == 0 || (x.cwiseAbs().maxCoeff() < kLimit && v.cwiseAbs().maxCoeff() < kLimit))
    return;
  int bad = 0;
  while (bad < x.cols() && x.col(bad).cwiseAbs().maxCoeff() < kLimit &&
         v.col(bad).cwiseAbs().maxCoeff() < kLimit)
    ++bad;
  std::ostringstream msg;
  msg << "the simulation diverged at t = " << sim_.time() << " s (step dt = " << dt
      << "): particle " << bad << " has position (" << x.col(bad).transpose() << ") and velocity ("
      << v.col(bad).transpose() << "), beyond float range, under " << solverLabel()
      << "; parameters: " << parameters_
      << "; try a smaller dt or another integrator (implicit-euler is stable at any step)";
  throw DivergenceError(msg.str());
}

bool ParticleDemo::saveState(StateWriter& out) const {
  const sim::ParticleSystem& ps = sim_.particles();
  out.u64(std::uint64_t(ps.size()));
  out.f64(ps.time());
  out.matrix(ps.positions());
  out.matrix(ps.velocities());
  out.vector(ps.masses());
  out.vector(ps.charges());
  out.vector(ps.lifetimes());
  out.text(std::string(ps.blockedFlags().begin(), ps.blockedFlags().end()));
  out.f64(sim_.solver().adaptiveStep());
  saveExtra(out);
  return true;
}

void ParticleDemo::restoreState(StateReader& in) {
  sim::ParticleSystem& ps = sim_.particles();
  const std::uint64_t n = in.u64();
  if (n < std::uint64_t(ps.size()) || n > 100'000'000) {
    in.fail(std::to_string(n) + " particles, but this demo starts with " +
            std::to_string(ps.size()) + " (a checkpoint of other parameters?)");
  }
  while (std::uint64_t(ps.size()) < n) ps.add(Eigen::Vector3d::Zero());  // born since the start
  ps.setTime(in.f64());
  Eigen::Matrix3Xd x = ps.positions(), v = ps.velocities();
  Eigen::VectorXd mass = ps.masses(), charge = ps.charges(), life = ps.lifetimes();
  in.matrix(x, "positions");
  in.matrix(v, "velocities");
  in.vector(mass, "masses");
  in.vector(charge, "charges");
  in.vector(life, "lifetimes");
  const std::string blocked = in.text();
  if (blocked.size() != n)
    in.fail("blocked flags for " + std::to_string(blocked.size()) + " particles");
  for (int i = 0; i < ps.size(); ++i) {
    ps.setMass(i, mass[i]);
    blocked[size_t(i)] ? ps.block(i) : ps.unblock(i);
    ps.setCharge(i, charge[i]);
    ps.setLifetime(i, life[i]);
  }
  ps.positions() = x;  // the saved bits, blocked particles' zero velocities included
  ps.velocities() = v;
  sim_.solver().resumeAdaptive(in.f64(), ps.size());
  restoreExtra(in);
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
