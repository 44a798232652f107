// The physics of the effects written only as scene files (scenes/gases.toml, flock.toml,
// smoke.toml, sparks.toml), each built from its file as `opensim render` builds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "demos/demo.h"
#include "demos/error_measures.h"
#include "scene/scene.h"
#include "sim/boids.h"
#include "sim/collision.h"
#include "sim/gas.h"
#include "tests/scene/scene_test_support.h"

namespace opensim::demos {
namespace {

struct Built {
  sim::Simulation sim;
  scene::Scene scene;
};

std::unique_ptr<Built> buildScene(const char* name, const std::vector<std::string>& set = {}) {
  auto source =
      scene::SceneSource::read(OPENSIM_SOURCE_DIR "/scenes/" + std::string(name) + ".toml");
  source.set(set);
  auto b = std::make_unique<Built>();
  b->scene = source.build(b->sim, scene::testing::assets());
  return b;
}

double param(const scene::Scene& s, const std::string& name) {
  for (const auto& p : s.params)
    if (p.name == name) return p.value;
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

// ---- gases --------------------------------------------------------------------------------

TEST(Gases, OneSpeedRelaxesToMaxwellBoltzmannAndTheWallsFeelNkTOverV) {
  auto b = buildScene("gases");
  auto& sim = b->sim;
  const auto& ps = sim.particles();
  const double n = ps.size(), side = param(b->scene, "side"), radius = param(b->scene, "radius");
  const double critical = 1.628 / std::sqrt(n);  // Kolmogorov-Smirnov at the 1 % level
  const double kT = sim::kineticTemperature(ps);
  EXPECT_GT(sim::maxwellDistance(ps), 10 * critical);  // one speed: far from Maxwell-Boltzmann

  // 20 s: about 19 collisions a molecule. The walls' momentum: 2 m |v_n| a bounce (m (in +
  // out) normal speed), over the box's six faces and the time.
  const double dt = b->scene.dt, seconds = 20;
  double impulse = 0;
  const int steps = int(std::lround(seconds / dt));
  for (int s = 0; s < steps; ++s) {
    sim.step(dt);
    for (const auto& c : sim.lastContacts())
      impulse += ps.mass(c.particle) * (c.speedIn + c.speedOut);
  }
  EXPECT_LT(sim::maxwellDistance(ps), critical);
  EXPECT_NEAR(sim::kineticTemperature(ps), kT, 1e-9 * kT);  // elastic walls and collisions

  const double volume = side * side * side, area = 6 * side * side;
  const double pressure = impulse / (steps * dt * area), ideal = n * kT / volume;
  // Hard spheres of diameter d press harder by the excluded volume, P V / N k T =
  // 1 + (2 pi / 3) n d^3 + ...: the scene keeps that under 1 %.
  const double d = 2 * radius;
  EXPECT_LT(2 * M_PI / 3 * n / volume * d * d * d, 0.01);
  EXPECT_NEAR(pressure, ideal, 0.02 * ideal) << "P = " << pressure << ", N k T / V = " << ideal;

  const Eigen::Vector3d lo(-side / 2, 0.2, -side / 2), hi(side / 2, side + 0.2, side / 2);
  for (int i = 0; i < ps.size(); ++i) {  // the walls held every molecule
    EXPECT_TRUE((ps.position(i).array() >= lo.array() - 1e-12).all() &&
                (ps.position(i).array() <= hi.array() + 1e-12).all())
        << "molecule " << i << " at " << ps.position(i).transpose();
  }
}

// ---- flock --------------------------------------------------------------------------------

struct FlockStats {
  double extent = 0, speed = 0;
};

// The flock's statistics averaged over seconds 4 to 8 (the flock formed), one seed.
FlockStats flockStats(const std::vector<std::string>& settings) {
  auto demo = findDemo("flock").make(settings, Assets::locate());
  FlockStats s;
  int samples = 0;
  for (int frame = 1; frame <= 240; ++frame) {
    demo->step(1.0 / 30);
    if (frame <= 120) continue;
    const auto& ps = demo->simulation().particles();
    s.extent += rmsExtent(ps.positions());
    s.speed += ps.velocities().colwise().norm().mean();
    ++samples;
  }
  s.extent /= samples;
  s.speed /= samples;
  return s;
}

struct Spread {
  double extentMean = 0, extentSd = 0, speedMean = 0, speedSd = 0;
};

// Mean and standard deviation over seeds of the statistics of one solver.
Spread overSeeds(const std::vector<std::string>& settings, int seeds) {
  std::vector<FlockStats> runs;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto s = settings;
    s.push_back("sets.birds.seed=" + std::to_string(seed));
    runs.push_back(flockStats(s));
  }
  Spread out;
  for (const auto& r : runs) out.extentMean += r.extent / seeds, out.speedMean += r.speed / seeds;
  for (const auto& r : runs) {
    out.extentSd += std::pow(r.extent - out.extentMean, 2) / (seeds - 1);
    out.speedSd += std::pow(r.speed - out.speedMean, 2) / (seeds - 1);
  }
  out.extentSd = std::sqrt(out.extentSd);
  out.speedSd = std::sqrt(out.speedSd);
  return out;
}

// Two solvers agree when their means differ by less than 3 standard errors of the difference.
bool agree(double meanA, double sdA, double meanB, double sdB, int seeds) {
  return std::abs(meanA - meanB) < 3 * std::sqrt((sdA * sdA + sdB * sdB) / seeds);
}

TEST(Flock, TheStatisticalMeasureAgreesBetweenCandidateSolversWithinTheirSpread) {
  const int seeds = 5;
  const std::vector<std::string> small{"boids=300"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), small.begin(), small.end());
    return extra;
  };
  const Spread chosen = overSeeds(small, seeds);  // the scene's symplectic Euler
  for (const char* other : {"heun", "rk4"}) {
    const Spread s = overSeeds(with({std::string("integrator=") + other}), seeds);
    EXPECT_TRUE(agree(chosen.extentMean, chosen.extentSd, s.extentMean, s.extentSd, seeds))
        << other << ": extent " << s.extentMean << " +- " << s.extentSd << " against "
        << chosen.extentMean << " +- " << chosen.extentSd;
    EXPECT_TRUE(agree(chosen.speedMean, chosen.speedSd, s.speedMean, s.speedSd, seeds))
        << other << ": mean speed " << s.speedMean << " +- " << s.speedSd << " against "
        << chosen.speedMean << " +- " << chosen.speedSd;
  }
  // The comparison can fail: a flock that likes a faster cruise is told apart.
  const Spread faster = overSeeds(with({"cruise=5"}), seeds);
  EXPECT_FALSE(agree(chosen.speedMean, chosen.speedSd, faster.speedMean, faster.speedSd, seeds));
}

// The mean over the birds of the cosine between a bird's heading and its neighbours' mean
// heading (those within `sight`): about 0 for random headings, 1 in a flock.
double localAlignment(const sim::ParticleSystem& ps, double sight) {
  double sum = 0;
  int counted = 0;
  for (int i = 0; i < ps.size(); ++i) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j = 0; j < ps.size(); ++j)
      if (j != i && (ps.position(j) - ps.position(i)).norm() < sight)
        mean += ps.velocity(j).normalized();
    if (mean.norm() == 0) continue;
    sum += ps.velocity(i).normalized().dot(mean.normalized());
    ++counted;
  }
  return counted ? sum / counted : 0;
}

TEST(Flock, RandomHeadingsAlignWithTheirNeighbours) {
  auto demo = findDemo("flock").make({"boids=500", "sets.birds.angle=180"}, Assets::locate());
  const double sight = 2.5;
  EXPECT_LT(localAlignment(demo->simulation().particles(), sight), 0.3);  // random headings
  for (int frame = 0; frame < 240; ++frame) demo->step(1.0 / 30);
  EXPECT_GT(localAlignment(demo->simulation().particles(), sight), 0.8);
}

// ---- smoke --------------------------------------------------------------------------------

// The acceleration field of the smoke's forces on a puff at rest, f / m = k u(x, t) + lift.
Eigen::Vector3d restAcceleration(const sim::Simulation& sim, const Eigen::Vector3d& x, double t) {
  sim::ParticleSystem probe;
  probe.add(x);
  Eigen::Matrix3Xd f;
  sim.forces().evaluate(probe, probe.positions(), probe.velocities(), t, f);
  return f.col(0);
}

TEST(Smoke, TheFlowHasNoDivergence) {
  auto b = buildScene("smoke");
  const double eddy = param(b->scene, "eddy"), h = 1e-3 * eddy;
  double worst = 0, diagonal = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        const Eigen::Vector3d x(-3 + 1.13 * i, 0.2 + 1.37 * j, -3 + 1.07 * k);
        const double t = 0.7 * (i + j + k);
        Eigen::Matrix3d jacobian;  // central differences, second order in h
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(a);
          jacobian.col(a) =
              (restAcceleration(b->sim, x + e, t) - restAcceleration(b->sim, x - e, t)) / (2 * h);
        }
        // Against the field's own gradient scale |J|: the differences' error is
        // O((h / eddy)^2) = 1e-6 of it.
        const double scale = jacobian.norm();
        worst = std::max(worst, std::abs(jacobian.trace()) / scale);
        diagonal = std::max(diagonal, jacobian.diagonal().cwiseAbs().maxCoeff() / scale);
      }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(diagonal, 0.2);  // the trace cancels: each term alone is of the field's scale
}

TEST(Smoke, InStillAirThePuffsRiseToTheTerminalSpeedLiftOverFollow) {
  // Without the flow, dv/dt = b - k v from rest: v = (b/k)(1 - e^{-kt}) and
  // y = y0 + (b/k)(t - (1 - e^{-kt}) / k), for every puff.
  auto b = buildScene("smoke", {"puffs=50", "swirl=0"});
  const double lift = param(b->scene, "lift"), k = param(b->scene, "follow");
  const Eigen::VectorXd y0 = b->sim.particles().positions().row(1).transpose();
  const double t = 4;
  for (int s = 0; s < int(std::lround(t / b->scene.dt)); ++s) b->sim.step(b->scene.dt);
  const double rise = lift / k * (t - (1 - std::exp(-k * t)) / k);
  const double speed = lift / k * (1 - std::exp(-k * t));
  // Heun's local error is O((k dt)^3) a step: (k dt)^2 = 0.0044 of the motion over the run.
  const Eigen::VectorXd dy = b->sim.particles().positions().row(1).transpose() - y0;
  EXPECT_NEAR(dy.minCoeff(), rise, 5e-3 * rise);
  EXPECT_NEAR(dy.maxCoeff(), rise, 5e-3 * rise);
  EXPECT_NEAR(b->sim.particles().velocities().row(1).mean(), speed, 5e-3 * speed);
}

// ---- sparks -------------------------------------------------------------------------------

TEST(Sparks, NoSparkPassesThroughTheBallAndReboundsKeepTheRestitution) {
  auto b = buildScene("sparks", {"sparks=400"});
  auto& sim = b->sim;
  const auto& ps = sim.particles();
  const double g = param(b->scene, "g"), alpha = param(b->scene, "bounce");
  const double floorAlpha = param(b->scene, "floor_bounce");
  // The ball's faces as outward planes (the geosphere is convex about its centre, the origin).
  const sim::Mesh mesh = *b->scene.colliderShapes.at(0).mesh;
  std::vector<sim::Plane> faces;
  for (const auto& t : mesh.triangles) {
    sim::Triangle tri(mesh.vertices[size_t(t[0])], mesh.vertices[size_t(t[1])],
                      mesh.vertices[size_t(t[2])]);
    faces.push_back(tri.plane().k < 0 ? sim::Plane(-tri.plane().n, -tri.plane().k) : tri.plane());
  }
  auto energy = [&](int i) { return 0.5 * ps.velocity(i).squaredNorm() + g * ps.position(i).y(); };
  std::vector<double> before(size_t(ps.size()));
  int ballBounces = 0, floorBounces = 0;
  for (int s = 0; s < 6 * 60; ++s) {  // 6 s: the whole stream lands
    for (int i = 0; i < ps.size(); ++i) before[size_t(i)] = energy(i);
    sim.step(b->scene.dt);
    for (int i = 0; i < ps.size(); ++i) {
      double outside = -1e300;  // the largest signed distance to a face: < 0 inside the ball
      for (const auto& f : faces) outside = std::max(outside, f.signedDistance(ps.position(i)));
      ASSERT_GT(outside, -1e-9) << "spark " << i << " inside the ball at t = " << sim.time();
      ASSERT_GT(ps.position(i).y(), -50 - 1e-9) << "spark " << i << " under the floor";
      // Energy only ever goes at a bounce: velocity Verlet is exact between them.
      ASSERT_LE(energy(i), before[size_t(i)] + 1e-9 * std::abs(before[size_t(i)]) + 1e-5 * g)
          << "spark " << i << " gained energy at t = " << sim.time();
    }
    for (const auto& c : sim.lastContacts()) {
      if (c.resting) continue;
      const double expected = c.collider == 0 ? alpha : floorAlpha;
      (c.collider == 0 ? ballBounces : floorBounces)++;
      EXPECT_NEAR(c.speedOut, expected * c.speedIn, 1e-9 * c.speedIn);
    }
  }
  EXPECT_GT(ballBounces, 100);  // the stream did hit the ball, and the floor
  EXPECT_GT(floorBounces, 100);
}

}  // namespace
}  // namespace opensim::demos
