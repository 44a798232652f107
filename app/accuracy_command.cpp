#include "app/accuracy_command.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/files.h"
#include "analysis/report.h"
#include "demos/demo.h"
#include "demos/energy_drift.h"
#include "demos/solver_choice.h"
#include "sim/integrator.h"

namespace opensim::demos {

namespace {

std::string methodName(sim::Integrator method) {
  return std::string(sim::name(method));
}

// `bench accuracy --json`: what the command prints (orders), the stability limits, and where
// the full report went. Non-finite figures are null.
nlohmann::json reportJson(const analysis::Report& report, const std::filesystem::path& page) {
  nlohmann::json orders = nlohmann::json::array(), stability = nlohmann::json::array();
  for (const auto& o : report.orders) {
    nlohmann::json j{{"case", o.caseName}, {"label", o.label}, {"theory", o.theory}};
    j["observed"] = o.observed ? nlohmann::json(o.observed->order) : nlohmann::json();
    if (o.observed) j["points"] = o.observed->points;
    orders.push_back(j);
  }
  for (const auto& s : report.stability)
    stability.push_back({{"method", methodName(s.method)},
                         {"zeta", s.zeta},
                         {"theory", s.theory},
                         {"measured", s.measured}});
  return {{"quick", report.quick},  {"seconds", report.seconds}, {"orders", orders},
          {"stability", stability}, {"report", page.string()},   {"exit_code", 0}};
}

nlohmann::json trialJson(const SolverTrial& t) {
  nlohmann::json j{{"integrator", methodName(t.method)},
                   {"substeps", t.substeps},
                   {"dt", t.dt},
                   {"error", t.error},  // infinity (never run) becomes null
                   {"cost", t.cost},
                   {"seconds", t.seconds},
                   {"stable", t.stable}};
  if (!t.note.empty()) j["note"] = t.note;
  return j;
}

// `bench demos --json`: each demo's sweep and pick, and where demos.md went.
nlohmann::json choicesJson(const std::vector<SolverChoice>& choices,
                           const std::filesystem::path& page) {
  nlohmann::json demos = nlohmann::json::array();
  for (const SolverChoice& c : choices) {
    nlohmann::json trials = nlohmann::json::array();
    for (const SolverTrial& t : c.trials) trials.push_back(trialJson(t));
    demos.push_back({{"demo", c.demo},
                     {"measure", c.measure},
                     {"tolerance", c.request.tolerance},
                     {"fps", c.request.fps},
                     {"seconds", c.request.seconds},
                     {"reference_seconds", c.referenceSeconds},
                     {"chosen", c.pick() ? trialJson(*c.pick()) : nlohmann::json()},
                     {"trials", trials}});
  }
  return {{"demos", demos}, {"report", page.string()}, {"exit_code", 0}};
}

}  // namespace

std::filesystem::path defaultAccuracyFolder() {
  return locateDataFolder("docs", nullptr, "accuracy") / "accuracy";  // the source tree's
}

int runAccuracyBench(const AccuracyCommandArgs& args, std::ostream& out, std::ostream& err) {
  const std::filesystem::path folder = args.out.empty() ? defaultAccuracyFolder() : args.out;
  try {
    // Fail before the long run, not after it.
    std::filesystem::create_directories(folder);
    if (!analysis::gnuplotAvailable()) {
      err << "opensim bench accuracy: gnuplot was not found on the PATH; it draws the "
             "work-precision plots. Install it (Debian: apt-get install gnuplot-nox, in "
             "scripts/install-deps.sh) and run again\n";
      return 2;
    }
    const analysis::Report report = analysis::runReport(args.quick, args.json ? nullptr : &out);
    analysis::writeReport(report, folder,
                          std::string("opensim bench accuracy") + (args.quick ? " --quick" : ""));
    if (args.json) {
      out << reportJson(report, folder / "README.md").dump(2) << "\n";
      return 0;
    }
    out << "\nObserved orders (minus the log-log slope of error against work):\n"
        << analysis::ordersText(report);
    out << "report: " << (folder / "README.md").string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "opensim bench accuracy: " << e.what() << "\n";
    return 2;
  }
}

namespace {

// The file's text, or "" when it cannot be read (not written yet).
std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The demos named (every demo when none is); an unknown name throws ParamError.
std::vector<const DemoInfo*> demosNamed(const std::vector<std::string>& names) {
  std::vector<const DemoInfo*> demos;
  if (names.empty()) {
    for (const auto& d : registry()) demos.push_back(&d);
  } else {
    for (const auto& name : names) demos.push_back(&findDemo(name));
  }
  return demos;
}

}  // namespace

int runDemoSolverBench(const DemoSolverArgs& args, std::ostream& out, std::ostream& err) {
  const std::filesystem::path folder = args.out.empty() ? defaultAccuracyFolder() : args.out;
  try {
    const std::vector<const DemoInfo*> demos = demosNamed(args.names);
    std::filesystem::create_directories(folder);
    if (args.measure != "error" && args.measure != "visual")
      throw ParamError("--measure: expected error or visual, got '" + args.measure + "'");
    const bool visual = args.measure == "visual";
    const Assets assets = Assets::locate();
    std::vector<SolverChoice> choices;
    for (const DemoInfo* d : demos) {
      ChoiceRequest request{d->accuracy.tolerance, 30, d->defaultSeconds, {}};
      request.visual = visual;
      choices.push_back(chooseSolver(*d, assets, request));
      if (!args.json) out << choiceText(choices.back()) << std::flush;
    }
    const std::string command =
        std::string("opensim bench demos") + (visual ? " --measure visual" : "");
    const std::string before = readText(folder / "demos.md");
    if (visual) {
      analysis::writeFileAtomic(folder / "demos.md",
                                withVisualSection(before, visualMarkdown(choices, command)));
      analysis::writeFileAtomic(folder / "visual.csv", visualCsv(choices));
    } else {
      const std::string kept = visualSection(before);
      analysis::writeFileAtomic(folder / "demos.md", choicesMarkdown(choices, command) +
                                                         (kept.empty() ? "" : "\n" + kept));
      analysis::writeFileAtomic(folder / "demos.csv", choicesCsv(choices));
    }
    if (args.json)
      out << choicesJson(choices, folder / "demos.md").dump(2) << "\n";
    else
      out << "report: " << (folder / "demos.md").string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "opensim bench demos: " << e.what() << "\n";
    return 2;
  }
}

int runEnergyBench(const DemoSolverArgs& args, std::ostream& out, std::ostream& err) {
  const std::filesystem::path folder = args.out.empty() ? defaultAccuracyFolder() : args.out;
  try {
    if (!analysis::gnuplotAvailable()) {
      err << "opensim bench energy: gnuplot was not found on the PATH; it draws the energy "
             "plots. Install it (Debian: apt-get install gnuplot-nox) and run again\n";
      return 2;
    }
    std::filesystem::create_directories(folder / "energy");
    const Assets assets = Assets::locate();
    std::vector<EnergyDrift> drifts;
    for (const DemoInfo* d : demosNamed(args.names)) {
      auto drift = energyDrift(*d, assets, 30);
      if (!drift) {
        out << d->name << ": no force with a potential, skipped\n";
        continue;
      }
      analysis::writeFileAtomic(folder / "energy" / (d->name + ".csv"), energyCsv(*drift));
      plotEnergy(*drift, folder);
      for (const auto& r : drift->runs)
        out << d->name << ": " << r.label << ": energy change "
            << analysis::number(EnergyDrift::relativeChange(r)) << "\n";
      out << std::flush;
      drifts.push_back(std::move(*drift));
    }
    analysis::writeFileAtomic(folder / "energy.md", energyMarkdown(drifts, "opensim bench energy"));
    out << "report: " << (folder / "energy.md").string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "opensim bench energy: " << e.what() << "\n";
    return 2;
  }
}

void addBenchCommand(CLI::App& app, std::function<void(int)> setExit) {
  CLI::App* bench = nullptr;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "bench") bench = sub;
  if (!bench) {
    bench = app.add_subcommand("bench", "Measurements of the library itself");
    bench->require_subcommand(1);
  }
  auto args = std::make_shared<AccuracyCommandArgs>();
  CLI::App* accuracy = bench->add_subcommand(
      "accuracy",
      "Work-precision report: every integrator on the hard cases (Kepler e = 0.9, Arenstorf, "
      "springs, stiff rope and cloth, Rutherford, tunnelling), error against force "
      "evaluations and time, observed orders, stability limits; CSV, Markdown and PNG plots");
  accuracy->add_option("--out", args->out,
                       "Output folder (default: the source tree's docs/accuracy)");
  accuracy->add_flag("--quick", args->quick, "Fewer steps and shorter runs (a smoke run)");
  accuracy->add_flag("--json", args->json, "Print the orders and stability limits as JSON");
  accuracy->callback([args, setExit] { setExit(runAccuracyBench(*args, std::cout, std::cerr)); });

  auto demoArgs = std::make_shared<DemoSolverArgs>();
  CLI::App* demos = bench->add_subcommand(
      "demos",
      "Each demo's solver by measurement: every integrator at 1, 2, 3, 4, 6, ... sub-steps a "
      "frame, scored with the demo's own error measure; writes demos.md and demos.csv");
  demos->add_option("names", demoArgs->names, "Demos (default: all)");
  demos->add_option("--out", demoArgs->out,
                    "Output folder (default: the source tree's docs/accuracy)");
  demos->add_option("--measure", demoArgs->measure,
                    "error: each demo's own error measure (default); visual: the FLIP of its "
                    "rendered frames against the reference run's (demos.md's visual section, "
                    "visual.csv)");
  demos->add_flag("--json", demoArgs->json, "Print each demo's trials and pick as JSON");
  demos->callback(
      [demoArgs, setExit] { setExit(runDemoSolverBench(*demoArgs, std::cout, std::cerr)); });

  auto energyArgs = std::make_shared<DemoSolverArgs>();
  CLI::App* energy = bench->add_subcommand(
      "energy",
      "Each demo's total energy against time (where its forces have a potential) for its "
      "default solver, the methods just cheaper and dearer, and the reference; writes "
      "energy.md, energy/<demo>.csv and plots/energy-<demo>.png");
  energy->add_option("names", energyArgs->names, "Demos (default: all)");
  energy->add_option("--out", energyArgs->out,
                     "Output folder (default: the source tree's docs/accuracy)");
  energy->callback(
      [energyArgs, setExit] { setExit(runEnergyBench(*energyArgs, std::cout, std::cerr)); });
}

}  // namespace opensim::demos
