#include "analysis/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace opensim::analysis {
namespace {

std::vector<sim::Integrator> methodsOf(const SweepPlan& plan) {
  if (!plan.methods.empty()) return plan.methods;
  const auto all = sim::allIntegrators();
  return {all.begin(), all.end()};
}

// The ladder of settings of one method: fixed steps, or the adaptive tolerances.
std::vector<std::vector<SolverSetting>> ladders(const SweepPlan& plan) {
  std::vector<std::vector<SolverSetting>> out;
  for (sim::Integrator m : methodsOf(plan)) {
    const bool adaptive = sim::isAdaptive(m);
    if (!adaptive || plan.dopri5FixedToo) {
      std::vector<SolverSetting> fixed;
      for (int k = 0; k <= plan.halvings; ++k)
        fixed.push_back({m, plan.coarsestStep / std::ldexp(1.0, k), 0.0});
      out.push_back(std::move(fixed));
    }
    if (adaptive) {
      std::vector<SolverSetting> tolerances;
      const double interval = plan.adaptiveInterval > 0 ? plan.adaptiveInterval : plan.coarsestStep;
      for (int k = 0; k <= plan.halvings; ++k)
        tolerances.push_back(
            {m, interval, plan.coarsestTolerance * std::pow(plan.toleranceFactor, k)});
      out.push_back(std::move(tolerances));
    }
  }
  return out;
}

double costOf(const SweepPoint& p, Cost cost) {
  return cost == Cost::Evaluations ? double(p.result.evaluations) : p.result.seconds;
}

bool cheaper(const SweepPoint& a, const SweepPoint& b, Cost cost) {
  if (costOf(a, cost) != costOf(b, cost)) return costOf(a, cost) < costOf(b, cost);
  return a.result.seconds < b.result.seconds;
}

}  // namespace

std::string SolverSetting::label() const {
  std::string text(sim::name(method));
  if (sim::isAdaptive(method) && !adaptive()) text += "-fixed";
  return text;
}

void SolverSetting::applyTo(sim::Solver& solver) const {
  solver.setMethod(method);
  solver.setAdaptive(adaptive());
  if (adaptive()) {
    sim::Tolerances t;
    t.rtol = t.atol = tolerance;
    solver.setTolerances(t);
  }
}

RunResult measure(const RunFunction& run, const SolverSetting& setting, double minSeconds) {
  RunResult first;
  try {
    first = run(setting);
  } catch (const std::exception& e) {  // a refusal or a blow-up the case did not catch
    first = RunResult{};
    first.note = e.what();
    return first;
  }
  if (!first.stable || first.seconds <= 0.0) return first;
  // Repeat until the timed runs add up to minSeconds, so that the clock's resolution, warm-up
  // and other processes do not set a short run's time; its cost is the fastest repeat. Setup
  // is not timed but takes time too: stop after 50 minSeconds of wall time in all.
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double timed = first.seconds;
  for (int r = 1; timed < minSeconds && r < kMaxRepeats && wall() < 50.0 * minSeconds; ++r) {
    const double s = run(setting).seconds;
    timed += s;
    first.seconds = std::min(first.seconds, s);
  }
  return first;
}

std::vector<SweepPoint> sweep(const std::string& caseName, const SweepPlan& plan,
                              const RunFunction& run) {
  std::vector<SweepPoint> points;
  for (const auto& ladder : ladders(plan))
    for (const SolverSetting& s : ladder)
      points.push_back({caseName, s, measure(run, s, plan.minSeconds)});
  return points;
}

std::optional<OrderEstimate> observedOrder(std::span<const SweepPoint> series, double floor,
                                           double ceiling) {
  // The longest run of consecutive usable points.
  size_t bestBegin = 0, bestLength = 0;
  for (size_t i = 0; i < series.size();) {
    const auto usable = [&](size_t k) {
      const RunResult& r = series[k].result;
      return r.stable && r.evaluations > 0 && r.error >= floor && r.error <= ceiling;
    };
    if (!usable(i)) {
      ++i;
      continue;
    }
    // A run also ends where the cost stops growing (an adaptive method held at its
    // stability limit, or at one step per call): the slope means nothing there.
    size_t j = i + 1;
    while (j < series.size() && usable(j) &&
           double(series[j].result.evaluations) >= 1.2 * double(series[j - 1].result.evaluations))
      ++j;
    if (j - i > bestLength) {
      bestBegin = i;
      bestLength = j - i;
    }
    i = j;
  }
  if (bestLength < 3) return std::nullopt;  // two points cannot show a straight line
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = bestBegin; k < bestBegin + bestLength; ++k) {
    const double x = std::log(double(series[k].result.evaluations));
    const double y = std::log(series[k].result.error);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = double(bestLength);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const auto key = [](const SolverSetting& s) { return s.adaptive() ? s.tolerance : s.step; };
  return OrderEstimate{-slope, int(bestLength), key(series[bestBegin].setting),
                       key(series[bestBegin + bestLength - 1].setting)};
}

std::vector<SweepPoint> series(std::span<const SweepPoint> all, const std::string& caseName,
                               const std::string& label) {
  std::vector<SweepPoint> out;
  for (const auto& p : all)
    if (p.caseName == caseName && p.setting.label() == label) out.push_back(p);
  return out;
}

std::vector<std::string> labels(std::span<const SweepPoint> all, const std::string& caseName) {
  std::vector<std::string> out;
  for (const auto& p : all) {
    if (p.caseName != caseName) continue;
    const std::string l = p.setting.label();
    if (std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
  }
  return out;
}

std::optional<SweepPoint> cheapestUnder(std::span<const SweepPoint> points, double tolerance,
                                        Cost cost) {
  std::optional<SweepPoint> best;
  for (const auto& p : points) {
    if (!p.result.stable || !(p.result.error <= tolerance)) continue;
    if (!best || cheaper(p, *best, cost)) best = p;
  }
  return best;
}

std::optional<SweepPoint> chooseSolver(const std::string& caseName, const SweepPlan& plan,
                                       const RunFunction& run, double tolerance, Cost cost) {
  // Along a ladder the cost only grows, so each method stops at its first point that meets
  // the tolerance.
  std::vector<SweepPoint> candidates;
  for (const auto& ladder : ladders(plan)) {
    for (const SolverSetting& s : ladder) {
      SweepPoint p{caseName, s, measure(run, s, plan.minSeconds)};
      const bool meets = p.result.stable && p.result.error <= tolerance;
      if (meets) {
        candidates.push_back(std::move(p));
        break;
      }
    }
  }
  return cheapestUnder(candidates, tolerance, cost);
}

}  // namespace opensim::analysis
