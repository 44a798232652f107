// Energy against time (issue 15): for each demo whose forces define a potential, the total
// energy (kinetic plus those potentials) a frame over the demo's length, for its default
// solver (the measured choice, docs/accuracy/demos.md), the applicable methods just cheaper
// and just dearer at the same step (force evaluations a step, sim::IntegratorFacts), and the
// reference run (RK4 at the demo's reference sub-steps). Forces without a potential (drag,
// springs' damping is inside SpringForce's) and collisions change the energy on purpose:
// the reference's curve is the one to follow. `opensim bench energy` writes
// docs/accuracy/energy.md, energy/<demo>.csv and plots/energy-<demo>.png.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "demos/demo.h"
#include "sim/integrator.h"

namespace opensim::demos {

struct EnergyRun {
  std::string label;          // "velocity-verlet dt 0.03333 (default)", "reference rk4 x256"
  std::vector<double> total;  // one a frame, from frame 0; shorter when the run failed
  double scale = 0;           // the largest |kinetic| + |potential| over its frames
  std::string note;           // why it stopped early
};

struct EnergyDrift {
  std::string demo;
  std::vector<std::string> withPotential, without;  // the forces' names
  std::vector<double> times;                        // a frame's time, from 0
  std::vector<EnergyRun> runs;                      // default, cheaper, dearer, reference
  // The largest |E(t) - E(0)| over the run / its scale; NaN if it failed.
  static double relativeChange(const EnergyRun& run);
};

// The methods beside `method` by force evaluations a step among `applicable`, implicit Euler
// left out (a Jacobian and a linear solve a step are its real cost): the dearest cheaper one
// and the cheapest dearer one. Ties go to a method of the same kind (needs a second-order
// system or not), then to the higher order, then to the facts' order.
struct Neighbours {
  std::optional<sim::Integrator> cheaper, dearer;
};
Neighbours costNeighbours(sim::Integrator method, std::span<const sim::Integrator> applicable);

// nullopt when no force of the demo has a potential.
std::optional<EnergyDrift> energyDrift(const DemoInfo& demo, const Assets& assets, int fps);

std::string energyCsv(const EnergyDrift& drift);
std::string energyMarkdown(std::span<const EnergyDrift> drifts, const std::string& command);
// plots/energy-<demo>.png in `folder` (and its .gp, reading energy/<demo>.csv).
void plotEnergy(const EnergyDrift& drift, const std::filesystem::path& folder);

}  // namespace opensim::demos
