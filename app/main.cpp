// The opensim program: list the demos, render them, compare images.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/accuracy_command.h"
#include "app/chunks.h"
#include "app/cli_numbers.h"
#include "app/compare_command.h"
#include "app/gallery.h"
#include "app/golden_stills.h"
#include "app/plan_command.h"
#include "app/plots.h"
#include "app/progress.h"
#include "app/render_job.h"
#include "app/runs_command.h"
#include "app/scene_commands.h"
#include "app/tiled_render.h"
#include "demos/demo.h"
#include "demos/solver_choice.h"
#include "opensim/version.h"
#include "render/context.h"
#include "render/interrupt.h"
#include "render/mp4_writer.h"
#include "scene/scene.h"

namespace od = opensim::demos;

namespace {

void printList() {
  std::printf("%-16s %-8s %s\n", "DEMO", "THESIS", "DESCRIPTION");
  for (const auto& d : od::registry()) {
    std::printf("%-16s %-8s %s\n", d.name.c_str(), d.section.empty() ? "-" : d.section.c_str(),
                d.description.c_str());
  }
}

void printParams(const std::string& name) {
  const auto& d = od::findDemo(name);
  std::printf("%s (thesis %s): %s\ndefault length %g s\n\n", d.name.c_str(), d.section.c_str(),
              d.description.c_str(), d.defaultSeconds);
  std::printf("%-14s %-10s %-32s %s\n", "PARAMETER", "DEFAULT", "ACCEPTED", "MEANING");
  for (const auto& p : d.params) {
    std::printf("%-14s %-10s %-32s %s\n", p.key.c_str(), p.defaultText().c_str(),
                p.rangeText().c_str(), p.help.c_str());
  }
  std::printf(
      "\nThe default integrator and dt are the cheapest that keep %s under %g\n"
      "(docs/accuracy/demos.md); --tolerance X picks them for another error, e.g. a\n"
      "looser, cheaper one:\n  opensim render %s --tolerance %g\n",
      d.accuracy.what.c_str(), d.accuracy.tolerance, d.name.c_str(), d.accuracy.tolerance * 10);
  std::printf("\nChange any with --set key=value, e.g.\n  opensim render %s --set %s=%s\n",
              d.name.c_str(), d.params.empty() ? "key" : d.params.front().key.c_str(),
              d.params.empty() ? "value" : d.params.front().defaultText().c_str());
}

void printListJson(const std::string& paramsOf) {
  nlohmann::json out;
  const auto demoJson = [](const od::DemoInfo& d) {
    nlohmann::json j{{"name", d.name},
                     {"title", d.title},
                     {"section", d.section},
                     {"description", d.description},
                     {"default_seconds", d.defaultSeconds}};
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : d.params) {
      nlohmann::json q{{"key", p.key}, {"default", p.defaultText()}, {"help", p.help}};
      if (p.kind == od::ParamSpec::Kind::Choice) {
        q["choices"] = p.choices;
      } else if (p.kind == od::ParamSpec::Kind::Text) {
        q["type"] = p.type;
      } else {
        q["min"] = p.min;
        q["max"] = p.max;
        q["integer"] = p.kind == od::ParamSpec::Kind::Integer;
      }
      params.push_back(q);
    }
    j["params"] = params;
    return j;
  };
  if (!paramsOf.empty()) {
    out = demoJson(od::findDemo(paramsOf));
  } else {
    out = nlohmann::json::array();
    for (const auto& d : od::registry()) out.push_back(demoJson(d));
  }
  std::printf("%s\n", out.dump(2).c_str());
}

std::vector<double> parseTimes(const std::string& list) {
  std::vector<double> times;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    try {
      size_t used = 0;
      times.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(times.back()) || times.back() < 0)
        throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw od::ParamError("--stills: '" + item + "' is not a time in seconds >= 0 (e.g. 0,2.5,8)");
    }
  }
  return times;
}

// `--tolerance visual`: the visual measure (demos/visual_measure.h) instead of a number.
constexpr double kVisualTolerance = -1;

// "--tolerance X": a finite number > 0 or "visual", or a ParamError naming the option and
// the value.
double parseTolerance(const std::string& text) {
  if (text == "visual") return kVisualTolerance;
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value) && value > 0) return value;
  } catch (const std::exception&) {
  }
  throw od::ParamError("--tolerance: expected a number > 0 (e.g. 1e-4) or visual, got '" + text +
                       "'");
}

std::string toleranceText(double tolerance) {
  if (tolerance == kVisualTolerance) return "visual";
  char text[32];
  std::snprintf(text, sizeof text, "%g", tolerance);
  return text;
}

// Why no setting met the tolerance: the lowest error reached, and with what.
std::string closestMiss(const od::SolverChoice& choice) {
  const od::SolverTrial* closest = nullptr;
  for (const auto& t : choice.trials)
    if (t.stable && (!closest || t.error < closest->error)) closest = &t;
  if (!closest) return "no setting ran to the end";
  char text[160];
  std::snprintf(text, sizeof text, "the lowest was %.3g (%s, %d sub-step%s a frame)",
                closest->error, std::string(opensim::sim::name(closest->method)).c_str(),
                closest->substeps, closest->substeps == 1 ? "" : "s");
  return text;
}

// Whether `--set` names the solver (then a scene's [solver] tolerance does not choose it).
bool setsSolver(const od::DemoInfo& d, const std::vector<std::string>& settings) {
  for (const std::string& s : od::settingsFor(d, settings)) {
    const std::string key = s.substr(0, s.find('='));
    for (const char* k : {"integrator", "dt", "substeps"})
      if (key == k || key == std::string("solver.") + k) return true;
  }
  return false;
}

// The --tolerance values: "X" for every demo, "NAME=X" for one (the demos' measures differ,
// so `render all` may want one each), then a scene's [solver] tolerance for a demo with none
// whose solver `--set` does not name. Returns the tolerance per demo being rendered; a demo
// with none keeps its default solver.
std::map<std::string, double> tolerancesFor(const std::vector<const od::DemoInfo*>& demos,
                                            const std::vector<std::string>& items,
                                            const std::vector<std::string>& settings) {
  std::map<std::string, double> out;
  std::optional<double> everyDemo;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      everyDemo = parseTolerance(item);
      continue;
    }
    const std::string name = item.substr(0, eq);
    const bool rendered = std::any_of(demos.begin(), demos.end(),
                                      [&](const od::DemoInfo* d) { return d->name == name; });
    if (!rendered) {
      od::findDemo(name);  // an unknown name: the error lists the valid ones
      throw od::ParamError("--tolerance " + item + ": " + name + " is not being rendered");
    }
    out[name] = parseTolerance(item.substr(eq + 1));
  }
  if (everyDemo)
    for (const od::DemoInfo* d : demos) out.emplace(d->name, *everyDemo);
  for (const od::DemoInfo* d : demos)
    if (d->accuracy.sceneTolerance > 0 && !setsSolver(*d, settings))
      out.emplace(d->name, d->accuracy.sceneTolerance);
  return out;
}

// --tolerance or a scene's [solver] tolerance: each demo's integrator and sub-steps, chosen by
// the same sweep as `opensim bench demos`, before anything is rendered. Every demo is swept,
// then any that no setting satisfies are named together.
void chooseSolvers(const std::vector<const od::DemoInfo*>& demos, od::RenderOptions& options,
                   const std::vector<std::string>& toleranceItems) {
  const auto tolerances = tolerancesFor(demos, toleranceItems, options.settings);
  if (tolerances.empty()) return;
  const od::Assets assets = od::Assets::locate();
  std::string missed;
  for (const od::DemoInfo* d : demos) {
    const auto given = tolerances.find(d->name);
    if (given == tolerances.end()) continue;
    const double tolerance = given->second;
    const double seconds = options.seconds.value_or(d->defaultSeconds);
    if (od::verbosity() != od::Verbosity::Quiet)
      std::fprintf(stderr,
                   "opensim: %s: trying each integrator at 1 to 64 sub-steps a frame "
                   "for tolerance %s ...\n",
                   d->name.c_str(), toleranceText(tolerance).c_str());
    od::ChoiceRequest request{tolerance, options.fps, seconds,
                              od::settingsFor(*d, options.settings)};
    request.visual = tolerance == kVisualTolerance;
    const auto choice = od::chooseSolver(*d, assets, request);
    std::printf("%s", od::choiceText(choice).c_str());
    std::fflush(stdout);  // the tables before any error or progress line on stderr
    if (choice.pick()) {
      options.demoSettings[d->name] = choice.assignments();
    } else {
      missed += "\n  " + d->name + " at " + toleranceText(tolerance) + " (" + choice.measure +
                "): " + closestMiss(choice);
    }
  }
  if (!missed.empty()) {
    throw od::ParamError("tolerance: no integrator within 64 sub-steps a frame meets it for" +
                         missed + "\nTry a larger tolerance, or leave these demos out");
  }
}

// The demos named on the command line ("all": every one); an unknown name throws.
std::vector<const od::DemoInfo*> selectDemos(const std::vector<std::string>& names) {
  std::vector<const od::DemoInfo*> demos;
  for (const auto& name : names) {
    if (name == "all") {
      for (const auto& d : od::registry()) demos.push_back(&d);
    } else {
      demos.push_back(&od::findDemo(name));
    }
  }
  return demos;
}

// `render --golden-stills`: the golden suite's stills, at its size and defaults only.
int runGoldenStills(const CLI::App& render, const std::vector<std::string>& names,
                    od::GoldenStillsOptions options) {
  for (const char* name :
       {"--width", "--height", "--fps", "--samples", "--seconds", "--set", "--show", "--stills",
        "--every-frame", "--export", "--plot", "--tolerance"})
    if (render.count(name))
      throw od::ParamError(std::string("--golden-stills renders the golden suite's stills (") +
                           std::to_string(od::kGoldenWidth) + "x" +
                           std::to_string(od::kGoldenHeight) +
                           ", default parameters, tests/golden/thresholds.txt): drop " + name);
  if (options.goldens.empty()) options.goldens = od::locateGoldens();
  od::writeGoldenStills(selectDemos(names), options);
  return 0;
}

int runRender(const std::vector<std::string>& names, od::RenderOptions options,
              const std::string& show, const std::string& stills,
              const std::vector<std::string>& tolerance) {
  if (!show.empty()) options.overlays = od::Overlays::parse(show);
  if (!stills.empty()) options.stillTimes = parseTimes(stills);
  const auto demos = selectDemos(names);
  od::checkSettings(demos, options.settings);  // bad input fails before anything is written
  if (options.video && (options.width % 2 || options.height % 2)) {
    throw od::ParamError("--width " + std::to_string(options.width) + " --height " +
                         std::to_string(options.height) +
                         ": an MP4 (yuv420p) needs an even width and height; use --no-video "
                         "for PNGs of any size");
  }
  if (options.stillTimes) {
    for (const od::DemoInfo* d : demos) {
      const double length = options.seconds.value_or(d->defaultSeconds);
      for (double t : *options.stillTimes)
        if (t > length + 0.5 / options.fps)
          throw od::ParamError("--stills " + od::shortNumber(t) + ": after the end of " + d->name +
                               "'s video (" + od::shortNumber(length) + " s)");
    }
  }
  od::PlotRecorder{options.plots};  // throws naming an unknown plot
  chooseSolvers(demos, options, tolerance);
  const auto results = od::wantsTiles(options) ? od::renderTiledDemos(demos, options)
                                               : od::renderDemos(demos, options);
  od::writeGallery(options.out);
  if (const int signal = opensim::render::interruptSignal()) {
    std::fprintf(stderr, "opensim: interrupted; the files of earlier renders are kept\n");
    return 128 + signal;
  }
  if (od::verbosity() == od::Verbosity::Quiet) {
    for (const auto& r : results)
      if (!r.error.empty()) return 1;
    return 0;
  }
  int failures = 0;
  double total = 0;
  std::printf("\n%-16s %7s %9s %8s\n", "DEMO", "FRAMES", "SECONDS", "FPS");
  for (const auto& r : results) {
    total += r.wallSeconds;
    if (!r.error.empty()) {
      ++failures;
      std::printf("%-16s FAILED: %s\n", r.name.c_str(), r.error.c_str());
      continue;
    }
    std::printf("%-16s %7d %9.2f %8.1f\n", r.name.c_str(), r.frames, r.wallSeconds,
                r.wallSeconds > 0 ? r.frames / r.wallSeconds : 0.0);
  }
  std::printf("%-16s %7s %9.2f\nindex page: %s\n", "total", "", total,
              (options.out / "index.html").c_str());
  return failures ? 1 : 0;
}

// `opensim --version`: release, source commit, and the GL backends (which one auto takes).
std::string versionText() {
  namespace r = opensim::render;
  std::string text = "opensim " OPENSIM_VERSION " (commit " OPENSIM_COMMIT ")\nGL backends:";
  for (r::GlBackend b : r::glBackends()) text += " " + std::string(r::glBackendName(b));
  try {
    r::OffscreenContext probe({16, 16, 1});
    text += "; auto uses " + std::string(r::glBackendName(probe.backend())) + " (" +
            probe.glRenderer() + ")";
  } catch (const std::exception& e) {
    text += std::string("; auto finds none that works: ") + e.what();
  }
  return text;
}

}  // namespace

// Every line of a message starts with "opensim: " (a scene's errors come one per line).
static void printError(const std::string& message) {
  std::istringstream lines(message);
  for (std::string line; std::getline(lines, line);)
    std::fprintf(stderr, "opensim: %s\n", line.c_str());
}

int main(int argc, char** argv) {
  opensim::render::keepFreedMemoryForEncoders();  // render/mp4_writer.h
  CLI::App app{"OpenSIM " OPENSIM_VERSION
               ": particle-system demos from the thesis, rendered off-screen"};
  app.set_version_flag("--version", versionText);
  app.require_subcommand(1);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Print errors only");
  app.add_flag("-v,--verbose", verbose, "Also say each file written");
  int exitCode = 0;

  auto* list = app.add_subcommand("list", "List the demos, or one demo's parameters");
  std::string paramsOf;
  bool listJson = false;
  list->add_option("--params", paramsOf, "Show the parameters of this demo");
  list->add_flag("--json", listJson, "Print JSON instead of a table");
  list->callback([&] {
    if (listJson) {
      printListJson(paramsOf);
    } else {
      paramsOf.empty() ? printList() : printParams(paramsOf);
    }
  });

  auto* render = app.add_subcommand("render", "Render demos to MP4 and PNG stills");
  std::vector<std::string> names;
  od::RenderOptions options;
  std::string show, stills;
  double seconds = 0;
  render->add_option("demos", names, "Demo names, or 'all'")->required();
  render->add_option("--out", options.out, "Output folder")->capture_default_str();
  render->add_option("--width", options.width, "Frame width (even for a video)")
      ->capture_default_str()
      ->check(od::numberIn(16, 8192, true));
  render->add_option("--height", options.height, "Frame height (even for a video)")
      ->capture_default_str()
      ->check(od::numberIn(16, 8192, true));
  render->add_option("--fps", options.fps, "Frames per second")
      ->capture_default_str()
      ->check(od::numberIn(1, 240, true));
  render->add_option("--seconds", seconds, "Length of each video (default: the demo's own)")
      ->check(od::numberIn(0.001, 3600.0));
  render->add_option("--samples", options.samples, "MSAA samples")
      ->capture_default_str()
      ->check(od::numberIn(1, 16, true));
  std::string quality = "final";  // render/quality.h
  render
      ->add_option("--quality", quality,
                   "final (the look the goldens pin) or draft (no MSAA, point sprites, "
                   "x264 ultrafast; the same simulation)")
      ->capture_default_str();
  // One value per occurrence (repeat the option), so `--set ks=1 rope` leaves rope a demo name.
  render->add_option("--set", options.settings, "Demo parameter, key=value (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  render->add_option("--show", show, "Overlays: velocities,forces,springs,field,all");
  render->add_option("--stills", stills, "Times (s) of PNG stills, comma-separated");
  render->add_flag("--every-frame", options.everyFrame, "Write a PNG of every frame");
  bool noVideo = false;
  render->add_flag("--no-video", noVideo, "Write PNGs only");
  render->add_option("--export", options.exportFormat, "Write each frame's particles: csv or ply")
      ->check(CLI::IsMember({"csv", "ply"}));
  render->add_option("--plot", options.plots,
                     "Plots of the physics, drawn under the picture and written as CSV and PNG: "
                     "energy,momentum,error,strain (those that apply to the scene)");
  render
      ->add_option("--sweep", options.sweeps,
                   "Render every combination side by side in one video: KEY=V1,V2,... "
                   "(repeatable), e.g. integrator=euler,rk4 or dt=1/30,1/120")
      ->allow_extra_args(false)
      ->take_all();
  render->add_option("--shaders", options.shaders, "Shader folder (default: located)");
  std::string gl = "auto";
  render
      ->add_option("--gl", gl,
                   "GL context: auto (the first that works: see --version), "
                   "egl or osmesa")
      ->capture_default_str();
  std::vector<std::string> tolerance;  // checked by parseTolerance: a bad value is named
  render
      ->add_option("--tolerance", tolerance,
                   "Choose each demo's integrator and sub-steps: the cheapest whose error "
                   "(the demo's own measure, see opensim list --params NAME) stays under X; "
                   "X for every demo, or NAME=X for one (repeatable); X = visual: the "
                   "cheapest whose frames a viewer cannot tell from the reference's (FLIP, "
                   "docs/accuracy/demos.md)")
      ->allow_extra_args(false)
      ->take_all();
  od::ChunkOptions chunks;  // --frames, --checkpoint-every, --resume (demos/chunks.h)
  od::addChunkOptions(*render, chunks);
  bool goldenStills = false;
  od::GoldenStillsOptions golden;
  render->add_flag("--golden-stills", goldenStills,
                   "Write only the stills the golden suite compares, into OUT/DEMO/ (for "
                   "opensim compare --goldens tests/golden OUT)");
  render->add_option("--goldens", golden.goldens,
                     "With --golden-stills: the folder of thresholds.txt (default: tests/golden)");
  render->callback([&] {
    // A scene's named tables by their singular too: `emitter.sparks.rate` is
    // `emitters.sparks.rate`.
    for (auto& s : options.settings) s = opensim::scene::canonicalAssignment(s);
    if (goldenStills) {
      golden.out = options.out;
      golden.shaders = options.shaders;
      golden.gl = opensim::render::parseGlBackend(gl);
      exitCode = runGoldenStills(*render, names, golden);
      return;
    }
    if (render->count("--goldens"))
      throw od::ParamError("--goldens " + golden.goldens.string() + " needs --golden-stills");
    if (seconds > 0) options.seconds = seconds;
    options.gl = opensim::render::parseGlBackend(gl);
    options.quality = opensim::render::parseQuality(quality);
    options.video = !noVideo;
    if (chunks.active()) {
      if (!stills.empty() || !tolerance.empty())
        throw od::ParamError("--frames: --stills and --tolerance are not for chunked renders");
      chooseSolvers(selectDemos(names), options, {});  // a scene's own tolerance: as one render
      exitCode = od::renderChunk(names, options, show, chunks);
      return;
    }
    exitCode = runRender(names, options, show, stills, tolerance);
  });

  od::addCompareCommand(app, [&](int code) { exitCode = code; });
  od::addSceneCommands(app, [&](int code) { exitCode = code; });
  od::addBenchCommand(app, [&](int code) { exitCode = code; });
  od::addRunsCommand(app, [&](int code) { exitCode = code; });
  od::addConcatCommand(app, [&](int code) { exitCode = code; });
  od::addPlanCommand(app, [&](int code) { exitCode = code; });

  // An unknown command is named as such (CLI11 would say "A subcommand is required").
  const auto known = [&](const char* name) {
    try {
      return app.get_subcommand(name) != nullptr;
    } catch (const CLI::OptionNotFound&) {
      return false;
    }
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::string commands;
    for (const auto* command : app.get_subcommands([](const CLI::App*) { return true; }))
      commands += (commands.empty() ? "" : ", ") + command->get_name();
    std::fprintf(stderr, "opensim: unknown command '%s'; expected one of %s (see opensim --help)\n",
                 argv[1], commands.c_str());
    return 2;
  }
  app.parse_complete_callback([&] {
    od::setVerbosity(quiet     ? od::Verbosity::Quiet
                     : verbose ? od::Verbosity::Verbose
                               : od::Verbosity::Normal);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fflush(stdout);
    std::fprintf(stderr, "opensim: %s\nopensim: see opensim --help, or opensim COMMAND --help\n",
                 e.what());
    return 2;
  } catch (const opensim::render::Interrupted& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "opensim: %s; the files of earlier renders are kept\n", e.what());
    return 128 + e.signalNumber();
  } catch (const std::exception& e) {
    std::fflush(stdout);
    printError(e.what());
    return 2;
  }
  return exitCode;
}
