// Emitters and keyframes (sim/emitter.h, sim/keyframes.h): counts follow the rate and the
// lifetime exactly (rate x time births, rate x lifetime alive), velocities keep to their
// cone, the path is followed, the pool caps the living, and a seed repeats the particles.
#include "sim/emitter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/task_pool.h"

namespace opensim::sim {
namespace {

constexpr double kDt = 1.0 / 30;

// Steps `ps` (no forces: the emitter alone) for `seconds`.
void run(ParticleSystem& ps, Emitter& e, double seconds) {
  const int steps = int(std::lround(seconds / kDt));
  for (int s = 0; s < steps; ++s) {
    ps.setTime(ps.time() + kDt);
    e.update(ps, kDt);
  }
}

TEST(Keyframes, LinearJoinsAndStepHolds) {
  const std::vector<std::pair<double, double>> keys{{1, 10}, {3, 30}};
  const Keyframes<double> linear(keys, Keyframes<double>::Interpolation::Linear);
  const Keyframes<double> step(keys, Keyframes<double>::Interpolation::Step);
  EXPECT_DOUBLE_EQ(linear.at(0), 10);  // before the first key
  EXPECT_DOUBLE_EQ(linear.at(2), 20);
  EXPECT_DOUBLE_EQ(linear.at(9), 30);  // after the last
  EXPECT_DOUBLE_EQ(step.at(2.99), 10);
  EXPECT_DOUBLE_EQ(step.at(3), 30);
  EXPECT_THROW(Keyframes<double>({{1, 0}, {1, 2}}, Keyframes<double>::Interpolation::Linear),
               std::invalid_argument);
}

TEST(Emitter, BirthsAreRateTimesTimeAndTheLivingRateTimesLifetime) {
  ParticleSystem ps;
  EmitterSpec spec;
  spec.rate = 120;
  spec.lifetime = 0.5;
  spec.capacity = 500;
  Emitter e(ps, spec);
  EXPECT_EQ(ps.size(), 500);  // the pool
  run(ps, e, 2);
  EXPECT_NEAR(double(e.born()), 240, 1);      // 120/s for 2 s
  EXPECT_NEAR(e.aliveCount(), 120 * 0.5, 1);  // steady state: rate x lifetime
  for (int k = 0; k < e.capacity(); ++k)
    EXPECT_EQ(ps.isBlocked(e.first() + k), !e.alive(k));  // the parked never move
}

TEST(Emitter, ConeVelocitiesKeepToTheirAngleAndSpeed) {
  ParticleSystem ps;
  EmitterSpec spec;
  spec.burst = 400;
  spec.rate = 0;
  spec.capacity = 400;
  spec.direction = {1, 1, 0};
  spec.angle = 0.3;
  spec.speed = 7;
  Emitter e(ps, spec);
  ASSERT_EQ(e.aliveCount(), 400);  // the burst at t = 0
  const Eigen::Vector3d axis = spec.direction.normalized();
  double widest = 0;
  for (int i = 0; i < ps.size(); ++i) {
    const Eigen::Vector3d v = ps.velocity(i);
    EXPECT_NEAR(v.norm(), 7, 1e-12);
    widest = std::max(widest, std::acos(std::min(1.0, v.normalized().dot(axis))));
  }
  EXPECT_LE(widest, 0.3 + 1e-12);
  EXPECT_GT(widest, 0.25);  // and fills the cone
}

TEST(Emitter, StartStopAndAKeyframedRate) {
  ParticleSystem ps;
  EmitterSpec spec;
  spec.rate = Keyframes<double>({{0, 0}, {1, 60}}, Keyframes<double>::Interpolation::Step);
  spec.start = 0.5;
  spec.stop = 2;
  spec.lifetime = 100;
  spec.capacity = 1000;
  Emitter e(ps, spec);
  run(ps, e, 1);
  EXPECT_EQ(e.born(), 0);  // the rate is 0 until t = 1
  run(ps, e, 2);
  EXPECT_NEAR(double(e.born()), 60, 1);  // 60/s from 1 to the stop at 2
}

TEST(Emitter, BirthsFollowTheEmittersPath) {
  ParticleSystem ps;
  EmitterSpec spec;
  spec.rate = 30;  // one a step, born mid-step
  spec.speed = 0;
  spec.lifetime = 100;
  spec.position = Keyframes<Eigen::Vector3d>({{0, {0, 0, 0}}, {1, {10, 0, 0}}},
                                             Keyframes<Eigen::Vector3d>::Interpolation::Linear);
  Emitter e(ps, spec);
  run(ps, e, 1);
  ASSERT_NEAR(double(e.born()), 30, 1);
  for (int k = 0; k < int(e.born()); ++k)  // birth k at t = (k + 0.5) / 30: x = 10 t
    EXPECT_NEAR(ps.position(e.first() + k).x(), 10 * (k + 0.5) / 30, 1e-9) << k;
}

TEST(Emitter, ThePoolCapsTheLivingAndRespawnKeepsItFull) {
  ParticleSystem ps;
  EmitterSpec spec;
  spec.rate = 1000;
  spec.capacity = 50;
  spec.lifetime = 10;
  Emitter e(ps, spec);
  run(ps, e, 1);
  EXPECT_EQ(e.aliveCount(), 50);
  EXPECT_EQ(e.born(), 50);

  ParticleSystem fountain;
  EmitterSpec f;
  f.rate = 0;
  f.burst = 100;
  f.capacity = 100;
  f.respawn = true;
  f.lifetime = 0.5;
  f.lifetimeSpread = 0.4;
  Emitter g(fountain, f);
  run(fountain, g, 3);
  EXPECT_EQ(g.aliveCount(), 100);
  EXPECT_GT(g.born(), 100 * 3 / 0.9);  // each lives at most 0.9 s
}

TEST(Emitter, TheSameSeedGivesTheSameParticlesAndAnotherStreamOthers) {
  auto positions = [](std::uint64_t stream) {
    ParticleSystem ps;
    EmitterSpec spec;
    spec.shape = EmitterSpec::Shape::Sphere;
    spec.velocity = EmitterSpec::Velocity::Sphere;
    spec.speedSpread = 2;
    spec.speedDistribution = Spread::Normal;
    spec.stream = stream;
    Emitter e(ps, spec);
    run(ps, e, 1);
    return Eigen::Matrix3Xd(ps.positions());
  };
  EXPECT_EQ(positions(0), positions(0));
  EXPECT_NE(positions(0), positions(1));
}

}  // namespace
}  // namespace opensim::sim

namespace opensim::sim {
namespace {

// A pool of several ageing parts (sim/emitter.cpp ages 65,536 slots a task) with respawn and
// spread lifetimes, so deaths and births land in every part each step: the same bytes on one
// thread and on three.
TEST(Emitter, ALargePoolIsTheSameOnAnyThreadCount) {
  const int pool = 200000;
  auto runWith = [pool](int threads) {
    setThreadCount(threads);
    ParticleSystem ps;
    EmitterSpec spec;
    spec.capacity = pool;
    spec.burst = pool;
    spec.respawn = true;
    spec.lifetime = 0.4;
    spec.lifetimeSpread = 0.3;
    spec.velocity = EmitterSpec::Velocity::Sphere;
    Emitter e(ps, spec);
    run(ps, e, 1);
    EXPECT_GT(e.born(), 2 * pool);  // every slot died and was born again at least once
    return ps;
  };
  const ParticleSystem one = runWith(1), three = runWith(3);
  setThreadCount(defaultThreadCount());
  EXPECT_TRUE(one.positions() == three.positions());
  EXPECT_TRUE(one.velocities() == three.velocities());
  EXPECT_TRUE(one.lifetimes() == three.lifetimes());
}

}  // namespace
}  // namespace opensim::sim
