#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/forces.h"

namespace opensim::sim {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParticleSystem, RefusesBadMassesAndPinsBlockedParticles) {
  ParticleSystem s;
  EXPECT_EQ(messageOf([&] {
              s.add({0, 0, 0}, {0, 0, 0}, 0.0);
            }),
            "ParticleSystem::add: mass must be finite and > 0, got 0");
  EXPECT_EQ(messageOf([&] {
              s.add({0, 0, 0}, {0, 0, 0}, -2.0);
            }),
            "ParticleSystem::add: mass must be finite and > 0, got -2");
  EXPECT_THROW(s.add({NAN, 0, 0}), std::invalid_argument);
  const int i = s.add({1, 2, 3}, {1, 0, 0}, 4.0, 1.0);
  EXPECT_EQ(s.size(), 1);
  EXPECT_THROW(s.setMass(i, 0.0), std::invalid_argument);
  s.block(i);
  EXPECT_TRUE(s.isBlocked(i));
  EXPECT_EQ(s.velocity(i), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.inverseMass(i), 0.0);
  EXPECT_EQ(s.mass(i), 4.0);  // still attracts others
  EXPECT_NE(messageOf([&] {
              s.setVelocity(i, {1, 0, 0});
            }).find("particle 0 is blocked"),
            std::string::npos);
  s.unblock(i);
  EXPECT_EQ(s.inverseMass(i), 0.25);
  EXPECT_THROW(s.position(3), std::out_of_range);
}

TEST(Simulation, RefusesBadSteps) {
  Simulation sim;
  sim.particles().add({0, 0, 0});
  for (double dt : {0.0, -0.5, double(NAN), double(INFINITY)}) {
    EXPECT_NE(messageOf([&] { sim.step(dt); }).find("Simulation::step: dt must be finite and > 0"),
              std::string::npos);
  }
  EXPECT_EQ(sim.time(), 0.0);
}

// Whether a blow-up message suggests `m` in its list of methods stable at larger steps.
bool suggests(const std::string& what, Integrator m) {
  const std::string item = std::string(name(m)) + " (stable";
  return what.find(": " + item) != std::string::npos || what.find(", " + item) != std::string::npos;
}

// Two like charges on top of each other: an infinite force. The step must stop with an
// error naming time, particle and integrator, and keep the last finite state.
TEST(Simulation, NonFiniteStateStopsWithAnErrorAndKeepsTheLastFiniteState) {
  Simulation sim(Integrator::Midpoint);
  sim.particles().add({0, 0, 0}, {1, 0, 0}, 1.0, 1.0);
  sim.particles().add({5, 0, 0}, {0, 0, 0}, 1.0, 1.0);
  sim.particles().add({0, 3, 0}, {0, 0, 0}, 1.0, 1.0);
  sim.forces().add<PairwiseCoulomb>(200.0);
  sim.run(2, 0.25);
  sim.particles().setPosition(1, sim.particles().position(0));
  const auto hash = sim.stateHash();
  try {
    sim.step(0.25);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("simulation state became non-finite in step 2 (from t = 0.5 to t = "
                         "0.75): particle 0 has position (",
                         0),
              0u)
        << what;
    EXPECT_NE(what.find("nan"), std::string::npos) << what;
    EXPECT_NE(what.find("under the midpoint integrator with dt = 0.25; try a smaller step"),
              std::string::npos)
        << what;
    // Suggests only methods stable at larger steps than midpoint, never midpoint itself.
    EXPECT_NE(what.find("rk4 (stable to omega h = 2.95"), std::string::npos) << what;
    EXPECT_NE(what.find("implicit-euler (stable to omega h = any)"), std::string::npos) << what;
    EXPECT_FALSE(suggests(what, Integrator::Euler)) << what;
    EXPECT_FALSE(suggests(what, Integrator::Midpoint)) << what;
    EXPECT_TRUE(suggests(what, Integrator::SymplecticEuler)) << what;
    EXPECT_EQ(e.particle(), 0);
    EXPECT_EQ(e.time(), 0.5);
  }
  EXPECT_EQ(sim.stateHash(), hash) << "the state before the failed step is kept";
  EXPECT_EQ(sim.time(), 0.5);
  EXPECT_TRUE(sim.particles().positions().allFinite());
}

// An infinite force on a pinned particle (times its zero inverse mass: NaN) is no blow-up;
// the error names the first FREE particle that went non-finite, and never suggests the
// method in use.
TEST(Simulation, ABlowUpNamesTheFirstFreeParticleNotAPinnedOne) {
  for (Integrator m : {Integrator::RK4, Integrator::Euler}) {
    Simulation sim(m);
    sim.particles().add({0, 0, 0}, {0, 0, 0}, 1.0, 1.0);
    sim.particles().block(0);
    sim.particles().add({0, 0, 0}, {0, 0, 0}, 1.0, 1.0);  // on top of the pinned one
    sim.forces().add<PairwiseCoulomb>(200.0);
    try {
      sim.step(0.1);
      FAIL() << "no error";
    } catch (const SimulationError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.particle(), 1) << what;
      EXPECT_NE(what.find("step 0 "), std::string::npos) << what;
      EXPECT_NE(what.find("particle 1 has"), std::string::npos) << what;
      EXPECT_FALSE(suggests(what, m)) << what;
      EXPECT_TRUE(suggests(what, Integrator::ImplicitEuler)) << what;
    }
    EXPECT_TRUE(sim.particles().positions().allFinite());
  }
}

TEST(Simulation, AfterStepHooksRunAfterTheCollidersAndAThrowKeepsTheState) {
  Simulation sim(Integrator::Euler);
  sim.particles().add({0, 1, 0}, {0, -30, 0});
  sim.colliders().add<PlaneCollider>(Plane({0, 1, 0}, 0.0), 1.0);
  std::vector<double> seen;
  sim.addAfterStep([&](ParticleSystem& ps, double dt) {
    seen.push_back(ps.position(0).y());  // already bounced: above the plane
    EXPECT_DOUBLE_EQ(dt, 0.1);
  });
  sim.step(0.1);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_GE(seen[0], 0.0);
  sim.addAfterStep([](ParticleSystem&, double) { throw std::runtime_error("hook"); });
  const std::uint64_t before = sim.stateHash();
  EXPECT_THROW(sim.step(0.1), std::runtime_error);
  EXPECT_EQ(sim.stateHash(), before);
}

TEST(Simulation, StateHashIsFnv1aAndRunsAreDeterministic) {
  EXPECT_EQ(fnv1a("a", 1), 0xaf63dc4c8601ec8cULL);  // the published FNV-1a 64 test vector
  EXPECT_EQ(fnv1a("", 0), 0xcbf29ce484222325ULL);
  const auto run = [](Integrator m) {
    Simulation sim(m);
    for (int i = 0; i < 6; ++i) sim.particles().add({i * 2.0, 0.1 * i * i, 0}, {0, 0, 0}, 1.0, 1.0);
    sim.particles().block(0);
    SpringList springs;
    for (int i = 0; i < 5; ++i) springs.add(i, i + 1, 2.0, 20.0, 2.0);
    sim.forces().add<SpringForce>(springs);
    sim.forces().add<PairwiseCoulomb>(1.0);
    sim.forces().add<Weight>(Eigen::Vector3d(0, -9, 0));
    sim.run(100, 0.01);
    return sim.stateHash();
  };
  EXPECT_EQ(run(Integrator::RK4), run(Integrator::RK4));
  EXPECT_NE(run(Integrator::RK4), run(Integrator::Heun));
}

TEST(Simulation, EnergiesAndTime) {
  Simulation sim(Integrator::RK4);
  sim.particles().add({0, 0, 0}, {3, 4, 0}, 2.0, 1.0);  // KE = 25
  sim.particles().add({4, 0, 0}, {0, 0, 0}, 1.0, 1.0);  // PE = C q q / r = 50
  EXPECT_DOUBLE_EQ(sim.kineticEnergy(), 25.0);
  EXPECT_DOUBLE_EQ(sim.potentialEnergy(), 0.0) << "no forces, no potential";
  sim.forces().add<PairwiseCoulomb>(200.0);
  sim.forces().add<Viscosity>(0.0);  // defines no potential: contributes nothing
  EXPECT_DOUBLE_EQ(sim.potentialEnergy(), 50.0);
  const double e0 = sim.kineticEnergy() + sim.potentialEnergy();
  sim.run(1000, 1e-3);
  EXPECT_DOUBLE_EQ(sim.time(), 1000 * 1e-3);
  // RK4 at this step conserves the energy of this conservative system far below 1e-6.
  EXPECT_NEAR(sim.kineticEnergy() + sim.potentialEnergy(), e0, 1e-6 * e0);
}

// Demo 1: the inner charges oscillate about their equilibrium, symmetric about 0.
TEST(Simulation, DemoOneChargesOscillateAboutTheirEquilibrium) {
  // Equilibrium of particle 1 at x with particle 2 at -x: the net Coulomb force vanishes.
  const auto net = [](double x) {
    return 1 / ((x + 10) * (x + 10)) - 1 / (4 * x * x) - 1 / ((10 - x) * (10 - x));
  };
  double lo = -9.9, hi = -0.1;  // net > 0 near -10, < 0 near 0
  for (int k = 0; k < 100; ++k) (net(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double equilibrium = 0.5 * (lo + hi);
  Simulation sim(Integrator::RK4);
  for (double x : {-10.0, -5.0, 5.0, 10.0}) sim.particles().add({x, 0, 0}, {0, 0, 0}, 1.0, 1.0);
  sim.particles().block(0);
  sim.particles().block(3);
  sim.forces().add<PairwiseCoulomb>(200.0);
  int crossings = 0;
  double previous = -5.0;
  for (int s = 0; s < 3000; ++s) {
    sim.step(0.01);
    const double x1 = sim.particles().position(1).x(), x2 = sim.particles().position(2).x();
    ASSERT_NEAR(x1, -x2, 1e-9);
    // Starting at rest at -5, energy conservation keeps it on the other side of -5.
    ASSERT_GE(x1, -5.0 - 1e-6);
    crossings += (previous - equilibrium) * (x1 - equilibrium) < 0;
    previous = x1;
  }
  EXPECT_GE(crossings, 4) << "equilibrium at x = " << equilibrium;
}

}  // namespace
}  // namespace opensim::sim
