// `opensim bench accuracy [--out DIR] [--quick]`: runs the accuracy report (analysis/report.h)
// — every integrator on every hard case, the work-precision sweep, orders, drift, stability,
// stiff scenes, tunnelling — prints the observed orders and writes the CSV files, README.md
// and plots into DIR (default: the source tree's docs/accuracy). Exit 0 when written, 2 on
// error (an unwritable folder, gnuplot missing), said on stderr.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace opensim::demos {

struct AccuracyCommandArgs {
  std::filesystem::path out;  // empty: defaultAccuracyFolder()
  bool quick = false;         // 4 halvings, shorter runs: a smoke run, not the report
};

// <source tree>/docs/accuracy, or docs/accuracy under the working folder when the build does
// not know the source tree.
std::filesystem::path defaultAccuracyFolder();

// Runs the report; progress and the orders go to `out`, errors to `err`. Returns the exit code.
int runAccuracyBench(const AccuracyCommandArgs& args, std::ostream& out, std::ostream& err);

struct DemoSolverArgs {
  std::filesystem::path out;       // empty: defaultAccuracyFolder()
  std::vector<std::string> names;  // empty: every demo
};
// `opensim bench demos`: chooses every demo's solver (demos/solver_choice.h) at its own
// tolerance and default length, prints the tables and writes demos.md and demos.csv.
int runDemoSolverBench(const DemoSolverArgs& args, std::ostream& out, std::ostream& err);

// Adds `bench accuracy` and `bench demos` to app (and `bench` itself unless another command added
// it). When given, its callback runs the report and passes the exit code to setExit.
void addBenchCommand(CLI::App& app, std::function<void(int)> setExit);

}  // namespace opensim::demos
