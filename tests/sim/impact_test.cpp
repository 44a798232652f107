// Collisions at the moment of impact (sim/collision.h, ColliderList): energy, restitution,
// several contacts in one step, resting contact. Tolerances come from the analytic ballistic
// motion, which the methods below reproduce exactly under constant gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/collision.h"
#include "sim/forces.h"
#include "sim/simulation.h"

namespace opensim::sim {
namespace {

constexpr double kG = 9.81, kDt = 1.0 / 30.0;
const Plane kFloor({0, 1, 0}, 0.0);

// Exact for constant acceleration: the path over a step is the parabola itself.
constexpr Integrator kExactForGravity[] = {Integrator::Heun, Integrator::Midpoint, Integrator::RK4,
                                           Integrator::VelocityVerlet, Integrator::Dopri5};

Simulation dropped(Integrator m, double height, double alpha, Eigen::Vector3d v = {0.5, 0, 0}) {
  Simulation sim(m);
  sim.particles().add({0, height, 0}, v);
  sim.forces().add<Weight>(Eigen::Vector3d(0, -kG, 0));
  sim.colliders().add<PlaneCollider>(kFloor, alpha);
  return sim;
}

// Energy per unit mass with velocity u.
double energy(const Eigen::Vector3d& x, const Eigen::Vector3d& u) {
  return 0.5 * u.squaredNorm() + kG * x.y();
}

// Issue: an alpha = 1 ball bouncing for 60 s at dt = 1/30 gained 88 % of its energy.
TEST(Impact, ElasticBallOnAPlaneKeepsItsEnergyForAMinute) {
  for (Integrator m : kExactForGravity) {
    Simulation sim = dropped(m, 2.0, 1.0);
    const double e0 = energy(sim.particles().position(0), sim.particles().velocity(0));
    double worst = 0.0;
    int bounces = 0;
    for (int s = 0; s < 1800; ++s) {
      sim.step(kDt);
      bounces += sim.lastCollisions();
      const auto x = sim.particles().position(0);
      ASSERT_GE(x.y(), 0.0) << name(m);
      worst = std::max(worst, std::abs(energy(x, sim.particles().velocity(0)) - e0) / e0);
    }
    EXPECT_GE(bounces, 45) << name(m) << ": 60 s / (2 sqrt(2 H / g)) = 47 bounces";
    EXPECT_LE(worst, 1e-3) << name(m);
  }
}

// Symplectic Euler moves x with the velocity at the step's end, so its stored velocity is
// half a step's velocity change off its path's (IntegratorFacts::endVelocityWeight): its
// energy with the path's velocity v - g h / 2 is what it keeps (its modified energy), and
// the plain energy only oscillates by h g |v| / 2 about it, with no drift.
TEST(Impact, SymplecticEulerBouncesWithoutDrift) {
  Simulation sim = dropped(Integrator::SymplecticEuler, 2.0, 1.0);
  const Eigen::Vector3d lag(0, 0.5 * kG * kDt, 0);
  const double e0 = energy(sim.particles().position(0), sim.particles().velocity(0) - lag);
  const double vMax = std::sqrt(2.0 * kG * 2.0) + kG * kDt;
  double worstPath = 0.0, worstPlain = 0.0;
  for (int s = 0; s < 1800; ++s) {
    sim.step(kDt);
    const auto x = sim.particles().position(0), v = sim.particles().velocity(0);
    ASSERT_GE(x.y(), 0.0);
    // The path's velocity: stored minus half the step's change, -g h.
    worstPath = std::max(worstPath, std::abs(energy(x, v - lag) - e0) / e0);
    worstPlain = std::max(worstPlain, std::abs(energy(x, v) - e0) / e0);
  }
  EXPECT_LE(worstPath, 1e-2);
  EXPECT_LE(worstPlain, (0.5 * kDt * kG * vMax + 0.5 * kG * kG * kDt * kDt / 4) / e0);
}

// Issue: at dt = 1/30 a ball with alpha = 0.9 dropped from 2 m did not bounce at all.
TEST(Impact, ReboundSpeedAndApexFollowTheRestitution) {
  for (Integrator m : {Integrator::VelocityVerlet, Integrator::RK4, Integrator::Dopri5}) {
    for (double alpha : {0.8, 0.9}) {
      for (double height : {0.2, 0.5, 1.0, 2.0}) {
        Simulation sim = dropped(m, height, alpha, Eigen::Vector3d::Zero());
        const double impact = std::sqrt(2.0 * kG * height);
        int bounce = 0;
        for (int s = 0; s < 600 && bounce < 3; ++s) {
          sim.step(kDt);
          if (sim.lastContacts().empty()) continue;
          ASSERT_EQ(sim.lastContacts().size(), 1u) << "one bounce a step this high";
          const Contact& c = sim.lastContacts()[0];
          ++bounce;
          const double expectedIn = impact * std::pow(alpha, bounce - 1);
          EXPECT_NEAR(c.speedIn / expectedIn, 1.0, 1e-3)
              << name(m) << " " << alpha << " " << height;
          EXPECT_NEAR(c.speedOut / expectedIn, alpha, 1e-3)
              << name(m) << " " << alpha << " " << height;
          EXPECT_FALSE(c.resting);
          // The apex of the flight after it, from the state after the step (ballistic).
          const auto x = sim.particles().position(0), v = sim.particles().velocity(0);
          const double apex = x.y() + v.y() * v.y() / (2.0 * kG);
          const double expectedApex = height * std::pow(alpha, 2 * bounce);
          EXPECT_NEAR(apex / expectedApex, 1.0, 1e-3) << name(m) << " " << alpha << " " << height;
        }
        EXPECT_EQ(bounce, 3) << name(m) << " " << alpha << " " << height;
      }
    }
  }
}

// A wall (a triangle in x = 0 standing on the floor) and the floor make a corner: a shot
// into it meets both within one step, for every method, and ends above both with its speed.
TEST(Impact, ACornerShotRecordsBothContactsInOneStep) {
  const Triangle wall({0, 0, -5}, {0, 0, 5}, {0, 5, 0});
  for (Integrator m : allIntegrators()) {
    Simulation sim(m);
    sim.particles().add({0.4, 0.6, 0}, {-30, -30, 1});
    sim.colliders().add<TriangleCollider>(wall, 1.0);
    sim.colliders().add<PlaneCollider>(kFloor, 1.0);
    const double e0 = sim.kineticEnergy();
    sim.step(kDt);
    ASSERT_EQ(sim.lastContacts().size(), 2u) << name(m);
    const Contact& first = sim.lastContacts()[0];
    const Contact& second = sim.lastContacts()[1];
    EXPECT_EQ(first.collider, 0) << "the wall first (x = 0.4 is nearer than y = 0.6)";
    EXPECT_EQ(second.collider, 1);
    EXPECT_NEAR(first.time, 0.4 / 30, 1e-12);
    EXPECT_NEAR(second.time, 0.6 / 30, 1e-12);
    const auto x = sim.particles().position(0), v = sim.particles().velocity(0);
    EXPECT_GT(x.x(), 0.0) << name(m);
    EXPECT_GT(x.y(), 0.0) << name(m);
    EXPECT_NEAR(x.x(), 0.6, 1e-12);
    EXPECT_NEAR(x.y(), 0.4, 1e-12);
    EXPECT_LE((v - Eigen::Vector3d(30, 30, 1)).norm(), 1e-12) << name(m);
    EXPECT_NEAR(sim.kineticEnergy(), e0, 1e-12 * e0) << name(m);
  }
}

// The same corner under gravity with the methods exact for it: energy kept at alpha = 1.
TEST(Impact, ACornerShotUnderGravityLosesNoEnergy) {
  const Triangle wall({0, 0, -5}, {0, 0, 5}, {0, 5, 0});
  for (Integrator m : kExactForGravity) {
    Simulation sim(m);
    sim.particles().add({0.4, 0.6, 0}, {-30, -30, 1});
    sim.forces().add<Weight>(Eigen::Vector3d(0, -kG, 0));
    sim.colliders().add<TriangleCollider>(wall, 1.0);
    sim.colliders().add<PlaneCollider>(kFloor, 1.0);
    const double e0 = energy(sim.particles().position(0), sim.particles().velocity(0));
    sim.step(kDt);
    EXPECT_EQ(sim.lastContacts().size(), 2u) << name(m);
    const auto x = sim.particles().position(0);
    EXPECT_GT(x.x(), 0.0);
    EXPECT_GT(x.y(), 0.0);
    EXPECT_NEAR(energy(x, sim.particles().velocity(0)), e0, 1e-12 * e0) << name(m);
  }
}

// Resting contact: a rebound lifting the particle less than the resting length ends its
// normal motion; one lifting it more bounces, however slow.
TEST(Impact, RestingContactOnlyBelowTheRestingLength) {
  for (double length : {1e-6, 1e-3}) {
    // Dropped from 0.9 of the resting length's rebound height and from 1.1 of it.
    for (double share : {0.9, 1.1}) {
      const double alpha = 0.5;
      Simulation sim = dropped(Integrator::RK4, share * length / (alpha * alpha), alpha);
      sim.colliders().setRestingLength(length);
      const double tc = std::sqrt(2.0 * sim.particles().position(0).y() / kG);
      sim.step(1e-4 + tc);  // the impact, then less than the rebound's flight
      ASSERT_EQ(sim.lastContacts().size(), 1u);
      EXPECT_EQ(sim.lastContacts()[0].resting, share < 1.0) << length << " " << share;
      if (share < 1.0) {
        EXPECT_EQ(sim.particles().position(0).y(), 0.0);
        EXPECT_EQ(sim.particles().velocity(0).y(), 0.0);
      } else {
        EXPECT_GT(sim.particles().position(0).y(), 0.0);
      }
    }
  }
  EXPECT_THROW(ColliderList().setRestingLength(-1.0), std::invalid_argument);
  EXPECT_EQ(ColliderList::kDefaultRestingLength, 1e-6);
}

// Coulomb friction: the tangential velocity loses friction times the normal impulse.
TEST(Impact, FrictionTakesFromTheTangentialVelocity) {
  Simulation sim(Integrator::RK4);
  sim.particles().add({0, 1, 0}, {3, -10, 0});
  auto& floor = sim.colliders().add<PlaneCollider>(kFloor, 0.5);
  floor.friction = 0.1;
  sim.step(0.2);
  ASSERT_EQ(sim.lastContacts().size(), 1u);
  EXPECT_NEAR(sim.particles().velocity(0).y(), 5.0, 1e-12);
  EXPECT_NEAR(sim.particles().velocity(0).x(), 3.0 - 0.1 * 1.5 * 10.0, 1e-12);
  floor.friction = 10.0;  // never reverses it
  sim.particles().setPosition(0, {0, 1, 0});
  sim.particles().setVelocity(0, {3, -10, 0});
  sim.step(0.2);
  EXPECT_NEAR(sim.particles().velocity(0).x(), 0.0, 1e-12);
}

}  // namespace
}  // namespace opensim::sim
