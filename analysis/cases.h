// The hard cases of the work-precision report, each a sweep plan plus the callback that runs
// it with one solver setting and measures its own error. Shared by the report, the tests
// and the benchmarks.
#pragma once

#include <string>
#include <vector>

#include "analysis/orbits.h"
#include "analysis/springs.h"
#include "analysis/sweep.h"

namespace opensim::analysis {

struct HardCase {
  std::string name;          // e.g. "kepler-e0.9"
  std::string description;   // what is simulated
  std::string errorMeasure;  // what its error is
  SweepPlan plan;
  RunFunction run;
  // Where observed orders are read: errors in [orderFloor, orderCeiling] (above round-off
  // and below the pre-asymptotic regime).
  double orderFloor = 1e-11, orderCeiling = 1e-2;
};

// Kepler ellipse, one orbit: |x(T) - x(0)| / a. Steps T / (250 2^k).
HardCase keplerCase(const KeplerOrbit& orbit, int halvings = 8);
// Arenstorf orbit (particle path), one period: |x(T) - x(0)|. Steps T / (1000 2^k).
HardCase arenstorfCase(int halvings = 8);
// Oscillator over `periods` periods: max over the steps of max(|x - x_exact|,
// |v - v_exact| / omega) (unit amplitude). Steps (2 pi / omega) / (8 2^k).
HardCase oscillatorCase(const Oscillator& o, double periods = 10.0, int halvings = 8);
// The stiff rope or cloth over `seconds`: max particle distance from a Dopri5 reference
// (tolerance 1e-10) / the scene's size. Steps (1/30) / 2^k: the frame step and below.
HardCase ropeCase(double ks, double seconds = 6.0, int halvings = 8);
HardCase clothCase(double ks, double seconds = 2.0, int halvings = 8);
// Rutherford scattering: |deflection - Rutherford's angle| in radians. Steps
// duration / (50 2^k).
HardCase rutherfordCase(const RutherfordShot& shot, int halvings = 8);

// Every case of the report; quick: 4 halvings and shorter runs (a smoke run).
std::vector<HardCase> hardCases(bool quick);

// Runs a simulation with `setting` until `duration` in equal steps no longer than
// setting.step, timing the stepping alone; `error` measures the final state (everyStep: the
// max of it after every step, a global error). Errors above `divergedAbove` and non-finite
// states are reported as unstable.
RunResult runFor(sim::Simulation& sim, const SolverSetting& setting, double duration,
                 const std::function<double(const sim::Simulation&)>& error, double divergedAbove,
                 bool everyStep = false);

}  // namespace opensim::analysis
