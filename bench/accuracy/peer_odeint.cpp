// Peer comparison with Boost.Odeint on the Kepler problem of the accuracy report (e = 0.9,
// GM = 1, a = 1), over 10 orbits; the error is |x(10 T) - x(0)| (the orbit is periodic).
//   RK4 at equal steps: our plain-ODE path (OdeSolver, an Eigen::VectorXd state and a
//     std::function right-hand side) and our particle path (Solver on a two-particle system,
//     the sun blocked) against odeint's runge_kutta4 with a std::array<double, 4> state (its
//     fastest) and with a std::vector<double> (dynamic, like ours).
//   Dormand-Prince at equal error: our adaptive OdeSolver against odeint's controlled
//     runge_kutta_dopri5 (integrate_adaptive), each over a ladder of tolerances; our time at
//     each of our errors over odeint's time interpolated (log-log) at that error.
// Times are the fastest of repeated runs. Usage:
//   opensim_accuracy_bench [--repetitions N] [--markdown FILE]
// --repetitions N measures everything N times (default 1) and summarises the medians over the
// passes; the markdown holds the last pass's tables and every pass's summary.
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/files.h"
#include "analysis/orbits.h"
#include "sim/integrator.h"

namespace {

namespace odeint = boost::numeric::odeint;
namespace an = opensim::analysis;
namespace sim = opensim::sim;

const an::KeplerOrbit kOrbit;
constexpr int kOrbits = 10;
const double kDuration = kOrbits * kOrbit.period();
const Eigen::VectorXd kStart = an::keplerOdeState(kOrbit.initial());

// The same right-hand side for odeint's state types; counts its evaluations.
struct Kepler {
  long long* calls;
  template <class State>
  void operator()(const State& y, State& dy, double) const {
    ++*calls;
    an::keplerDerivative(kOrbit.GM, y, dy);
  }
};

template <class State>
State startAs() {
  State s;
  if constexpr (std::is_same_v<State, std::vector<double>>) s.resize(4);
  for (int i = 0; i < 4; ++i) s[size_t(i)] = kStart[i];
  return s;
}

template <class State>
double errorOf(const State& y) {
  return std::hypot(y[0] - kStart[0], y[1] - kStart[1]);
}

struct Run {
  double error = 0, seconds = 0;
  long long evaluations = 0;
  long long accepted = 0, rejected = 0;  // steps (adaptive runs)
};

// The fastest of enough repeats to fill ~0.3 s (at least 3).
Run timed(const std::function<Run()>& once) {
  Run best = once();
  const auto start = std::chrono::steady_clock::now();
  int repeats = 0;
  while (repeats < 3 ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 0.3) {
    const auto t0 = std::chrono::steady_clock::now();
    const Run r = once();
    best.seconds = std::min(
        best.seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    best.error = r.error;
    ++repeats;
  }
  return best;
}

Run oursOde(sim::Integrator m, long long steps, double tol) {
  sim::OdeSolver solver(m);
  const sim::OdeRhs f = an::keplerRhs(kOrbit.GM);
  Eigen::VectorXd y = kStart;
  const auto t0 = std::chrono::steady_clock::now();
  if (tol > 0) {
    sim::Tolerances t;
    t.rtol = t.atol = tol;
    solver.setTolerances(t);
    solver.advance(f, 0.0, y, kDuration);
  } else {
    solver.run(f, 0.0, y, kDuration / double(steps), steps);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {std::hypot(y[0] - kStart[0], y[1] - kStart[1]), s, solver.stats().evaluations};
}

Run oursParticles(sim::Integrator m, long long steps, double tol) {
  sim::Simulation scene = an::keplerScene(kOrbit, m);
  sim::Solver solver(m);
  sim::ParticleSystem& ps = scene.particles();
  const auto t0 = std::chrono::steady_clock::now();
  if (tol > 0) {
    sim::Tolerances t;
    t.rtol = t.atol = tol;
    solver.setTolerances(t);
    solver.advance(ps, scene.forces(), kDuration);
  } else {
    const double h = kDuration / double(steps);
    for (long long k = 0; k < steps; ++k) {
      solver.step(ps, scene.forces(), h);
      ps.setTime(ps.time() + h);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {(ps.position(an::kPlanet) - kOrbit.initial().x).norm(), s, solver.stats().evaluations};
}

// Our cores on a fixed-size Eigen::Vector4d with an inline right-hand side: like with like
// for odeint's std::array state.
struct Kepler4 {
  void operator()(double, const Eigen::Vector4d& y, Eigen::Vector4d& dy) const {
    an::keplerDerivative(kOrbit.GM, y, dy);
  }
};

Run oursFixedSize(long long steps, double tol) {
  sim::SolverStats stats;
  Eigen::Vector4d y = kStart;
  const auto t0 = std::chrono::steady_clock::now();
  if (tol > 0) {
    sim::DormandPrinceCore<Eigen::Vector4d> core;
    sim::Tolerances t;
    t.rtol = t.atol = tol;
    core.advance(Kepler4{}, 0.0, y, kDuration, 0.0, t, stats);
  } else {
    sim::ExplicitCore<Eigen::Vector4d> core;
    const double h = kDuration / double(steps);
    for (long long k = 0; k < steps; ++k) core.rk4(Kepler4{}, double(k) * h, y, h, stats);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {std::hypot(y[0] - kStart[0], y[1] - kStart[1]), s, stats.evaluations, stats.accepted,
          stats.rejected};
}

template <class State>
Run odeintRk4(long long steps) {
  long long calls = 0;
  odeint::runge_kutta4<State> stepper;
  State y = startAs<State>();
  const double h = kDuration / double(steps);
  const auto t0 = std::chrono::steady_clock::now();
  double t = 0.0;
  for (long long k = 0; k < steps; ++k, t += h) stepper.do_step(Kepler{&calls}, y, t, h);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {errorOf(y), s, calls};
}

template <class State>
Run odeintDopri5(double tol) {
  long long calls = 0;
  State y = startAs<State>();
  auto stepper = odeint::make_controlled(tol, tol, odeint::runge_kutta_dopri5<State>());
  const auto t0 = std::chrono::steady_clock::now();
  const long long steps =
      (long long)odeint::integrate_adaptive(stepper, Kepler{&calls}, y, 0.0, kDuration, 1e-3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // FSAL: 1 evaluation, then 6 per tried step.
  return {errorOf(y), s, calls, steps, (calls - 1) / 6 - steps};
}

// log-log interpolation of a (error -> seconds) curve at `error`; NaN outside its range.
double timeAtError(std::vector<Run> curve, double error) {
  std::sort(curve.begin(), curve.end(),
            [](const Run& a, const Run& b) { return a.error < b.error; });
  for (size_t k = 0; k + 1 < curve.size(); ++k) {
    const Run &a = curve[k], &b = curve[k + 1];
    if (error < a.error || error > b.error || a.error <= 0) continue;
    const double f = std::log(error / a.error) / std::log(b.error / a.error);
    return std::exp(std::log(a.seconds) + f * std::log(b.seconds / a.seconds));
  }
  return NAN;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// One pass's summary: the medians over the rows and the Dormand-Prince ratios at the two
// tightest tolerances (where ours was slowest).
struct Summary {
  double rk4Fixed, rk4Dynamic, dpFixed, dpDynamic, dpFixedTight[2], dpDynamicTight[2];
  double rk4FixedWorst, rk4DynamicWorst, dpFixedWorst, dpDynamicWorst;  // the slowest row
};

double maximum(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

Summary measure(const std::function<void(const char*)>& out) {
  char line[512];
  std::snprintf(line, sizeof line,
                "Kepler e = 0.9, %d orbits; error |x(10T) - x(0)|; fastest of repeated runs.\n\n",
                kOrbits);
  out(line);
  out("RK4 at equal steps (the same arithmetic: equal errors). Like with like: our fixed-size "
      "core (Eigen::Vector4d, inline f) against odeint's std::array<double, 4>; our OdeSolver "
      "(Eigen::VectorXd, std::function f) against odeint's std::vector<double>. Our particle "
      "path steps a two-particle system through the general force interface.\n\n");
  out("| steps | error | ours, Vector4d (s) | odeint, array (s) | ratio | ours, VectorXd (s) | "
      "odeint, vector (s) | ratio | ours, particles (s) | particles / array |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> rk4Fixed, rk4Dynamic;
  for (long long steps : {5000LL, 20000LL, 80000LL}) {
    const Run fixed = timed([&] { return oursFixedSize(steps, 0); });
    const Run array = timed([&] { return odeintRk4<std::array<double, 4>>(steps); });
    const Run ode = timed([&] { return oursOde(sim::Integrator::RK4, steps, 0); });
    const Run vector = timed([&] { return odeintRk4<std::vector<double>>(steps); });
    const Run particles = timed([&] { return oursParticles(sim::Integrator::RK4, steps, 0); });
    rk4Fixed.push_back(fixed.seconds / array.seconds);
    rk4Dynamic.push_back(ode.seconds / vector.seconds);
    std::snprintf(line, sizeof line,
                  "| %lld | %.3g | %.4g | %.4g | %.2fx | %.4g | %.4g | %.2fx | %.4g | %.2fx |\n",
                  steps, fixed.error, fixed.seconds, array.seconds, rk4Fixed.back(), ode.seconds,
                  vector.seconds, rk4Dynamic.back(), particles.seconds,
                  particles.seconds / array.seconds);
    out(line);
  }

  out("\nDormand-Prince 5(4), adaptive, at equal error: each side over a ladder of tolerances "
      "(rtol = atol = the tolerance); our time at each of our errors over odeint's, interpolated "
      "log-log at that error. The tolerances mean different things, hence the comparison at "
      "equal error: ours keeps a step when the RMS over the components of e_i / (atol + rtol "
      "max(|y_i|, |ynew_i|)) is <= 1, odeint (make_controlled, default_error_checker) when the "
      "maximum of |e_i| / (atol + rtol (|y_i| + h |y'_i|)) is; odeint also keeps h unchanged "
      "while that error is in [0.5, 1] and shrinks by err^(-1/3) after a rejection, ours always "
      "sets h by 0.9 err^(-1/5) in [0.2, 10].\n\n");
  out("| tolerance | ours Vector4d: error | evaluations | steps / rejected | s | / odeint array "
      "| ours VectorXd: error | s | / odeint vector | particles: error | s | odeint array: error "
      "| evaluations | steps / rejected | s |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Run> fixed, dynamic, particles, array, vector;
  const double tolerances[] = {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  for (double tol : tolerances) {
    fixed.push_back(timed([&] { return oursFixedSize(0, tol); }));
    dynamic.push_back(timed([&] { return oursOde(sim::Integrator::Dopri5, 0, tol); }));
    particles.push_back(timed([&] { return oursParticles(sim::Integrator::Dopri5, 0, tol); }));
    array.push_back(timed([&] { return odeintDopri5<std::array<double, 4>>(tol); }));
    vector.push_back(timed([&] { return odeintDopri5<std::vector<double>>(tol); }));
  }
  std::vector<double> dpFixed, dpDynamic;
  const auto ratioText = [](double r) {
    char buf[32];
    std::snprintf(buf, sizeof buf, std::isfinite(r) ? "%.2fx" : "out of range", r);
    return std::string(buf);
  };
  for (size_t k = 0; k < fixed.size(); ++k) {
    const double rf = fixed[k].seconds / timeAtError(array, fixed[k].error);
    const double rd = dynamic[k].seconds / timeAtError(vector, dynamic[k].error);
    if (std::isfinite(rf)) dpFixed.push_back(rf);
    if (std::isfinite(rd)) dpDynamic.push_back(rd);
    std::snprintf(line, sizeof line,
                  "| %.0e | %.3g | %lld | %lld / %lld | %.4g | %s | %.3g | %.4g | %s | %.3g | %.4g "
                  "| %.3g | %lld | %lld / %lld | %.4g |\n",
                  tolerances[k], fixed[k].error, fixed[k].evaluations, fixed[k].accepted,
                  fixed[k].rejected, fixed[k].seconds, ratioText(rf).c_str(), dynamic[k].error,
                  dynamic[k].seconds, ratioText(rd).c_str(), particles[k].error,
                  particles[k].seconds, array[k].error, array[k].evaluations, array[k].accepted,
                  array[k].rejected, array[k].seconds);
    out(line);
  }
  Summary sum{median(rk4Fixed),  median(rk4Dynamic),  median(dpFixed),  median(dpDynamic), {}, {},
              maximum(rk4Fixed), maximum(rk4Dynamic), maximum(dpFixed), maximum(dpDynamic)};
  const size_t n = fixed.size();
  for (size_t k = 0; k < 2; ++k) {
    const size_t row = n - 2 + k;
    sum.dpFixedTight[k] = fixed[row].seconds / timeAtError(array, fixed[row].error);
    sum.dpDynamicTight[k] = dynamic[row].seconds / timeAtError(vector, dynamic[row].error);
  }
  std::snprintf(line, sizeof line,
                "\nSummary (medians): RK4 at equal steps, ours / odeint: fixed-size %.2fx, "
                "dynamic %.2fx (target <= 1.0x). Dormand-Prince at equal error, ours / odeint: "
                "fixed-size %.2fx, dynamic %.2fx (target <= 1.2x); at tolerances 1e-11 and "
                "1e-12: fixed-size %.2fx, %.2fx, dynamic %.2fx, %.2fx.\n",
                sum.rk4Fixed, sum.rk4Dynamic, sum.dpFixed, sum.dpDynamic, sum.dpFixedTight[0],
                sum.dpFixedTight[1], sum.dpDynamicTight[0], sum.dpDynamicTight[1]);
  out(line);
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  std::string markdown;
  int repetitions = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
      markdown = argv[++i];
    } else if (std::strcmp(argv[i], "--repetitions") == 0 && i + 1 < argc &&
               std::atoi(argv[i + 1]) > 0) {
      repetitions = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--repetitions N] [--markdown FILE]\n(bad argument '%s')\n",
                   argv[0], argv[i]);
      return 2;
    }
  }
  std::vector<Summary> passes;
  std::ostringstream md;
  for (int pass = 0; pass < repetitions; ++pass) {
    if (repetitions > 1) std::printf("\n## Pass %d of %d\n\n", pass + 1, repetitions);
    md.str("");
    passes.push_back(measure([&](const char* text) {
      std::fputs(text, stdout);
      md << text;
    }));
  }
  std::ostringstream all;
  char line[256];
  if (repetitions > 1) {
    all << "\nEvery pass (ours / odeint; RK4 at equal steps, Dormand-Prince at equal error):\n\n"
           "| pass | RK4 fixed-size | RK4 dynamic | DP fixed-size | DP dynamic | DP fixed-size "
           "1e-11 | 1e-12 | DP dynamic 1e-11 | 1e-12 |\n|---|---|---|---|---|---|---|---|---|\n";
    std::vector<double> cols[8];
    for (size_t p = 0; p < passes.size(); ++p) {
      const Summary& s = passes[p];
      const double v[8] = {s.rk4Fixed,          s.rk4Dynamic,       s.dpFixed,
                           s.dpDynamic,         s.dpFixedTight[0],  s.dpFixedTight[1],
                           s.dpDynamicTight[0], s.dpDynamicTight[1]};
      all << "| " << p + 1;
      for (int c = 0; c < 8; ++c) {
        cols[c].push_back(v[c]);
        std::snprintf(line, sizeof line, " | %.2fx", v[c]);
        all << line;
      }
      all << " |\n";
    }
    all << "| **median**";
    for (auto& c : cols) {
      std::snprintf(line, sizeof line, " | **%.2fx**", median(c));
      all << line;
    }
    all << " |\n";
    std::fputs(all.str().c_str(), stdout);
  }
  // The targets of issue 6, judged on the medians over the passes: RK4 at equal steps <= 1.0x,
  // Dormand-Prince at equal error <= 1.2x, over the rows (median) and at the slowest row.
  {
    std::vector<double> v[8];
    for (const Summary& s : passes) {
      const double x[8] = {s.rk4Fixed, s.rk4Dynamic, s.rk4FixedWorst, s.rk4DynamicWorst,
                           s.dpFixed,  s.dpDynamic,  s.dpFixedWorst,  s.dpDynamicWorst};
      for (int c = 0; c < 8; ++c) v[c].push_back(x[c]);
    }
    const auto verdict = [&](int c, double target) {
      const double m = median(v[c]);
      std::snprintf(line, sizeof line, "%.2fx (%s)", m, m <= target ? "met" : "NOT met");
      return std::string(line);
    };
    all << "\nTargets (issue 6), medians over " << passes.size()
        << (passes.size() == 1 ? " pass" : " passes") << ": RK4 at equal steps <= 1.0x: fixed-size "
        << verdict(0, 1.0) << ", slowest row " << verdict(2, 1.0) << "; dynamic " << verdict(1, 1.0)
        << ", slowest row " << verdict(3, 1.0)
        << ". Dormand-Prince at equal error <= 1.2x: fixed-size " << verdict(4, 1.2)
        << ", slowest tolerance " << verdict(6, 1.2) << "; dynamic " << verdict(5, 1.2)
        << ", slowest tolerance " << verdict(7, 1.2) << ".\n";
    std::fputs(all.str().c_str() + (repetitions > 1 ? all.str().rfind("\nTargets") : 0), stdout);
  }
  if (!markdown.empty()) {
    char command[128];
    std::snprintf(command, sizeof command, "opensim_accuracy_bench --repetitions %d --markdown ",
                  repetitions);
    const std::string passNote =
        repetitions > 1 ? " The tables are the last of the " + std::to_string(repetitions) +
                              " passes; every pass's summary and the medians follow them."
                        : std::string();
    an::writeFileAtomic(markdown, "# Peer comparison: Boost.Odeint\n\nWritten by `" +
                                      std::string(command) + markdown + "` (bench/accuracy)." +
                                      passNote + "\n\n" + md.str() + all.str());
    std::printf("wrote %s\n", markdown.c_str());
  }
  return 0;
}
