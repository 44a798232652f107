#include "demos/scene_demo.h"

#include <climits>
#include <cstdio>
#include <cstdlib>

#include "demos/ballistic_measure.h"
#include "demos/checkpoint.h"
#include "demos/error_measures.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

// The solver parameters ParticleDemo starts from; the scene's replace them.
Params startingSolver() {
  return Params::resolve("scene", {integratorParam(sim::Integrator::RK4), stepParam(1.0 / 30)}, {});
}

int toInt(double v) {
  return int(std::clamp(v, double(INT_MIN), double(INT_MAX)));
}

// What `opensim list --params` shows and --set accepts.
std::vector<ParamSpec> paramsOf(const scene::Scene& s) {
  std::vector<ParamSpec> out;
  for (const auto& p : s.params) {
    if (!p.choices.empty()) {  // a word parameter: its word first
      std::vector<std::string> words{p.word};
      for (const auto& w : p.choices)
        if (w != p.word) words.push_back(w);
      out.push_back(choice(p.name, words, p.help));
      continue;
    }
    out.push_back(p.integer ? integer(p.name, toInt(p.value), toInt(p.min), toInt(p.max), p.help)
                            : real(p.name, p.value, p.min, p.max, p.help));
  }
  out.push_back(integratorParam(sim::parseIntegrator(s.integrator)));
  out.push_back(stepParam(s.dt));
  for (const auto& k : s.keys) {
    if (k.dotted.starts_with("params.") || k.dotted == "solver.integrator" ||
        k.dotted == "solver.dt" || k.dotted.ends_with(".kind") || k.dotted == "include")
      continue;
    using scene::Type;
    const auto& spec = k.spec;
    const bool keyframed = k.value == "keyframes";  // a number given as keyframes
    if (spec.type == Type::Number && !keyframed) {
      out.push_back(real(k.dotted, std::stod(k.value), spec.min, spec.max, spec.help));
    } else if (spec.type == Type::Integer && !keyframed) {
      out.push_back(integer(k.dotted, toInt(std::stod(k.value)), toInt(spec.min), toInt(spec.max),
                            spec.help));
    } else if (spec.type == Type::Choice) {
      std::vector<std::string> choices{k.value};
      for (const auto& c : spec.choices)
        if (c != k.value) choices.push_back(c);
      out.push_back(choice(k.dotted, choices, spec.help));
    } else if (spec.type == Type::Bool) {
      out.push_back(choice(k.dotted, {k.value, k.value == "true" ? "false" : "true"}, spec.help));
    } else {  // vectors, colours, strings, lists: TOML, checked when the scene is built
      out.push_back(text(k.dotted, k.value, scene::typeName(spec.type), spec.help));
    }
  }
  return out;
}

ErrorMeasure measureOf(const scene::Scene& s) {
  ErrorMeasure m;
  const SceneSize size = [](const Demo& run) {
    return static_cast<const SceneDemo&>(run).scene().look.size;
  };
  if (s.accuracy.measure == "rms-radius") {
    m = rmsRadiusFromReference(s.accuracy.tolerance);
  } else if (s.accuracy.measure == "extent") {
    m = extentAgainstReference(s.accuracy.tolerance);
  } else if (s.accuracy.measure == "ballistic") {
    m = ballisticFromBirth(s.accuracy.sizeName, s.accuracy.tolerance);
  } else if (s.accuracy.measure == "energy-and-deviation") {
    m = energyAndDeviation(
        s.accuracy.sizeName,
        [](const Demo& run) { return static_cast<const SceneDemo&>(run).energyDrift(); }, size,
        s.accuracy.tolerance);
  } else if (s.accuracy.measure == "mean-radius") {
    m = meanRadiusFromReference(s.accuracy.sizeName, size, s.accuracy.tolerance);
  } else {
    m = deviationFromReference(
        s.accuracy.sizeName,
        [](const Demo& run) { return static_cast<const SceneDemo&>(run).scene().look.size; },
        s.accuracy.tolerance);
  }
  m.solverReason = s.solverReason;
  m.sceneTolerance = s.solverTolerance;
  m.referenceSubsteps = s.accuracy.referenceSubsteps;
  return m;
}

}  // namespace

SceneDemo::SceneDemo(const scene::SceneSource& source, const Assets& assets)
    : ParticleDemo(startingSolver()), scene_(source.build(sim_, assets.root())) {
  maxDt_ = scene_.dt;
  // The scene's own values (after --set), not the starting solver's, for the divergence message.
  char text[64];
  parameters_.clear();
  for (const auto& p : scene_.params) {
    if (p.choices.empty())
      std::snprintf(text, sizeof text, "%s=%g, ", p.name.c_str(), p.value);
    else
      std::snprintf(text, sizeof text, "%s=%s, ", p.name.c_str(), p.word.c_str());
    parameters_ += text;
  }
  std::snprintf(text, sizeof text, "dt=%g", scene_.dt);
  parameters_ += "integrator=" + scene_.integrator + ", " + text;
  timeline();  // events at time 0
  for (const auto& set : scene_.sets)
    if (set.style == "trails") historyFrames_ = std::max(historyFrames_, size_t(set.trail));
  if (historyFrames_ > 0) history_.push_back(sim_.particles().positions().cast<float>());
  startPositions_ = sim_.particles().positions();
  startVelocities_ = sim_.particles().velocities();
  if (scene_.accuracy.measure == "energy-and-deviation")  // pairwise forces: O(n^2), once
    startEnergy_ = sim_.kineticEnergy() + sim_.potentialEnergy();
}

void SceneDemo::step(double frameSeconds) {
  // A time-lapse steps more simulated time per frame (exactly the frame when it is 1).
  const double seconds = frameSeconds * scene_.timelapse;
  if (scene_.substeps > 0) maxDt_ = seconds / scene_.substeps;
  ParticleDemo::step(seconds);
  if (historyFrames_ == 0) return;
  history_.push_back(sim_.particles().positions().cast<float>());
  if (history_.size() > historyFrames_) history_.pop_front();
}

double SceneDemo::energyDrift() const {
  for (const auto& merge : scene_.merges)
    if (merge->any()) return 0;
  const double e = sim_.kineticEnergy() + sim_.potentialEnergy();
  return std::abs(e - startEnergy_) / std::max(std::abs(startEnergy_), 1e-300);
}

std::string SceneDemo::solverLabel() const {
  if (scene_.timelapse == 1) return ParticleDemo::solverLabel();
  char text[64];
  std::snprintf(text, sizeof text, ", time-lapse x%g", scene_.timelapse);
  return ParticleDemo::solverLabel() + text;
}

void SceneDemo::afterStep(double dt) {
  for (const auto& e : scene_.emitters) e->update(sim_.particles(), dt);
  timeline();
}

void SceneDemo::timeline() {
  const double t = sim_.time();
  for (const auto& apply : scene_.animations) apply(t);
  // The earliest due event first (at one time: the order written), until none is due; a
  // repeating one comes due again `every` seconds later. A hair of slack: n steps of 1/30
  // add up to a little under n/30.
  for (;;) {
    scene::TimedEvent* due = nullptr;
    for (auto& e : scene_.events)
      if (!e.done && e.time <= t + 1e-9 && (!due || e.time < due->time)) due = &e;
    if (!due) return;
    due->fire(sim_.particles());
    due->last = t;
    if (due->every > 0)
      due->time += due->every;
    else
      due->done = true;
  }
}

void SceneDemo::draw(DrawContext& context) const {
  const View view = findView(scene_.look.view);
  if (!view) throw std::logic_error("no view '" + scene_.look.view + "'");
  view(*this, context);
}

DemoInfo sceneDemoInfo(const fs::path& file) {
  try {
    const auto source = scene::SceneSource::read(file);
    sim::Simulation probe;
    const scene::Scene s = source.build(probe, Assets::locate().root());
    DemoInfo d;
    d.name = source.name();
    d.title = s.title;
    d.description = s.description;
    d.section = s.section;
    d.defaultSeconds = s.length;
    d.stillTimes = s.stills;
    d.defaultOverlays = s.overlays;
    d.params = paramsOf(s);
    d.accuracy = measureOf(s);
    d.file = fs::weakly_canonical(file);
    // Each run reads the file again (a millisecond; toml++ trees do not copy their places).
    d.createFromSettings = [file = d.file](const std::vector<std::string>& settings,
                                           const Assets& assets) {
      try {
        auto changed = scene::SceneSource::read(file);
        changed.set(settings);
        return std::make_unique<SceneDemo>(changed, assets);
      } catch (const scene::SceneError& e) {
        throw ParamError(e.what());
      }
    };
    d.create = [make = d.createFromSettings](const Params&, const Assets& assets) {
      return make({}, assets);
    };
    return d;
  } catch (const scene::SceneError& e) {
    throw ParamError(e.what());
  }
}

fs::path locateScenes() {
  return locateDataFolder("scenes", "OPENSIM_SCENES_BUILTIN", "rope.toml");
}

}  // namespace opensim::demos
