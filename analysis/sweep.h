// Work-precision sweeps: run a scene with every integrator over a ladder of steps (and the
// adaptive method over a ladder of tolerances), record error, force evaluations and wall
// time, estimate each method's observed order, and pick the cheapest setting that meets a
// tolerance. Scene-agnostic: a case (or a demo) supplies one callback that runs itself.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/integrator.h"

namespace opensim::analysis {

// One way to run a scene.
struct SolverSetting {
  sim::Integrator method = sim::Integrator::RK4;
  double step = 0.0;       // the fixed step; for the adaptive method, the interval each
                           // Simulation::step advances (a frame) inside which it adapts
  double tolerance = 0.0;  // > 0: Dopri5 adaptive with rtol = atol = tolerance; 0: fixed step
  bool adaptive() const { return tolerance > 0.0; }
  // "rk4", or "dopri5" (adaptive) / "dopri5-fixed"
  std::string label() const;
  // Applies the method, tolerance and adaptivity to a simulation's solver.
  void applyTo(sim::Solver& solver) const;
};

// What one run gave. A run that blew up (non-finite state, a step-size underflow, an error
// over the case's limit) has stable = false and error = +infinity.
struct RunResult {
  double error = std::numeric_limits<double>::infinity();
  long long evaluations = 0;  // force evaluations (sim::SolverStats::evaluations)
  double seconds = 0.0;       // wall time of the stepping alone
  bool stable = false;
  std::string note;  // why it is not stable, or why the method does not apply
};

// "Run this scene with this setting": the case's own error measure.
using RunFunction = std::function<RunResult(const SolverSetting&)>;

struct SweepPlan {
  std::vector<sim::Integrator> methods;  // empty: sim::allIntegrators()
  double coarsestStep = 0.01;            // fixed steps h0, h0/2, ..., h0/2^halvings
  int halvings = 8;
  // The adaptive method: tolerances coarsestTolerance * toleranceFactor^k, k = 0..halvings,
  // each advancing by adaptiveInterval per call (0: coarsestStep).
  double coarsestTolerance = 1e-3;
  double toleranceFactor = 0.1;
  double adaptiveInterval = 0.0;
  bool dopri5FixedToo = true;  // also sweep Dopri5 at fixed steps ("dopri5-fixed")
  // Each point is run again until its timed runs add up to minSeconds (at most
  // kMaxRepeats runs); the fastest run is its time (measure()).
  double minSeconds = 20e-3;
};

struct SweepPoint {
  std::string caseName;
  SolverSetting setting;
  RunResult result;
};

// Every setting of the plan, run in order (method by method, coarse to fine).
std::vector<SweepPoint> sweep(const std::string& caseName, const SweepPlan& plan,
                              const RunFunction& run);

// Times `run` on `setting`: runs it until the runs' timed seconds add up to minSeconds (or
// kMaxRepeats runs, or 50 minSeconds of wall time with the untimed setup) and keeps the
// fastest run's seconds, as SciML's work-precision diagrams do. Deterministic runs give the
// same error every time; only the first run's is kept.
inline constexpr int kMaxRepeats = 100000;
RunResult measure(const RunFunction& run, const SolverSetting& setting, double minSeconds);

// Observed order of one series (points of one label, as sweep() returns them): minus the
// least-squares slope of log(error) against log(evaluations) over the longest run of
// consecutive stable points with error in [floor, ceiling], each costing at least 1.2 times
// the one before (for a fixed step, the slope against the step). nullopt with fewer than 3
// such points (two cannot show that the error is on a straight line, i.e. asymptotic).
struct OrderEstimate {
  double order = 0.0;
  int points = 0;
  double fromStep = 0.0, toStep = 0.0;  // or tolerances, for the adaptive series
};
std::optional<OrderEstimate> observedOrder(std::span<const SweepPoint> series, double floor,
                                           double ceiling);

// The points of `all` with this case and label, in sweep order.
std::vector<SweepPoint> series(std::span<const SweepPoint> all, const std::string& caseName,
                               const std::string& label);
// Distinct labels in order of first appearance.
std::vector<std::string> labels(std::span<const SweepPoint> all, const std::string& caseName);

// The cheapest stable point (fewest evaluations; wall time breaks ties) whose error is at
// most `tolerance`; nullopt when none is.
enum class Cost { Evaluations, Seconds };
std::optional<SweepPoint> cheapestUnder(std::span<const SweepPoint> points, double tolerance,
                                        Cost cost = Cost::Evaluations);
// Sweeps and picks in one call: the per-demo choice of integrator and step.
std::optional<SweepPoint> chooseSolver(const std::string& caseName, const SweepPlan& plan,
                                       const RunFunction& run, double tolerance,
                                       Cost cost = Cost::Evaluations);

}  // namespace opensim::analysis
