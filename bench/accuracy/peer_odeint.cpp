// Peer comparison with Boost.Odeint on the Kepler problem of the accuracy report (e = 0.9,
// GM = 1, a = 1), over 10 orbits; the error is |x(10 T) - x(0)| (the orbit is periodic).
//   RK4 at equal steps: our plain-ODE path (OdeSolver, an Eigen::VectorXd state and a
//     std::function right-hand side) and our particle path (Solver on a two-particle system,
//     the sun blocked) against odeint's runge_kutta4 with a std::array<double, 4> state (its
//     fastest) and with a std::vector<double> (dynamic, like ours).
//   Dormand-Prince at equal error: our adaptive OdeSolver against odeint's controlled
//     runge_kutta_dopri5 (integrate_adaptive), each over a ladder of tolerances; our time at
//     each of our errors over odeint's time interpolated (log-log) at that error.
// Times are the fastest of repeated runs. Usage: opensim_accuracy_bench [--markdown FILE]
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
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
    const double r2 = y[0] * y[0] + y[1] * y[1];
    const double s = -kOrbit.GM / (r2 * std::sqrt(r2));
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = s * y[0];
    dy[3] = s * y[1];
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
    const double r2 = y[0] * y[0] + y[1] * y[1];
    const double s = -kOrbit.GM / (r2 * std::sqrt(r2));
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = s * y[0];
    dy[3] = s * y[1];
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
  return {std::hypot(y[0] - kStart[0], y[1] - kStart[1]), s, stats.evaluations};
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
  odeint::integrate_adaptive(stepper, Kepler{&calls}, y, 0.0, kDuration, 1e-3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {errorOf(y), s, calls};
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

}  // namespace

int main(int argc, char** argv) {
  std::string markdown;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
      markdown = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--markdown FILE]\n(unknown argument '%s')\n", argv[0],
                   argv[i]);
      return 2;
    }
  }
  std::ostringstream md;
  char line[256];
  const auto out = [&](const char* text) {
    std::fputs(text, stdout);
    md << text;
  };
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

  out("\nDormand-Prince 5(4), adaptive, at equal error: each side over a ladder of tolerances; "
      "our time at each of our errors over odeint's, interpolated log-log at that error.\n\n");
  out("| tolerance | ours Vector4d: error | evaluations | s | / odeint array | ours VectorXd: "
      "error | s | / odeint vector | particles: error | s | odeint array: error | evaluations "
      "| s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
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
                  "| %.0e | %.3g | %lld | %.4g | %s | %.3g | %.4g | %s | %.3g | %.4g | %.3g | %lld "
                  "| %.4g |\n",
                  tolerances[k], fixed[k].error, fixed[k].evaluations, fixed[k].seconds,
                  ratioText(rf).c_str(), dynamic[k].error, dynamic[k].seconds,
                  ratioText(rd).c_str(), particles[k].error, particles[k].seconds, array[k].error,
                  array[k].evaluations, array[k].seconds);
    out(line);
  }
  std::snprintf(line, sizeof line,
                "\nSummary (medians): RK4 at equal steps, ours / odeint: fixed-size %.2fx, "
                "dynamic %.2fx (target <= 1.0x). Dormand-Prince at equal error, ours / odeint: "
                "fixed-size %.2fx, dynamic %.2fx (target <= 1.2x).\n",
                median(rk4Fixed), median(rk4Dynamic), median(dpFixed), median(dpDynamic));
  out(line);
  if (!markdown.empty()) {
    an::writeFileAtomic(markdown,
                        "# Peer comparison: Boost.Odeint\n\nWritten by `opensim_accuracy_bench "
                        "--markdown docs/accuracy/peer_odeint.md` (bench/accuracy).\n\n" +
                            md.str());
    std::printf("wrote %s\n", markdown.c_str());
  }
  return 0;
}
