// The accuracy report: the work-precision sweep over every hard case, observed orders, the
// Kepler drift over many orbits, the stability limits, the stiff scenes at the frame step
// and the tunnelling shots; written as CSV, a Markdown page and log-log PNG plots.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analysis/cases.h"
#include "analysis/tunnelling.h"

namespace opensim::analysis {

// Energy and angular momentum over many Kepler orbits, sampled after every step.
struct DriftRow {
  SolverSetting setting;
  int orbits = 0;
  double energyDrift = 0.0;    // max |E - E0| / |E0| over the run
  double momentumDrift = 0.0;  // max |L - L0| / |L0|
  // max |E - E0| / |E0| over the first and over the last `window` orbits: bounded methods
  // have last ~ first, drifting ones last >> first.
  double energyFirstWindow = 0.0, energyLastWindow = 0.0;
  int window = 0;
  long long evaluations = 0;
  double seconds = 0.0;
  bool stable = false;
  std::string note;
};
DriftRow keplerDrift(const KeplerOrbit& orbit, int orbits, const SolverSetting& setting,
                     int window);

struct StabilityRow {
  sim::Integrator method;
  double zeta = 0.0;
  double theory = 0.0;    // stabilityLimit of theoreticalAmplification
  double measured = 0.0;  // stabilityLimit of the measured step matrix
};
std::vector<StabilityRow> stabilityTable(std::span<const double> zetas, double maxOmegaH = 10.0);

// A stiff scene run at one step (the frame step): did it stay finite, and how far did its
// springs stretch?
struct FrameStepRow {
  std::string scene;
  SolverSetting setting;
  bool finite = false;
  double maxStrain = 0.0;  // over the run, sampled every step
  long long evaluations = 0;
  double seconds = 0.0;
  std::string note;
};
FrameStepRow runAtFrameStep(const std::string& scene, SpringScene s, const SolverSetting& setting,
                            double seconds);

struct TunnellingRow {
  Target target;
  std::string label;
  TunnellingResult result;
};

struct OrderRow {
  std::string caseName, label;
  int theory = 0;
  std::optional<OrderEstimate> observed;
};

struct Report {
  bool quick = false;
  std::vector<HardCase> cases;
  std::vector<SweepPoint> points;
  std::vector<OrderRow> orders;
  std::vector<DriftRow> drift;
  std::vector<StabilityRow> stability;
  std::vector<FrameStepRow> frameStep;
  std::vector<TunnellingRow> tunnelling;
  double seconds = 0.0;
};

// Runs everything; progress and the observed orders go to `log` if given.
Report runReport(bool quick, std::ostream* log);

// Writes into `dir` (created): work_precision.csv, orders.csv, kepler_drift.csv,
// stability.csv, frame_step.csv, tunnelling.csv, README.md (the tables and findings, and
// `command`, which regenerates it) and plots/<case>.png with their gnuplot scripts. Every
// file is written to a temporary name and renamed. Throws std::runtime_error naming the
// file when it cannot write, or when gnuplot is missing or fails.
void writeReport(const Report& report, const std::filesystem::path& dir,
                 const std::string& command);

// The table of observed orders as text (what the command prints).
std::string ordersText(const Report& report);

}  // namespace opensim::analysis
