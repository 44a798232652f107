#include "demos/energy_drift.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/files.h"
#include "demos/error_measures.h"
#include "demos/frame_source.h"
#include "demos/solver_choice.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

std::string text(double value, const char* format = "%.17g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

// Is a better neighbour than b (see costNeighbours)?
bool closer(sim::Integrator a, sim::Integrator b, sim::Integrator of, bool cheaper) {
  const auto &fa = sim::facts(a), &fb = sim::facts(b), &f = sim::facts(of);
  if (fa.evaluations != fb.evaluations)
    return cheaper ? fa.evaluations > fb.evaluations : fa.evaluations < fb.evaluations;
  const bool sameA = fa.needsSecondOrderSystem == f.needsSecondOrderSystem;
  const bool sameB = fb.needsSecondOrderSystem == f.needsSecondOrderSystem;
  if (sameA != sameB) return sameA;
  if (fa.order != fb.order) return fa.order > fb.order;
  return a < b;
}

EnergyRun run(const DemoInfo& info, const Assets& assets, std::vector<std::string> settings,
              int frames, int fps, std::string label) {
  EnergyRun r;
  r.label = std::move(label);
  try {
    auto demo = info.make(settings, assets);
    for (int f = 0; f < frames; ++f) {
      if (f > 0) demo->step(1.0 / fps);
      const auto& sim = simulationOf(*demo, "energyDrift");
      const double k = sim.kineticEnergy(), u = sim.potentialEnergy();
      if (!std::isfinite(k + u)) throw std::runtime_error("non-finite energy");
      r.total.push_back(k + u);
      r.scale = std::max(r.scale, std::abs(k) + std::abs(u));
    }
  } catch (const std::exception& e) {
    r.note = e.what();
    r.note = r.note.substr(0, r.note.find('\n'));
  }
  return r;
}

}  // namespace

double EnergyDrift::relativeChange(const EnergyRun& run) {
  if (!run.note.empty() || run.total.empty() || !(run.scale > 0)) return NAN;
  double largest = 0;
  for (double e : run.total) largest = std::max(largest, std::abs(e - run.total.front()));
  return largest / run.scale;
}

Neighbours costNeighbours(sim::Integrator method, std::span<const sim::Integrator> applicable) {
  Neighbours n;
  const int e = sim::facts(method).evaluations;
  for (sim::Integrator m : applicable) {
    if (m == sim::Integrator::ImplicitEuler || m == method) continue;
    const int em = sim::facts(m).evaluations;
    if (em < e && (!n.cheaper || closer(m, *n.cheaper, method, true))) n.cheaper = m;
    if (em > e && (!n.dearer || closer(m, *n.dearer, method, false))) n.dearer = m;
  }
  return n;
}

std::optional<EnergyDrift> energyDrift(const DemoInfo& info, const Assets& assets, int fps) {
  const auto probe = info.make({}, assets);
  const sim::Simulation& scene = simulationOf(*probe, "energyDrift");
  EnergyDrift d;
  d.demo = info.name;
  for (int i = 0; i < scene.forces().size(); ++i) {
    const sim::Force& f = scene.forces()[i];
    (f.potentialEnergy(scene.particles(), scene.particles().positions()) ? d.withPotential
                                                                         : d.without)
        .push_back(f.name());
  }
  if (d.withPotential.empty()) return std::nullopt;
  const auto methods = sim::applicableIntegrators(scene.forces(), scene.particles().size());
  probe->step(1.0 / fps);
  const double simulatedFrame = probe->time();
  const int frames = frameCount(info.defaultSeconds, fps);
  for (int f = 0; f < frames; ++f) d.times.push_back(f * simulatedFrame);

  const auto [chosen, defaultDt] = defaultSolver(info);
  const std::string dt = text(defaultDt);
  const auto solver = [&](sim::Integrator m) {
    return std::vector<std::string>{"integrator=" + std::string(sim::name(m)), "dt=" + dt};
  };
  const std::string step = " dt " + text(defaultDt, "%.4g");
  d.runs.push_back(run(info, assets, solver(chosen), frames, fps,
                       std::string(sim::name(chosen)) + step + " (default)"));
  const Neighbours n = costNeighbours(chosen, methods);
  for (auto m : {n.cheaper, n.dearer})
    if (m)
      d.runs.push_back(
          run(info, assets, solver(*m), frames, fps,
              std::string(sim::name(*m)) + step + (m == n.cheaper ? " (cheaper)" : " (dearer)")));
  const int sub = info.accuracy.referenceSubsteps;
  d.runs.push_back(run(info, assets, {"integrator=rk4", "dt=" + text(simulatedFrame / sub)}, frames,
                       fps, "reference rk4 x" + std::to_string(sub)));
  return d;
}

std::string energyCsv(const EnergyDrift& d) {
  std::ostringstream out;
  out << "t";
  for (const auto& r : d.runs) out << ',' << analysis::csvField(r.label);
  out << '\n';
  for (size_t f = 0; f < d.times.size(); ++f) {
    out << text(d.times[f]);
    for (const auto& r : d.runs) out << ',' << (f < r.total.size() ? text(r.total[f]) : "");
    out << '\n';
  }
  return out.str();
}

std::string energyMarkdown(std::span<const EnergyDrift> drifts, const std::string& command) {
  std::ostringstream out;
  out << "# Energy against time, per demo\n\n"
      << "Regenerate with `" << command << "`.\n\n"
      << "For every demo with a force that has a potential: the total energy (kinetic plus the "
         "potentials those forces define) at every frame over the demo's default length at 30 "
         "frames a second, for its default solver (chosen by measurement: [demos.md](demos.md)), "
         "the applicable methods just cheaper and just dearer in force evaluations a step at "
         "the same step (implicit Euler left out), and the reference run (RK4 at the demo's "
         "reference sub-steps). Forces without a potential, springs' damping and collisions "
         "take energy on purpose: follow the reference's curve, not a constant. Change: the "
         "largest |E(t) - E(0)| over the run / the run's largest |kinetic| + |potential|.\n\n"
      << "| demo | forces with a potential | without | run | change | |\n"
      << "|---|---|---|---|---:|---|\n";
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? std::string("-") : s;
  };
  for (const auto& d : drifts) {
    for (size_t i = 0; i < d.runs.size(); ++i) {
      const auto& r = d.runs[i];
      out << "| " << (i ? "" : d.demo) << " | " << (i ? "" : join(d.withPotential)) << " | "
          << (i ? "" : join(d.without)) << " | " << r.label << " | "
          << (r.note.empty() ? analysis::number(EnergyDrift::relativeChange(r)) : "failed") << " | "
          << r.note << " |\n";
    }
  }
  out << "\n";
  for (const auto& d : drifts)
    out << "## " << d.demo << "\n\n[energy/" << d.demo << ".csv](energy/" << d.demo << ".csv)\n\n!["
        << d.demo << " energy](plots/energy-" << d.demo << ".png)\n\n";
  return out.str();
}

void plotEnergy(const EnergyDrift& d, const std::filesystem::path& folder) {
  const std::string name = "energy-" + d.demo;
  std::ostringstream gp;
  gp << "# Energy of " << d.demo << "; run `gnuplot " << name << ".gp` in this folder.\n"
     << "set terminal pngcairo size 900,500 font ',10'\n"
     << "set output " << analysis::gnuplotString(name + ".png.tmp") << "\n"
     << "set datafile separator ','\nset key autotitle columnhead bottom left font ',9'\n"
     << "set grid\nset xlabel 'simulated time (s)'\nset ylabel 'total energy'\n"
     << "set title " << analysis::gnuplotString(d.demo + ": kinetic + potential energy") << "\n"
     << "plot ";
  for (size_t i = 0; i < d.runs.size(); ++i)
    gp << (i ? ", \\\n     " : "") << analysis::gnuplotString("../energy/" + d.demo + ".csv")
       << " using 1:" << i + 2 << " with lines lw " << (i + 1 == d.runs.size() ? 3 : 1.5) << " dt "
       << (i + 1 == d.runs.size() ? 2 : 1);
  gp << "\n";
  analysis::runGnuplot(folder / "plots", name, gp.str());
}

}  // namespace opensim::demos
