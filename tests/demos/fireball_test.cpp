// The fireball demo (thesis 5.2.2) against theory: the centre-pointing field is a potential
// well that keeps every particle inside the grid; the field holds forces, so the mass sets
// the time scale as sqrt(m); the texture changes the look, never the physics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "demos/particle_demo.h"
#include "sim/simulation.h"
#include "tests/demos/pinned_solver.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;

std::unique_ptr<Demo> makeFireball(const std::vector<std::string>& settings = {}) {
  // The bounds below are Euler's at dt 0.01.
  return makeWithSolver("fireball", "euler", "0.01", settings);
}

std::uint64_t hashOf(const Demo& d) {
  return static_cast<const ParticleDemo&>(d).simulation().stateHash();
}

std::string assign(const char* key, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.17g", key, value);
  return buf;
}

TEST(FireballDemo, ParticlesStartOnTheGeosphereWithBoundedSpeeds) {
  auto demo = makeFireball();
  const auto& ps = demo->particles();
  ASSERT_EQ(ps.size(), 162);  // geosphere.ase: an icosahedron subdivided twice
  for (int i = 0; i < ps.size(); ++i) {
    EXPECT_NEAR(ps.position(i).norm(), 50, 1e-4) << i;
    EXPECT_LE(ps.velocity(i).norm(), 16) << i;  // uniform in the ball of radius `speed`
  }
}

TEST(FireballDemo, ParticlesStayInTheGrid) {
  // Each cell holds a force of magnitude F towards the centre. For a field pointing exactly
  // at the centre, W = v^2/2 + (F/m)|x| is conserved, so a particle starting at r0 = 50 with
  // speed <= v0 never goes beyond r0 + v0^2 / (2 F/m). The cell's vector points at the centre
  // from the cell's centre, not the particle's: allow one half cell diagonal (10 sqrt 3).
  // (Euler adds h^2 (F/m)^2 / 2 of W a step: 0.5 over the run, 0.05 in radius; negligible.)
  const double F = 10, m = 1, r0 = 50, v0 = 16, halfDiagonal = 10 * std::sqrt(3.0);
  const double bound = r0 + v0 * v0 / (2 * F / m) + halfDiagonal;
  ASSERT_LT(bound, 100);  // inside the sphere the grid's cube inscribes
  auto demo = makeFireball();
  const auto& ps = demo->particles();
  double farthest = 0, nearest = 1e9;
  for (int f = 0; f < 300; ++f) {
    demo->step(kFrame);
    for (int i = 0; i < ps.size(); ++i) {
      const Eigen::Vector3d x = ps.position(i);
      ASSERT_LT(x.cwiseAbs().maxCoeff(), 100) << "particle " << i << " left at t " << demo->time();
      farthest = std::max(farthest, x.norm());
      nearest = std::min(nearest, x.norm());
    }
  }
  EXPECT_LT(farthest, bound);
  EXPECT_LT(nearest, 10);  // and they do fall through the centre
}

TEST(FireballDemo, MassSetsTheTimeScaleAsSqrtM) {
  // The cells hold forces (thesis: independent of mass), so a = F/m: with m' = 4m the motion
  // from rest is the same, twice as slow. Euler with step 2h on 4m retraces Euler with h on m
  // exactly (x += 2h * v/2, v/2 += 2h F / 4m: factors of 2 are exact in binary).
  auto light = makeFireball({"speed=0", "mass=1", assign("dt", 1.0 / 120)});  // 4 steps a frame
  auto heavy = makeFireball({"speed=0", "mass=4", assign("dt", 1.0 / 60)});   // 2 steps a frame
  for (int f = 0; f < 60; ++f) light->step(kFrame);                           // 2 s
  for (int f = 0; f < 120; ++f) heavy->step(kFrame);                          // 4 s
  const auto& xl = light->particles().positions();
  const auto& xh = heavy->particles().positions();
  EXPECT_LT((xl - xh).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((xl.colwise().norm().array() - 50).abs().maxCoeff(), 10);  // it has moved
  // The mass does change the motion at equal times.
  auto heavyEarly = makeFireball({"speed=0", "mass=4", assign("dt", 1.0 / 60)});
  for (int f = 0; f < 60; ++f) heavyEarly->step(kFrame);
  EXPECT_GT((heavyEarly->particles().positions() - xl).cwiseAbs().maxCoeff(), 5);
}

TEST(FireballDemo, TextureChangesTheLookNotThePhysics) {
  auto textured = makeFireball();
  auto plain = makeFireball({"sets.fireball.style_blend=alpha", "size=60"});
  for (int f = 0; f < 90; ++f) {
    textured->step(kFrame);
    plain->step(kFrame);
  }
  EXPECT_EQ(hashOf(*textured), hashOf(*plain));
}

TEST(FireballDemo, SeedMakesRunsReproducible) {
  auto a = makeFireball({"seed=7"}), b = makeFireball({"seed=7"}), c = makeFireball({"seed=8"});
  for (int f = 0; f < 30; ++f) {
    a->step(kFrame);
    b->step(kFrame);
    c->step(kFrame);
  }
  EXPECT_EQ(hashOf(*a), hashOf(*b));
  EXPECT_NE(hashOf(*a), hashOf(*c));
}

}  // namespace
}  // namespace opensim::demos
