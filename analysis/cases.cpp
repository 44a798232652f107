#include "analysis/cases.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <numbers>
#include <sstream>

namespace opensim::analysis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFrame = 1.0 / 30.0;

// A Dopri5 reference state at `duration`, computed once on first use.
class Reference {
 public:
  Reference(std::function<SpringScene()> make, double duration)
      : make_(std::move(make)), duration_(duration) {}
  const Eigen::Matrix3Xd& positions() {
    if (!done_) {
      SpringScene s = make_();
      SolverSetting{sim::Integrator::Dopri5, kFrame, 1e-10}.applyTo(s.sim.solver());
      const int frames = int(std::lround(duration_ / kFrame));
      for (int k = 0; k < frames; ++k) s.sim.step(duration_ / frames);
      x_ = s.sim.particles().positions();
      done_ = true;
    }
    return x_;
  }

 private:
  std::function<SpringScene()> make_;
  double duration_;
  bool done_ = false;
  Eigen::Matrix3Xd x_;
};

HardCase springSceneCase(const std::string& name, const std::string& what, double ks,
                         double seconds, int halvings,
                         std::function<SpringScene(double, sim::Integrator)> make) {
  HardCase c;
  c.name = name;
  std::ostringstream description;
  description << what << " with ks = " << ks << ", " << seconds << " s from rest";
  c.description = description.str();
  c.errorMeasure = "max particle distance from a dopri5 reference (tolerance 1e-10) / size";
  c.plan.coarsestStep = kFrame;
  c.plan.halvings = halvings;
  c.plan.coarsestTolerance = 1e-2;
  c.plan.adaptiveInterval = kFrame;
  c.orderFloor = 1e-9;
  c.orderCeiling = 1e-3;
  auto reference = std::make_shared<Reference>(
      [make, ks] { return make(ks, sim::Integrator::Dopri5); }, seconds);
  c.run = [=](const SolverSetting& setting) {
    SpringScene s = make(ks, setting.method);
    const double size = s.size;
    return runFor(
        s.sim, setting, seconds,
        [reference, size](const sim::Simulation& sim) {
          return (sim.particles().positions() - reference->positions())
                     .colwise()
                     .norm()
                     .maxCoeff() /
                 size;
        },
        10.0);
  };
  return c;
}

}  // namespace

RunResult runFor(sim::Simulation& sim, const SolverSetting& setting, double duration,
                 const std::function<double(const sim::Simulation&)>& error, double divergedAbove,
                 bool everyStep) {
  RunResult r;
  setting.applyTo(sim.solver());
  sim.solver().resetStats();
  const long long steps = std::max(1LL, (long long)std::ceil(duration / setting.step - 1e-9));
  const double h = duration / double(steps);
  double worst = 0.0;
  const auto start = std::chrono::steady_clock::now();
  try {
    for (long long k = 0; k < steps; ++k) {
      sim.step(h);
      if (!everyStep) continue;
      const double e = error(sim);
      if (!(e <= worst)) worst = e;  // keeps a NaN
      if (!(worst <= divergedAbove)) break;
    }
  } catch (const std::exception& e) {  // blew up, underflowed, or was refused
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.evaluations = sim.solver().stats().evaluations;
    r.note = e.what();
    return r;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.evaluations = sim.solver().stats().evaluations;
  try {
    r.error = everyStep ? worst : error(sim);
  } catch (const std::exception& e) {
    r.note = e.what();
    r.error = std::numeric_limits<double>::infinity();
    return r;
  }
  r.stable = std::isfinite(r.error) && r.error <= divergedAbove;
  if (!r.stable) {
    std::ostringstream msg;
    msg << "diverged: error " << r.error << " > " << divergedAbove;
    r.note = msg.str();
    r.error = std::numeric_limits<double>::infinity();
  }
  return r;
}

HardCase keplerCase(const KeplerOrbit& orbit, int halvings) {
  HardCase c;
  std::ostringstream name;
  name << "kepler-e" << orbit.eccentricity;
  c.name = name.str();
  c.description = "Kepler ellipse, eccentricity " + name.str().substr(8) + ", one orbit";
  c.errorMeasure = "|x(T) - x(0)| / a after one orbit";
  const double T = orbit.period();
  c.plan.coarsestStep = T / 250.0;
  c.plan.halvings = halvings;
  c.plan.adaptiveInterval = T;  // one call, as an ODE solver runs
  c.run = [orbit, T](const SolverSetting& setting) {
    sim::Simulation sim = keplerScene(orbit, setting.method);
    const Eigen::Vector3d x0 = orbit.initial().x;
    return runFor(
        sim, setting, T,
        [&](const sim::Simulation& s) {
          return (s.particles().position(kPlanet) - x0).norm() / orbit.semiMajorAxis;
        },
        10.0);
  };
  return c;
}

HardCase arenstorfCase(int halvings) {
  HardCase c;
  c.name = "arenstorf";
  c.description = "Arenstorf orbit (restricted three-body, rotating frame), one period";
  c.errorMeasure = "|x(T) - x(0)|, return to the start";
  const double T = ArenstorfOrbit::period;
  c.plan.coarsestStep = T / 1000.0;
  c.plan.halvings = halvings;
  c.plan.adaptiveInterval = T;
  c.orderCeiling = 1e-3;  // the two close approaches to the Moon leave larger errors erratic
  c.run = [T](const SolverSetting& setting) {
    sim::Simulation sim = arenstorfScene(setting.method);
    const Eigen::Vector3d x0 = sim.particles().position(0);
    return runFor(
        sim, setting, T,
        [&](const sim::Simulation& s) { return (s.particles().position(0) - x0).norm(); }, 10.0);
  };
  return c;
}

HardCase oscillatorCase(const Oscillator& o, double periods, int halvings) {
  HardCase c;
  c.name = o.zeta > 0 ? "spring-damped" : "spring-undamped";
  std::ostringstream what;
  what << (o.zeta > 0 ? "damped" : "undamped") << " spring, omega " << o.omega << ", zeta "
       << o.zeta << ", " << periods << " periods";
  c.description = what.str();
  c.errorMeasure =
      "max over the steps of max(|x - x_exact|, |v - v_exact| / omega), unit amplitude";
  const double period = 2.0 * kPi / o.omega, T = periods * period;
  c.plan.coarsestStep = period / 8.0;
  c.plan.halvings = halvings;
  c.plan.adaptiveInterval = period / 8.0;  // sampled every eighth of a period
  c.orderCeiling = 1e-1;                   // of a unit amplitude
  c.run = [o, T](const SolverSetting& setting) {
    sim::Simulation sim = oscillatorScene(o, setting.method, 1.0, 0.0);
    return runFor(
        sim, setting, T,
        [&](const sim::Simulation& s) {
          const Eigen::Vector2d exact = o.exact(s.time(), 1.0, 0.0);
          const Eigen::Vector3d x = s.particles().position(kBob), v = s.particles().velocity(kBob);
          return std::max((x - Eigen::Vector3d(exact[0], 0, 0)).norm(),
                          (v - Eigen::Vector3d(exact[1], 0, 0)).norm() / o.omega);
        },
        1e3, true);
  };
  return c;
}

HardCase ropeCase(double ks, double seconds, int halvings) {
  return springSceneCase("rope-ks" + std::to_string(int(ks)), "the thesis's rope (5.1.3)", ks,
                         seconds, halvings, ropeScene);
}

HardCase clothCase(double ks, double seconds, int halvings) {
  return springSceneCase("cloth-ks" + std::to_string(int(ks)), "the thesis's cloth (5.2.5)", ks,
                         seconds, halvings, clothScene);
}

HardCase rutherfordCase(const RutherfordShot& shot, int halvings) {
  HardCase c;
  c.name = "rutherford";
  std::ostringstream what;
  what << "Coulomb close encounter: C " << shot.C << ", speed " << shot.speed
       << ", impact parameter " << shot.impactParameter << ", closest approach "
       << shot.closestApproach() << " from " << shot.startDistance;
  c.description = what.str();
  c.errorMeasure = "|deflection - 2 atan(kappa / (v^2 b))| in radians";
  c.plan.coarsestStep = shot.duration() / 50.0;
  c.plan.halvings = halvings;
  c.plan.adaptiveInterval = shot.duration();
  c.orderCeiling = 1e-2;
  c.run = [shot](const SolverSetting& setting) {
    sim::Simulation sim = rutherfordScene(shot, setting.method);
    return runFor(
        sim, setting, shot.duration(),
        [&](const sim::Simulation& s) {
          const PhasePoint after{s.particles().position(kProjectile),
                                 s.particles().velocity(kProjectile)};
          return std::abs(deflectionAngle(shot.initial(), after, shot.C) - shot.exactAngle());
        },
        kPi);
  };
  return c;
}

std::vector<HardCase> hardCases(bool quick) {
  const int halvings = quick ? 4 : 8;
  std::vector<HardCase> cases;
  cases.push_back(keplerCase(KeplerOrbit{}, halvings));
  cases.push_back(arenstorfCase(halvings));
  cases.push_back(oscillatorCase({1.0, 0.0}, 10.0, halvings));
  cases.push_back(oscillatorCase({1.0, 0.1}, 10.0, halvings));
  cases.push_back(ropeCase(200.0, quick ? 2.0 : 6.0, halvings));
  cases.push_back(ropeCase(20000.0, quick ? 2.0 : 6.0, halvings));
  cases.push_back(clothCase(20000.0, quick ? 1.0 : 2.0, halvings));
  cases.push_back(rutherfordCase(RutherfordShot{}, halvings));
  if (quick)
    for (auto& c : cases) c.plan.minSeconds = 0.0;
  return cases;
}

}  // namespace opensim::analysis
