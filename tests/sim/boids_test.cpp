// Boids: random headings align into a flock (the order parameter rises), and the threaded
// force gives the same bytes on any number of threads.
#include "sim/boids.h"

#include <gtest/gtest.h>

#include <cstring>

#include "sim/integrator.h"
#include "sim/random.h"
#include "sim/task_pool.h"

namespace opensim::sim {
namespace {

ParticleSystem randomFlock(int n, double side, double speed, std::uint64_t seed) {
  ParticleSystem ps;
  Random rng(seed);
  for (int i = 0; i < n; ++i)
    ps.add(rng.inBox({0, 0, 0}, {side, side, side}), speed * rng.onSphere());
  return ps;
}

// The order parameter after 30 s of flight from random headings, with the rules given.
double orderAfter(const BoidRules& rules, std::uint64_t seed) {
  ParticleSystem ps = randomFlock(300, 6, 1, seed);
  ForceSet forces;
  forces.add<BoidsForce>(rules);
  EXPECT_LT(flockOrder(ps.velocities()), 0.2);  // ~ 1/sqrt(300) for random headings
  Solver solver(Integrator::SymplecticEuler);
  for (int step = 0; step < 600; ++step) solver.step(ps, forces, 0.05);
  EXPECT_NEAR(ps.velocities().colwise().norm().mean(), rules.cruise, 0.1);  // speed kept
  return flockOrder(ps.velocities());
}

// The flock may split into groups flying apart, so the whole population's order stays below
// 1; without the alignment rule it stays near random.
TEST(Boids, RandomHeadingsAlignIntoAFlock) {
  BoidRules noAlignment;
  noAlignment.align = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    EXPECT_GT(orderAfter(BoidRules{}, seed), 0.75) << "seed " << seed;
    EXPECT_LT(orderAfter(noAlignment, seed), 0.3) << "seed " << seed;
  }
}

TEST(Boids, SameBytesForAnyThreadCount) {
  const ParticleSystem ps = randomFlock(5000, 20, 1, 3);
  const BoidsForce boids(BoidRules{});
  auto evaluate = [&](int threads) {
    setThreadCount(threads);
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, ps.size());
    boids.accumulate(ps, ps.positions(), ps.velocities(), 0, f);
    return f;
  };
  const Eigen::Matrix3Xd one = evaluate(1), three = evaluate(3);
  EXPECT_GT(one.norm(), 0);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), sizeof(double) * size_t(one.size())), 0);
  setThreadCount(defaultThreadCount());
}

TEST(Boids, FlockOrder) {
  Eigen::Matrix3Xd same(3, 3), opposite(3, 2);
  same << 1, 2, 3, 0, 0, 0, 0, 0, 0;
  opposite << 1, -1, 0, 0, 0, 0;
  EXPECT_DOUBLE_EQ(flockOrder(same), 1);
  EXPECT_DOUBLE_EQ(flockOrder(opposite), 0);
}

}  // namespace
}  // namespace opensim::sim
