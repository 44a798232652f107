#include "analysis/report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <ostream>
#include <sstream>

namespace opensim::analysis {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int theoreticalOrder(const SolverSetting& s) {
  return sim::order(s.method);  // the adaptive Dopri5 too: error ~ evaluations^-5
}

}  // namespace

DriftRow keplerDrift(const KeplerOrbit& orbit, int orbits, const SolverSetting& setting,
                     int window) {
  DriftRow row;
  row.setting = setting;
  row.orbits = orbits;
  row.window = window;
  sim::Simulation sim = keplerScene(orbit, setting.method);
  setting.applyTo(sim.solver());
  const double T = orbit.period();
  const long long perOrbit = std::max(1LL, std::llround(T / setting.step));
  const double h = T / double(perOrbit);
  const double E0 = orbit.energy(), L0 = orbit.angularMomentum();
  const auto start = Clock::now();
  try {
    for (int k = 0; k < orbits; ++k) {
      for (long long s = 0; s < perOrbit; ++s) {
        sim.step(h);
        const double dE = std::abs(orbitalEnergy(sim, orbit) - E0) / std::abs(E0);
        const double dL = std::abs(angularMomentum(sim) - L0) / std::abs(L0);
        row.energyDrift = std::max(row.energyDrift, dE);
        row.momentumDrift = std::max(row.momentumDrift, dL);
        if (k < window) row.energyFirstWindow = std::max(row.energyFirstWindow, dE);
        if (k >= orbits - window) row.energyLastWindow = std::max(row.energyLastWindow, dE);
      }
    }
    row.stable = std::isfinite(row.energyDrift) && std::isfinite(row.momentumDrift);
  } catch (const std::exception& e) {
    row.note = e.what();
  }
  row.seconds = since(start);
  row.evaluations = sim.solver().stats().evaluations;
  return row;
}

std::vector<StabilityRow> stabilityTable(std::span<const double> zetas, double maxOmegaH) {
  std::vector<StabilityRow> rows;
  for (double zeta : zetas) {
    for (sim::Integrator m : sim::allIntegrators()) {
      StabilityRow r{m, zeta, 0.0, 0.0};
      r.theory =
          stabilityLimit([&](double y) { return theoreticalAmplification(m, zeta, y); }, maxOmegaH);
      r.measured = stabilityLimit(
          [&](double y) { return spectralRadius(measuredStepMatrix(m, zeta, y)); }, maxOmegaH);
      rows.push_back(r);
    }
  }
  return rows;
}

FrameStepRow runAtFrameStep(const std::string& scene, SpringScene s, const SolverSetting& setting,
                            double seconds) {
  FrameStepRow row;
  row.scene = scene;
  row.setting = setting;
  setting.applyTo(s.sim.solver());
  const long long steps = std::max(1LL, std::llround(seconds / setting.step));
  const auto start = Clock::now();
  try {
    for (long long k = 0; k < steps; ++k) {
      s.sim.step(setting.step);
      row.maxStrain = std::max(row.maxStrain, maxStrain(s.sim.particles(), s.springs));
    }
    row.finite = std::isfinite(row.maxStrain);
  } catch (const std::exception& e) {
    row.note = e.what();
    row.maxStrain = std::numeric_limits<double>::infinity();
  }
  row.seconds = since(start);
  row.evaluations = s.sim.solver().stats().evaluations;
  return row;
}

Report runReport(bool quick, std::ostream* log) {
  const auto start = Clock::now();
  Report report;
  report.quick = quick;
  report.cases = hardCases(quick);
  const auto say = [&](const std::string& text) {
    if (log) *log << text << std::flush;
  };

  for (const HardCase& c : report.cases) {
    const auto t0 = Clock::now();
    say("sweep " + c.name + ": " + c.description + " ...");
    auto points = sweep(c.name, c.plan, c.run);
    for (const std::string& label : labels(points, c.name)) {
      const auto s = series(points, c.name, label);
      report.orders.push_back({c.name, label, theoreticalOrder(s.front().setting),
                               observedOrder(s, c.orderFloor, c.orderCeiling)});
    }
    report.points.insert(report.points.end(), points.begin(), points.end());
    char buf[64];
    std::snprintf(buf, sizeof buf, " %.1f s\n", since(t0));
    say(buf);
  }

  say("Kepler drift ...\n");
  const KeplerOrbit orbit;
  const double T = orbit.period();
  for (int orbits : quick ? std::vector<int>{10, 100} : std::vector<int>{100, 1000}) {
    for (sim::Integrator m : sim::allIntegrators()) {
      const SolverSetting setting = sim::isAdaptive(m) ? SolverSetting{m, T / 100.0, 1e-8}
                                                       : SolverSetting{m, T / 2000.0, 0.0};
      report.drift.push_back(keplerDrift(orbit, orbits, setting, orbits / 10));
    }
  }

  say("stability limits ...\n");
  const double zetas[] = {0.0, 0.1};
  report.stability = stabilityTable(zetas);

  say("stiff scenes at the frame step ...\n");
  const double frame = 1.0 / 30.0, seconds = quick ? 2.0 : 5.0;
  for (sim::Integrator m : sim::allIntegrators()) {
    std::vector<SolverSetting> settings{{m, frame, 0.0}};
    if (sim::isAdaptive(m)) settings.push_back({m, frame, 1e-4});
    for (const SolverSetting& s : settings) {
      report.frameStep.push_back(runAtFrameStep("rope ks 200", ropeScene(200, m), s, seconds));
      report.frameStep.push_back(runAtFrameStep("rope ks 20000", ropeScene(2e4, m), s, seconds));
      report.frameStep.push_back(runAtFrameStep("cloth ks 20000", clothScene(2e4, m), s, seconds));
    }
  }

  say("tunnelling ...\n");
  const int shots = quick ? 1000 : 10000;
  for (Target target : kAllTargets)
    for (sim::Integrator m : sim::allIntegrators())
      report.tunnelling.push_back(
          {target, std::string(sim::name(m)), shootAt(target, m, shots, 20240601u)});

  report.seconds = since(start);
  return report;
}

std::string ordersText(const Report& report) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-16s %-18s %6s %9s %7s\n", "CASE", "METHOD", "THEORY",
                "OBSERVED", "POINTS");
  out << line;
  for (const OrderRow& r : report.orders) {
    if (r.observed) {
      std::snprintf(line, sizeof line, "%-16s %-18s %6d %9.2f %7d\n", r.caseName.c_str(),
                    r.label.c_str(), r.theory, r.observed->order, r.observed->points);
    } else {
      std::snprintf(line, sizeof line, "%-16s %-18s %6d %9s %7s\n", r.caseName.c_str(),
                    r.label.c_str(), r.theory, "-", "-");
    }
    out << line;
  }
  return out.str();
}

}  // namespace opensim::analysis
