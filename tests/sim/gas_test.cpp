// The gas in a box: elastic contacts turn one speed into the Maxwell-Boltzmann distribution
// (Kolmogorov-Smirnov at 1 %), and the pressure measured on the walls is N k T / V (2 %).
#include "sim/gas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/random.h"

namespace opensim::sim {
namespace {

// Free flight between collisions (there are no forces): x += v dt, then the box.
void drift(ParticleSystem& ps, GasBox& box, double dt, int steps) {
  for (int s = 0; s < steps; ++s) {
    ps.positions() += dt * ps.velocities();
    box.resolve(ps, dt);
  }
}

TEST(Gas, ContactsRelaxOneSpeedToMaxwellBoltzmann) {
  const int n = 2000;
  const double critical = 1.628 / std::sqrt(double(n));  // KS at the 1 % level
  for (std::uint64_t seed : {1u, 2u}) {
    Random rng(seed);
    ParticleSystem ps;
    for (int i = 0; i < n; ++i) ps.add(rng.inBox({0, 0, 0}, {1, 1, 1}), rng.onSphere());
    GasBox box({0, 0, 0}, {1, 1, 1}, 0.01);
    const double kT = kineticTemperature(ps);
    EXPECT_GT(maxwellDistance(ps), 10 * critical);  // every speed 1: far from Maxwell-Boltzmann
    drift(ps, box, 2e-3, 1500);                     // 3 s, about 10 collisions a particle
    EXPECT_GT(2 * box.contacts(), 8 * n);           // each particle hit about 10 times
    EXPECT_LT(maxwellDistance(ps), critical) << "seed " << seed;
    EXPECT_NEAR(kineticTemperature(ps), kT, 1e-12 * kT);  // elastic: energy kept
  }
}

TEST(Gas, WallPressureIsNkTOverV) {
  const int n = 1000;
  Random rng(4);
  ParticleSystem ps;
  const Eigen::Vector3d lo(-1, 0, 0), hi(1, 1, 1.5);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = rng.inBox(lo, hi);
    const double vx = rng.normal(0, 2), vy = rng.normal(0, 2), vz = rng.normal(0, 2);
    ps.add(x, {vx, vy, vz}, 1.5);
  }
  GasBox box(lo, hi);  // no contacts: the ideal gas
  drift(ps, box, 5e-3, 4000);
  const double expected = n * kineticTemperature(ps) / box.volume();
  EXPECT_NEAR(box.pressure(), expected, 0.02 * expected);
}

TEST(Gas, RefusesABadBox) {
  EXPECT_THROW(GasBox({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(GasBox({0, 0, 0}, {1, 1, 1}, -0.1), std::invalid_argument);
}

TEST(HardSpheres, AHeadOnCollisionKeepsMomentumAndReversesTheApproachTimesRestitution) {
  for (double e : {1.0, 0.5, 0.0}) {
    ParticleSystem ps;
    ps.add({0, 0, 0}, {2, 0, 0}, 1.0);
    ps.add({0.15, 0, 0}, {-1, 0, 0}, 3.0);  // touching (radius 0.1) and approaching
    HardSpheres spheres(0.1, e);
    spheres.resolve(ps);
    EXPECT_EQ(spheres.contacts(), 1);
    const double momentum = 1.0 * ps.velocity(0).x() + 3.0 * ps.velocity(1).x();
    EXPECT_NEAR(momentum, 2 - 3, 1e-12);
    EXPECT_NEAR(ps.velocity(1).x() - ps.velocity(0).x(), e * 3, 1e-12);  // approach was 3
    spheres.resolve(ps);  // now separating (or at rest together): no second contact
    EXPECT_EQ(spheres.contacts(), 1);
  }
  EXPECT_THROW(HardSpheres(0.1, 1.5), std::invalid_argument);
  EXPECT_THROW(HardSpheres(0), std::invalid_argument);
}

}  // namespace
}  // namespace opensim::sim
