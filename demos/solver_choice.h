// A demo's solver, chosen by measurement (issues 6 and 15): every integrator that applies to the
// scene, at 1, 2, 3, 4, 6, 8, ... sub-steps a frame, runs over the demo's length and is scored
// with the demo's own ErrorMeasure (demo.h); the cheapest that meets the tolerance wins.
// Cost is counted in force evaluations (plus implicit Euler's Jacobians and conjugate-gradient
// iterations, each about one evaluation of a spring force), so the choice is the same on
// every machine; wall time is recorded beside it. `opensim bench demos` writes every demo's
// table to docs/accuracy/demos.md; `opensim render --tolerance X` runs the same choice. The
// visual measure (ChoiceRequest::visual) scores the rendered frames instead.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "demos/demo.h"
#include "demos/visual_measure.h"
#include "sim/integrator.h"

namespace opensim::demos {

// The demo's default integrator and dt: the error measure's choice (docs/accuracy/demos.md).
std::pair<sim::Integrator, double> defaultSolver(const DemoInfo& demo);

// Sub-steps a frame that are tried, coarse to fine.
std::span<const int> substepLadder();

struct SolverTrial {
  sim::Integrator method = sim::Integrator::RK4;
  int substeps = 1;  // per frame: dt = (simulated time of a frame) / substeps
  double dt = 0;
  double error = std::numeric_limits<double>::infinity();
  long long cost = 0;  // force-evaluation equivalents over the run
  double seconds = 0;  // wall time of the run
  bool stable = false;
  std::string note;  // why it is not stable
  // The visual measure (request.visual): error is flip.against(VisualBounds::standard()),
  // and ownError the demo's own measure over the same run.
  FlipScore flip;
  double ownError = std::numeric_limits<double>::infinity();
  bool meets(double tolerance) const { return stable && error <= tolerance; }
};

struct ChoiceRequest {
  double tolerance = 1e-3;
  int fps = 30;
  double seconds = 10;
  std::vector<std::string> settings;  // the demo's other --set values (not integrator or dt)
  // Score by the visual measure (demos/visual_measure.h) instead of the demo's own error:
  // the tolerance is then 1 (VisualBounds, normalised).
  bool visual = false;
};

struct SolverChoice {
  std::string demo, measure;
  std::string solverReason;  // the demo's ErrorMeasure::solverReason: its default is not the pick
  ChoiceRequest request;
  // Method by method (sim::allIntegrators order), coarse to fine. A method stops at the first
  // step that meets the tolerance, before a step that would cost more than the best so far,
  // or when its error has not fallen 10% below its lowest for 4 steps (a floor the step does
  // not set: a grid, contacts). Steps outside the dt parameter's [1e-6, 1] are skipped.
  std::vector<SolverTrial> trials;
  std::optional<size_t> chosen;  // into trials; none when no trial meets the tolerance
  double referenceSeconds = 0;
  // The visual measure: the demo's default solver (the error measure's choice), scored the
  // same way, for the comparison.
  std::optional<SolverTrial> defaultTrial;

  const SolverTrial* pick() const { return chosen ? &trials[*chosen] : nullptr; }
  // "integrator=<name>", "dt=<step>": the assignments that select the pick.
  std::vector<std::string> assignments() const;
};

// Runs the sweep. Throws ParamError when request.settings set integrator or dt (the choice is
// the tolerance's to make), a setting is invalid, the tolerance is not a number > 0, or the
// run is shorter than two frames. A setting that fails (blows up, a step-size underflow, an
// implicit solve that does not converge) is a row with stable = false and its note.
SolverChoice chooseSolver(const DemoInfo& demo, const Assets& assets, const ChoiceRequest& request);

// A fixed-width table of the trials and the pick, for the terminal.
std::string choiceText(const SolverChoice& choice);
// The report: a summary, then one Markdown section per demo whose rows are named
// "<demo> <integrator> x<substeps>" so demo files can cite them; and the same rows as CSV.
std::string choicesMarkdown(std::span<const SolverChoice> choices, const std::string& command);
std::string choicesCsv(std::span<const SolverChoice> choices);
// The visual measure's section of demos.md (between kVisualBegin and kVisualEnd): each
// demo's visual choice beside its error-measure choice, where they differ and why, then the
// trials; and its CSV.
std::string visualMarkdown(std::span<const SolverChoice> choices, const std::string& command);
std::string visualCsv(std::span<const SolverChoice> choices);
inline constexpr const char* kVisualBegin = "<!-- visual measure: begin -->";
inline constexpr const char* kVisualEnd = "<!-- visual measure: end -->";
// `text` with its section between kVisualBegin and kVisualEnd (markers included) replaced by
// `section`, or with `section` appended when it has none.
std::string withVisualSection(const std::string& text, const std::string& section);
// The section of `text` between the markers (markers included), or "" when it has none.
std::string visualSection(const std::string& text);

}  // namespace opensim::demos
