// writeReport: the CSV files, the plots and the Markdown page of the accuracy report.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "analysis/files.h"
#include "analysis/findings.h"
#include "analysis/report.h"

namespace opensim::analysis {
namespace fs = std::filesystem;
namespace {

std::string settingText(const SolverSetting& s) {
  return s.adaptive() ? "tol " + number(s.tolerance, "%.0e") : "h " + number(s.step, "%.4g");
}

std::string sweepCsv(const Report& r) {
  std::ostringstream out;
  out << "case,label,method,step,tolerance,error,evaluations,seconds,stable,note\n";
  for (const SweepPoint& p : r.points) {
    out << p.caseName << ',' << p.setting.label() << ',' << sim::name(p.setting.method) << ','
        << number(p.setting.step, "%.9g") << ',' << number(p.setting.tolerance, "%.3g") << ','
        << number(p.result.error, "%.6g") << ',' << p.result.evaluations << ','
        << number(p.result.seconds, "%.6g") << ',' << (p.result.stable ? 1 : 0) << ','
        << csvField(p.result.note) << '\n';
  }
  return out.str();
}

std::string ordersCsv(const Report& r) {
  std::ostringstream out;
  out << "case,label,theory,observed,points,from,to\n";
  for (const OrderRow& o : r.orders) {
    out << o.caseName << ',' << o.label << ',' << o.theory << ',';
    if (o.observed)
      out << number(o.observed->order, "%.4f") << ',' << o.observed->points << ','
          << number(o.observed->fromStep, "%.6g") << ',' << number(o.observed->toStep, "%.6g");
    else
      out << ",,,";
    out << '\n';
  }
  return out.str();
}

std::string driftCsv(const Report& r) {
  std::ostringstream out;
  out << "label,step,tolerance,orbits,energy_drift,momentum_drift,energy_first_window,"
         "energy_last_window,window_orbits,evaluations,seconds,stable,note\n";
  for (const DriftRow& d : r.drift) {
    out << d.setting.label() << ',' << number(d.setting.step, "%.9g") << ','
        << number(d.setting.tolerance, "%.3g") << ',' << d.orbits << ','
        << number(d.energyDrift, "%.6g") << ',' << number(d.momentumDrift, "%.6g") << ','
        << number(d.energyFirstWindow, "%.6g") << ',' << number(d.energyLastWindow, "%.6g") << ','
        << d.window << ',' << d.evaluations << ',' << number(d.seconds, "%.4g") << ','
        << (d.stable ? 1 : 0) << ',' << csvField(d.note) << '\n';
  }
  return out.str();
}

std::string stabilityCsv(const Report& r) {
  std::ostringstream out;
  out << "method,zeta,theory,measured\n";
  for (const StabilityRow& s : r.stability)
    out << sim::name(s.method) << ',' << s.zeta << ',' << number(s.theory, "%.6f") << ','
        << number(s.measured, "%.6f") << '\n';
  return out.str();
}

std::string frameStepCsv(const Report& r) {
  std::ostringstream out;
  out << "scene,label,step,tolerance,finite,max_strain,evaluations,seconds,note\n";
  for (const FrameStepRow& f : r.frameStep)
    out << csvField(f.scene) << ',' << f.setting.label() << ',' << number(f.setting.step, "%.6g")
        << ',' << number(f.setting.tolerance, "%.3g") << ',' << (f.finite ? 1 : 0) << ','
        << number(f.maxStrain, "%.6g") << ',' << f.evaluations << ',' << number(f.seconds, "%.4g")
        << ',' << csvField(f.note) << '\n';
  return out.str();
}

std::string tunnellingCsv(const Report& r) {
  std::ostringstream out;
  out << "target,method,shots,sign_flips,responses,min_step_over_distance,"
         "max_step_over_distance\n";
  for (const TunnellingRow& t : r.tunnelling)
    out << targetName(t.target) << ',' << t.label << ',' << t.result.shots << ','
        << t.result.signFlips << ',' << t.result.responses << ','
        << number(t.result.minStepOverDistance, "%.4g") << ','
        << number(t.result.maxStepOverDistance, "%.4g") << '\n';
  return out.str();
}

// Observed orders: one row per method, one column per case.
std::string ordersTable(const Report& r) {
  std::vector<std::string> rowLabels;
  for (const OrderRow& o : r.orders)
    if (std::find(rowLabels.begin(), rowLabels.end(), o.label) == rowLabels.end())
      rowLabels.push_back(o.label);
  std::ostringstream out;
  out << "| method | theory |";
  for (const HardCase& c : r.cases) out << ' ' << c.name << " |";
  out << "\n|---|---|";
  for (size_t i = 0; i < r.cases.size(); ++i) out << "---|";
  out << '\n';
  for (const std::string& label : rowLabels) {
    int theory = 0;
    std::ostringstream cells;
    for (const HardCase& c : r.cases) {
      std::string cell = "n/a";
      for (const OrderRow& o : r.orders) {
        if (o.caseName != c.name || o.label != label) continue;
        theory = o.theory;
        cell = o.observed ? number(o.observed->order, "%.2f") : "-";
      }
      cells << ' ' << cell << " |";
    }
    out << "| " << label << " | " << theory << " |" << cells.str() << '\n';
  }
  return out.str();
}

// Per case: the cheapest setting (least wall time; implicit Euler's Jacobian and solve make
// evaluations a poor measure of its cost) reaching each error target.
std::string cheapestTable(const Report& r) {
  const double targets[] = {1e-2, 1e-4, 1e-6, 1e-8};
  std::ostringstream out;
  out << "| case | error <= 1e-2 | <= 1e-4 | <= 1e-6 | <= 1e-8 |\n|---|---|---|---|---|\n";
  for (const HardCase& c : r.cases) {
    std::vector<SweepPoint> mine;
    for (const SweepPoint& p : r.points)
      if (p.caseName == c.name) mine.push_back(p);
    out << "| " << c.name << " |";
    for (double t : targets) {
      const auto best = cheapestUnder(mine, t, Cost::Seconds);
      out << ' '
          << (best ? best->setting.label() + " " + settingText(best->setting) + ": " +
                         std::to_string(best->result.evaluations) + " ev, " +
                         number(1e3 * best->result.seconds, "%.2g") + " ms"
                   : std::string("none"))
          << " |";
    }
    out << '\n';
  }
  return out.str();
}

// The repeat rule behind every wall time of the report (analysis::measure).
std::string timingRule(double minSeconds) {
  if (!(minSeconds > 0.0))
    return "**Timings.** Quick run: each point ran once, so its wall time is a single timing.\n\n";
  return "**Timings.** A point's wall time is that of the stepping alone (not the scene's "
         "setup): each point is run again until its timed runs add up to at least " +
         number(1e3 * minSeconds, "%.0f") + " ms (at most " + std::to_string(kMaxRepeats) +
         " runs, or 50 times that in wall time with the setup), and its fastest run is its time "
         "(as SciML's work-precision diagrams do): a short run is then not timed by the clock's "
         "resolution, a cold cache or the other processes of a loaded machine.\n\n";
}

}  // namespace

void writeReport(const Report& report, const fs::path& dir, const std::string& command) {
  std::error_code ec;
  fs::create_directories(dir / "plots", ec);
  if (ec)
    throw std::runtime_error("cannot create " + (dir / "plots").string() + ": " + ec.message());
  writeFileAtomic(dir / "work_precision.csv", sweepCsv(report));
  writeFileAtomic(dir / "orders.csv", ordersCsv(report));
  writeFileAtomic(dir / "kepler_drift.csv", driftCsv(report));
  writeFileAtomic(dir / "stability.csv", stabilityCsv(report));
  writeFileAtomic(dir / "frame_step.csv", frameStepCsv(report));
  writeFileAtomic(dir / "tunnelling.csv", tunnellingCsv(report));

  std::ostringstream md;
  md << "# Accuracy: speed against error\n\n"
     << "Generated by `" << command << "` (" << (report.quick ? "quick run, " : "")
     << number(report.seconds, "%.0f") << " s on the machine that ran it). "
     << "Do not edit: rerun the command. Raw data: [work_precision.csv](work_precision.csv), "
     << "[orders.csv](orders.csv), [kepler_drift.csv](kepler_drift.csv), "
     << "[stability.csv](stability.csv), [frame_step.csv](frame_step.csv), "
     << "[tunnelling.csv](tunnelling.csv). The peer comparison with Boost.Odeint is in "
     << "[peer_odeint.md](peer_odeint.md) (written by `opensim_accuracy_bench`). Each demo's "
     << "solver, chosen by measurement with its own error measure, is in [demos.md](demos.md) "
     << "(written by `opensim bench demos`); each demo's total energy against time for its "
        "solver and the methods beside it in [energy.md](energy.md) (written by `opensim bench "
        "energy`).\n\n"
     << findingsMarkdown(report) << "\n## The hard cases\n\n";
  for (const HardCase& c : report.cases)
    md << "- **" << c.name << "**: " << c.description << ". Error: " << c.errorMeasure << ".\n";
  md << "\nEvery integrator runs every case at " << report.cases.front().plan.halvings + 1
     << " steps, each half the one before (the fixed-step ladder), and the adaptive dopri5 at "
     << report.cases.front().plan.halvings + 1
     << " tolerances a decade apart; dopri5-fixed is the same method at fixed steps. Runs that "
        "blew up (non-finite state, step-size underflow, error over the case's limit) count "
        "as unstable and are left out of the plots.\n\n"
     << timingRule(report.cases.front().plan.minSeconds)
     << "## Observed orders\n\nMinus the log-log slope of error against force evaluations "
        "(for a fixed step, the slope against the step), over the longest run of stable points "
        "with error between each case's floor (round-off) and ceiling (pre-asymptotic). `-`: "
        "fewer than three such points; n/a: the method does not apply.\n\n"
     << ordersTable(report) << "\n## Cheapest setting for an error target\n\nLeast wall "
     << "time among the sweep's stable runs whose error is under the target (with its force "
        "evaluations; evaluations understate implicit Euler's cost, a Jacobian and a "
        "conjugate-gradient solve a step).\n\n"
     << cheapestTable(report) << "\n## Work-precision plots\n\n";
  for (const HardCase& c : report.cases)
    md << "![" << c.name << "](plots/" << c.name << ".png)\n\n";
  md << detailsMarkdown(report);
  writeFileAtomic(dir / "README.md", md.str());

  for (const HardCase& c : report.cases) plotWorkPrecision(c, report.points, dir / "plots");
}

}  // namespace opensim::analysis
