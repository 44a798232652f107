#include "app/accuracy_command.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <memory>

#include "analysis/files.h"
#include "analysis/report.h"
#include "demos/demo.h"
#include "demos/solver_choice.h"

namespace opensim::demos {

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
    const analysis::Report report = analysis::runReport(args.quick, &out);
    out << "\nObserved orders (minus the log-log slope of error against work):\n"
        << analysis::ordersText(report);
    analysis::writeReport(report, folder,
                          std::string("opensim bench accuracy") + (args.quick ? " --quick" : ""));
    out << "report: " << (folder / "README.md").string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "opensim bench accuracy: " << e.what() << "\n";
    return 2;
  }
}

int runDemoSolverBench(const DemoSolverArgs& args, std::ostream& out, std::ostream& err) {
  const std::filesystem::path folder = args.out.empty() ? defaultAccuracyFolder() : args.out;
  try {
    std::vector<const DemoInfo*> demos;
    if (args.names.empty()) {
      for (const auto& d : registry()) demos.push_back(&d);
    } else {
      for (const auto& name : args.names) demos.push_back(&findDemo(name));
    }
    std::filesystem::create_directories(folder);
    const Assets assets = Assets::locate();
    std::vector<SolverChoice> choices;
    for (const DemoInfo* d : demos) {
      choices.push_back(
          chooseSolver(*d, assets, {d->accuracy.tolerance, 30, d->defaultSeconds, {}}));
      out << choiceText(choices.back()) << std::flush;
    }
    const std::string command = "opensim bench demos";
    analysis::writeFileAtomic(folder / "demos.md", choicesMarkdown(choices, command));
    analysis::writeFileAtomic(folder / "demos.csv", choicesCsv(choices));
    out << "report: " << (folder / "demos.md").string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "opensim bench demos: " << e.what() << "\n";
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
  accuracy->callback([args, setExit] { setExit(runAccuracyBench(*args, std::cout, std::cerr)); });

  auto demoArgs = std::make_shared<DemoSolverArgs>();
  CLI::App* demos = bench->add_subcommand(
      "demos",
      "Each demo's solver by measurement: every integrator at 1, 2, 3, 4, 6, ... sub-steps a "
      "frame, scored with the demo's own error measure; writes demos.md and demos.csv");
  demos->add_option("names", demoArgs->names, "Demos (default: all)");
  demos->add_option("--out", demoArgs->out,
                    "Output folder (default: the source tree's docs/accuracy)");
  demos->callback(
      [demoArgs, setExit] { setExit(runDemoSolverBench(*demoArgs, std::cout, std::cerr)); });
}

}  // namespace opensim::demos
