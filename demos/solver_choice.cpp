#include "demos/solver_choice.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/files.h"
#include "demos/error_measures.h"
#include "demos/frame_source.h"
#include "demos/particle_demo.h"
#include "demos/visual_measure.h"

namespace opensim::demos {
namespace {

constexpr std::array<int, 12> kLadder{1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64};
// Rungs of the ladder without a 10% fall of the error before a method is given up.
constexpr int kFlatRungs = 4;
// The range of every demo's dt parameter (particle_demo.cpp's stepParam).
constexpr double kLargestStep = 1.0, kSmallestStep = 1e-6;
// A run whose error passes this has left the scene: stop it there.
constexpr double kStrayed = 1.0;

std::string stepText(double dt) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", dt);
  return buf;
}

std::vector<std::string> withSolver(std::vector<std::string> settings, sim::Integrator method,
                                    double dt) {
  settings.push_back("integrator=" + std::string(sim::name(method)));
  settings.push_back("dt=" + stepText(dt));
  return settings;
}

long long costOf(const sim::Simulation& sim) {
  const auto& s = sim.solver().stats();
  return s.evaluations + s.jacobians + s.linearIterations;
}

// The reference run: every frame's particle positions, and the scored frames' pictures
// for the visual measure.
struct Reference {
  std::vector<Eigen::Matrix3Xd> positions;
  std::vector<image::Image> pictures;  // by frame; empty where not scored
};

Reference referenceRun(const DemoInfo& info, const Assets& assets, const ChoiceRequest& r,
                       int frames, double simulatedFrame, SceneRenderer* renderer) {
  const double dt = simulatedFrame / info.accuracy.referenceSubsteps;
  auto demo = info.make(withSolver(r.settings, sim::Integrator::RK4, dt), assets);
  Reference out;
  out.positions.reserve(size_t(frames));
  out.positions.push_back(demo->particles().positions());
  if (renderer) out.pictures.resize(size_t(frames));
  for (int f = 1; f < frames; ++f) {
    demo->step(1.0 / r.fps);
    out.positions.push_back(demo->particles().positions());
    if (renderer && scoredFrame(f, frames)) out.pictures[size_t(f)] = renderer->render(info, *demo);
  }
  return out;
}

SolverTrial runTrial(const DemoInfo& info, const Assets& assets, const ChoiceRequest& r, int frames,
                     double simulatedFrame, sim::Integrator method, int substeps,
                     const Reference& reference, SceneRenderer* renderer) {
  SolverTrial t;
  t.method = method;
  t.substeps = substeps;
  t.dt = simulatedFrame / substeps;
  const ErrorMeasure& measure = info.accuracy;
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Demo> demo;
  try {
    demo = info.make(withSolver(r.settings, method, t.dt), assets);
    double worst = 0;
    for (int f = 1; f < frames; ++f) {
      demo->step(1.0 / r.fps);
      const double e = measure.atFrame(
          *demo, measure.needsReference ? &reference.positions[size_t(f)] : nullptr);
      if (!(e <= kStrayed)) {  // NaN too
        t.note = "left the scene at t = " + stepText(demo->time()) + " s";
        break;
      }
      worst = std::max(worst, e);
      if (renderer && scoredFrame(f, frames))
        t.flip.takeWorst(flipScore(reference.pictures[size_t(f)], renderer->render(info, *demo)));
    }
    if (t.note.empty()) {
      t.stable = true;
      t.ownError = worst;
      t.error = renderer ? t.flip.against(VisualBounds::standard()) : worst;
    }
  } catch (const ParamError&) {
    throw;  // the user's settings, not the solver: reported as such
  } catch (const std::exception& e) {
    // Blown up, a step-size underflow, a linear solve that did not converge: this setting
    // fails, the sweep goes on.
    t.note = e.what();
  }
  if (demo) t.cost = costOf(simulationOf(*demo, "chooseSolver"));
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

std::string visualMeasureText() {
  const VisualBounds b = VisualBounds::standard();
  char text[200];
  std::snprintf(text, sizeof text,
                "max over the scored frames of max(mean FLIP / %.3g, largest pixel FLIP / %.3g)",
                b.mean, b.worst);
  return text;
}

std::string solverText(const SolverTrial& t) {
  return std::string(sim::name(t.method)) + " x" + std::to_string(t.substeps) + " (dt " +
         analysis::number(t.dt, "%.4g") + ")";
}

// Where the two choices differ, and why, from the figures.
std::string differenceText(const SolverChoice& c, const DemoInfo& info) {
  const SolverTrial* v = c.pick();
  const auto& d = c.defaultTrial;
  if (!v || !d) return "";
  const VisualBounds b = VisualBounds::standard();
  if (v->method == d->method && v->substeps == d->substeps) return "the same";
  const std::string own = "its own error " + analysis::number(v->ownError);
  if (v->cost < d->cost)
    return "visual is cheaper: " + own +
           (v->ownError > info.accuracy.tolerance ? " misses" : " meets") +
           " the error tolerance " + analysis::number(info.accuracy.tolerance) +
           ", yet no scored frame differs visibly at " + std::to_string(kVisualWidth) + "x" +
           std::to_string(kVisualHeight);
  if (v->cost > d->cost)
    return "visual is dearer: the default's frames differ visibly (mean FLIP " +
           analysis::number(d->flip.mean) + ", largest pixel " + analysis::number(d->flip.worst) +
           (d->flip.worst > b.worst ? " over " : " within ") + analysis::number(b.worst) +
           ") though its own error meets the tolerance: a moving edge shifted by a fraction of a "
           "pixel is visible where 1e-3 of the scene is not";
  return "equal cost, another method: " + own;
}

// The first line of a trial's note, at most 60 characters, for the tables.
std::string shortNote(const SolverTrial& t) {
  std::string note = t.note.substr(0, t.note.find('\n'));
  if (note.size() > 60) note = note.substr(0, 57) + "...";
  return note.empty() ? note : "  " + note;
}

// Markdown table cells cannot hold a bare '|' (the measures write |E - E0|).
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

std::pair<sim::Integrator, double> defaultSolver(const DemoInfo& info) {
  sim::Integrator method = sim::Integrator::RK4;
  double dt = 0;
  for (const ParamSpec& p : info.params) {
    if (p.key == "integrator") method = sim::parseIntegrator(p.choices.at(0));
    if (p.key == "dt") dt = p.defaultValue;
  }
  return {method, dt};
}

std::span<const int> substepLadder() {
  return kLadder;
}

std::vector<std::string> SolverChoice::assignments() const {
  const SolverTrial* t = pick();
  return t ? withSolver({}, t->method, t->dt) : std::vector<std::string>{};
}

SolverChoice chooseSolver(const DemoInfo& info, const Assets& assets,
                          const ChoiceRequest& request) {
  ChoiceRequest r = request;
  if (r.visual) r.tolerance = 1;  // VisualBounds, normalised
  if (!(r.tolerance > 0) || !std::isfinite(r.tolerance))
    throw ParamError("--tolerance: expected a number > 0, got " + stepText(r.tolerance));
  for (const auto& s : r.settings) {
    const std::string key = s.substr(0, s.find('='));
    if (key == "integrator" || key == "dt")
      throw ParamError("--tolerance chooses " + info.name +
                       "'s integrator and dt itself: drop --set " + s);
  }
  if (!info.accuracy.atFrame) throw std::logic_error(info.name + " states no error measure");
  SolverChoice c;
  c.demo = info.name;
  c.measure = r.visual ? visualMeasureText() : info.accuracy.what;
  c.solverReason = info.accuracy.solverReason;
  c.request = r;
  const int frames = frameCount(r.seconds, r.fps);
  if (frames < 2)
    throw ParamError("--tolerance: " + info.name +
                     " must run at least two frames to measure an "
                     "error (--seconds of at least 2 / fps)");

  // Which methods apply, from the scene itself (implicit Euler needs forces it can linearise),
  // and how much simulated time a frame holds (a time-lapse demo steps more than 1 / fps).
  const auto probe = info.make(r.settings, assets);
  const auto& scene = simulationOf(*probe, "chooseSolver");
  const auto methods = sim::applicableIntegrators(scene.forces(), scene.particles().size());
  probe->step(1.0 / r.fps);
  const double simulatedFrame = probe->time();

  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<SceneRenderer> renderer;
  if (r.visual) renderer = std::make_unique<SceneRenderer>(assets);
  Reference reference;
  if (info.accuracy.needsReference || r.visual)
    reference = referenceRun(info, assets, r, frames, simulatedFrame, renderer.get());
  c.referenceSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  long long best = std::numeric_limits<long long>::max();
  for (sim::Integrator method : methods) {
    double lowest = std::numeric_limits<double>::infinity();
    int sinceLower = 0;
    for (int k : kLadder) {
      // Every step costs at least the method's own evaluations (an adaptive Dopri5 interval
      // at least one step of them): stop where even that cannot beat, or tie, the best.
      const long long floor = (long long)(frames - 1) * k * sim::forceEvaluationsPerStep(method);
      if (floor > best) break;
      const double dt = simulatedFrame / k;
      if (dt > kLargestStep) continue;  // the demo's dt parameter goes up to 1 s
      if (dt < kSmallestStep) break;
      c.trials.push_back(
          runTrial(info, assets, r, frames, simulatedFrame, method, k, reference, renderer.get()));
      SolverTrial& t = c.trials.back();
      if (!t.meets(r.tolerance)) {
        // Each rung is 1.33-2x finer, so even a first-order error falls 25% a rung. One that
        // has not fallen 10% below its lowest for kFlatRungs rungs has hit a floor the step
        // does not set (a grid, contacts): finer steps would only cost more.
        if (!t.stable) continue;
        if (t.error < 0.9 * lowest) {
          lowest = t.error;
          sinceLower = 0;
        } else if (++sinceLower >= kFlatRungs) {
          t.note = "error stopped falling with the step";
          break;
        }
        continue;
      }
      // At equal cost a clearly smaller error (half or less, and not both 0: identical frames)
      // wins, else the earlier, simpler method: errors at rounding level must not decide.
      const double chosenError = c.chosen ? c.trials[*c.chosen].error : 0;
      if (t.cost < best ||
          (t.cost == best && t.error < chosenError && 2 * t.error <= chosenError)) {
        best = t.cost;
        c.chosen = c.trials.size() - 1;
      }
      break;
    }
  }
  if (r.visual && r.settings.empty()) {
    const auto [method, dt] = defaultSolver(info);
    const int k = std::max(1, int(std::lround(simulatedFrame / dt)));
    c.defaultTrial =
        runTrial(info, assets, r, frames, simulatedFrame, method, k, reference, renderer.get());
  }
  return c;
}

std::string choiceText(const SolverChoice& c) {
  std::ostringstream out;
  char line[200];
  std::snprintf(line, sizeof line, "%s: %s <= %g over %g s at %d fps (reference %.1f s)\n",
                c.demo.c_str(), c.measure.c_str(), c.request.tolerance, c.request.seconds,
                c.request.fps, c.referenceSeconds);
  out << line;
  std::snprintf(line, sizeof line, "  %-17s %9s %10s %11s %12s %8s\n", "INTEGRATOR", "SUBSTEPS",
                "DT", "ERROR", "COST", "SECONDS");
  out << line;
  for (size_t i = 0; i < c.trials.size(); ++i) {
    const auto& t = c.trials[i];
    char error[32];
    if (t.stable)
      std::snprintf(error, sizeof error, "%.3g", t.error);
    else
      std::snprintf(error, sizeof error, "failed");
    std::snprintf(line, sizeof line, "  %-17s %9d %10.4g %11s %12lld %8.3f%s\n",
                  std::string(sim::name(t.method)).c_str(), t.substeps, t.dt, error, t.cost,
                  t.seconds, c.chosen == i ? "  <- chosen" : shortNote(t).c_str());
    out << line;
  }
  if (!c.chosen) out << "  no trial meets the tolerance\n";
  return out.str();
}

std::string choicesMarkdown(std::span<const SolverChoice> choices, const std::string& command) {
  std::ostringstream out;
  out << "# Each demo's solver, chosen by measurement\n\n"
      << "Regenerate with `" << command << "`.\n\n"
      << "Every integrator that applies to a demo runs over the demo's default length at 30 "
         "frames a second, at 1, 2, 3, 4, 6, 8, ... sub-steps a frame, scored with the demo's "
         "own error measure (stated in its file). A method stops at its first step that meets "
         "the tolerance, before a step that would cost more than the best so far, or when its "
         "error has not fallen 10% in 4 steps (a floor the step does not set). Cost is "
         "force evaluations over the run (implicit Euler adds its Jacobians and CG "
         "iterations). The reference is RK4 at 256 sub-steps a frame unless the demo says "
         "otherwise. The chosen row is each demo's default, and its file cites the row, unless "
         "the demo states why its default was chosen otherwise (then said in its section).\n";
  out << "\n| demo | error measure | tolerance | chosen | error | cost |\n"
      << "|---|---|---:|---|---:|---:|\n";
  for (const auto& c : choices) {
    const SolverTrial* t = c.pick();
    out << "| " << c.demo << " | " << cell(c.measure) << " | " << c.request.tolerance << " | ";
    if (t) {
      out << sim::name(t->method) << " x" << t->substeps << " (dt "
          << analysis::number(t->dt, "%.4g") << ") | " << analysis::number(t->error) << " | "
          << t->cost << " |\n";
    } else {
      out << "none meets it | | |\n";
    }
  }
  for (const auto& c : choices) {
    out << "\n## " << c.demo << "\n\n"
        << "Error: " << c.measure << ", tolerance " << c.request.tolerance << ", over "
        << c.request.seconds << " s.\n\n";
    if (!c.solverReason.empty())
      out << "Its default solver was not chosen by this sweep: " << c.solverReason << ".\n\n";
    out << "| row | integrator | sub-steps | dt (s) | error | cost | ms | |\n"
        << "|---|---|---:|---:|---:|---:|---:|---|\n";
    for (size_t i = 0; i < c.trials.size(); ++i) {
      const auto& t = c.trials[i];
      char row[256];
      std::snprintf(row, sizeof row, "| %s %s x%d | %s | %d | %.6g | %s | %lld | %.1f | %s |\n",
                    c.demo.c_str(), std::string(sim::name(t.method)).c_str(), t.substeps,
                    std::string(sim::name(t.method)).c_str(), t.substeps, t.dt,
                    t.stable ? analysis::number(t.error).c_str() : "failed", t.cost,
                    1e3 * t.seconds,
                    c.chosen == i                  ? "**chosen**"
                    : t.meets(c.request.tolerance) ? "meets"
                                                   : cell(shortNote(t)).c_str());
      out << row;
    }
    if (!c.chosen) out << "\nNo trial meets the tolerance.\n";
  }
  return out.str();
}

std::string visualMarkdown(std::span<const SolverChoice> choices, const std::string& command) {
  const VisualBounds b = VisualBounds::standard();
  std::ostringstream out;
  out << kVisualBegin << "\n## The visual measure\n\n"
      << "Regenerate with `" << command << "` (niced, on a loaded machine it takes a while).\n\n"
      << "The same sweep, scored by what a viewer sees: every " << kEveryNthFrame
      << "th frame and the last of a run and of the reference run, rendered at " << kVisualWidth
      << "x" << kVisualHeight
      << " with 4x MSAA and the demo's default overlays, without the "
         "title (its solver line differs on purpose), compared with LDR-FLIP at the paper's "
         "viewer (0.7 m from a 0.7 m wide 4K monitor). A run is indistinguishable from the "
         "reference when on every scored frame the **mean FLIP is at most "
      << analysis::number(b.mean) << "** and **no pixel's FLIP exceeds "
      << analysis::number(b.worst)
      << "** (one just-noticeable difference: two flat patches a HyAB distance 2.3 apart; the "
         "mean bound is one such pixel in twenty). The error column is max(mean / "
      << analysis::number(b.mean) << ", largest / " << analysis::number(b.worst)
      << "), at most 1 to pass; the cheapest that passes is the visual choice, which `opensim "
         "render --tolerance visual` runs. The error-measure choice (above) is each demo's "
         "default.\n\n"
      << "| demo | error-measure choice | its FLIP mean / largest | visual choice | FLIP mean / "
         "largest | own error | cost (visual / default) | where they differ, and why |\n"
      << "|---|---|---|---|---|---:|---|---|\n";
  for (const auto& c : choices) {
    const SolverTrial* v = c.pick();
    const auto& d = c.defaultTrial;
    const auto flip = [](const SolverTrial& t) {
      return t.stable ? analysis::number(t.flip.mean) + " / " + analysis::number(t.flip.worst)
                      : std::string("failed");
    };
    out << "| " << c.demo << " | " << (d ? solverText(*d) : "") << " | " << (d ? flip(*d) : "")
        << " | " << (v ? solverText(*v) : "none within 64 sub-steps") << " | "
        << (v ? flip(*v) : "") << " | " << (v ? analysis::number(v->ownError) : "") << " | "
        << (v ? std::to_string(v->cost) : "-") << " / " << (d ? std::to_string(d->cost) : "-")
        << " | " << cell(differenceText(c, findDemo(c.demo))) << " |\n";
  }
  for (const auto& c : choices) {
    out << "\n### " << c.demo << ", visual\n\n"
        << "| row | sub-steps | FLIP mean | largest | score | own error | cost | |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---|\n";
    for (size_t i = 0; i < c.trials.size(); ++i) {
      const auto& t = c.trials[i];
      out << "| " << c.demo << " visual " << sim::name(t.method) << " x" << t.substeps << " | "
          << t.substeps << " | " << (t.stable ? analysis::number(t.flip.mean) : "failed") << " | "
          << (t.stable ? analysis::number(t.flip.worst) : "") << " | "
          << (t.stable ? analysis::number(t.error) : "") << " | "
          << (t.stable ? analysis::number(t.ownError) : "") << " | " << t.cost << " | "
          << (c.chosen == i ? "**chosen**"
              : t.meets(1)  ? "passes"
                            : cell(shortNote(t)))
          << " |\n";
    }
  }
  out << kVisualEnd << "\n";
  return out.str();
}

std::string visualCsv(std::span<const SolverChoice> choices) {
  std::ostringstream out;
  out << "demo,integrator,substeps,dt,flip_mean,flip_largest,score,own_error,cost,seconds,stable,"
         "passes,chosen,default\n";
  for (const auto& c : choices) {
    const auto row = [&](const SolverTrial& t, bool chosen, bool isDefault) {
      out << c.demo << ',' << sim::name(t.method) << ',' << t.substeps << ',' << stepText(t.dt)
          << ',' << stepText(t.flip.mean) << ',' << stepText(t.flip.worst) << ','
          << (t.stable ? stepText(t.error) : "inf") << ','
          << (t.stable ? stepText(t.ownError) : "inf") << ',' << t.cost << ',' << t.seconds << ','
          << t.stable << ',' << t.meets(1) << ',' << chosen << ',' << isDefault << '\n';
    };
    for (size_t i = 0; i < c.trials.size(); ++i) row(c.trials[i], c.chosen == i, false);
    if (c.defaultTrial) row(*c.defaultTrial, false, true);
  }
  return out.str();
}

std::string visualSection(const std::string& text) {
  const auto begin = text.find(kVisualBegin);
  const auto end = text.find(kVisualEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return "";
  return text.substr(begin, end + std::string(kVisualEnd).size() + 1 - begin);
}

std::string withVisualSection(const std::string& text, const std::string& section) {
  const std::string old = visualSection(text);
  if (old.empty()) return text + (text.empty() || text.back() == '\n' ? "\n" : "\n\n") + section;
  std::string out = text;
  out.replace(text.find(kVisualBegin), old.size(), section);
  return out;
}

std::string choicesCsv(std::span<const SolverChoice> choices) {
  std::ostringstream out;
  out << "demo,integrator,substeps,dt,error,cost,seconds,stable,meets,chosen,tolerance\n";
  for (const auto& c : choices) {
    for (size_t i = 0; i < c.trials.size(); ++i) {
      const auto& t = c.trials[i];
      out << c.demo << ',' << sim::name(t.method) << ',' << t.substeps << ',' << stepText(t.dt)
          << ',' << (t.stable ? stepText(t.error) : "inf") << ',' << t.cost << ',' << t.seconds
          << ',' << t.stable << ',' << t.meets(c.request.tolerance) << ',' << (c.chosen == i) << ','
          << c.request.tolerance << '\n';
    }
  }
  return out.str();
}

}  // namespace opensim::demos
