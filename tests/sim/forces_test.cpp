// Forces against hand-computed values, Newton's third law, and potentials whose negative
// gradient is the force.
#include "sim/forces.h"

#include <gtest/gtest.h>

#include <random>

namespace opensim::sim {
namespace {

Eigen::Matrix3Xd forcesOf(const Force& force, const ParticleSystem& s) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, s.size());
  force.accumulate(s, s.positions(), s.velocities(), 0.0, f);
  return f;
}

void expectVector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                  double tol = 1e-12) {
  EXPECT_LE((actual - expected).norm(), tol)
      << "actual (" << actual.transpose() << "), expected (" << expected.transpose() << ")";
}

TEST(Forces, HandComputedValues) {
  ParticleSystem s;
  s.add({0, 0, 0}, {0, 0, 0}, 100.0, 1.0);
  s.add({10, 0, 0}, {1, 2, 3}, 1.0, 1.0);
  // Weight m g.
  auto f = forcesOf(Weight(Eigen::Vector3d(0, -9, 0)), s);
  expectVector(f.col(0), {0, -900, 0});
  expectVector(f.col(1), {0, -9, 0});
  // Viscosity -k v.
  f = forcesOf(Viscosity(0.1), s);
  expectVector(f.col(1), {-0.1, -0.2, -0.3});
  // Gravitation (demo 2): on 2, -G m1 m2 / r^2 along x2 - x1 = -100/100 = -1 in x.
  f = forcesOf(PairwiseGravitation(1.0), s);
  expectVector(f.col(1), {-1, 0, 0});
  expectVector(f.col(0), {1, 0, 0});
  // Coulomb with C = 200, q = 1 at distance 10: 2 units of repulsion.
  f = forcesOf(PairwiseCoulomb(200.0), s);
  expectVector(f.col(1), {2, 0, 0});
  expectVector(f.col(0), {-2, 0, 0});
}

TEST(Forces, DampedSpringByHand) {
  ParticleSystem s;
  s.add({0, 0, 0});
  s.add({3, 4, 0}, {1, 0, 0});
  SpringList springs;
  springs.add(0, 1, 2.0, 10.0, 2.0);
  // |l| = 5, u = (0.6, 0.8, 0); stretch 3; closing speed (v2 - v1).u = 0.6.
  // f2 = -[10 * 3 + 2 * 0.6] u = -31.2 u.
  const auto f = forcesOf(SpringForce(springs), s);
  expectVector(f.col(1), {-18.72, -24.96, 0});
  expectVector(f.col(0), {18.72, 24.96, 0});
}

TEST(Forces, VoxelFieldGivesTheCellsForceInsideAndNothingOutside) {
  VectorField field({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  field(1, 0, 1) = Eigen::Vector3d(3, 4, 5);
  ParticleSystem s;
  s.add({1.5, 0.5, 1.5}, Eigen::Vector3d::Zero(), 7.0);  // mass does not scale it
  s.add({2.0, 0.5, 1.5});                                // on the upper x face: outside
  const auto f = forcesOf(VoxelFieldForce(field), s);
  expectVector(f.col(0), {3, 4, 5});
  expectVector(f.col(1), {0, 0, 0});
}

TEST(Forces, BehaviourFunctionsAreTheWorkedExamples) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    ParticleSystem s;
    s.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
    s.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
    const double ks = 3.0, kd = 0.7, rest = 1.25;
    // C = x1 - x2: f1 = -(ks (x1 - x2) + kd (v1 - v2)), f2 = -f1.
    const BehaviourForce zero(std::make_shared<ZeroLengthSpringBehaviour>(), {0, 1}, ks, kd);
    auto f = forcesOf(zero, s);
    const Eigen::Vector3d expected =
        -(ks * (s.position(0) - s.position(1)) + kd * (s.velocity(0) - s.velocity(1)));
    expectVector(f.col(0), expected);
    expectVector(f.col(1), -expected);
    // C = |x1 - x2| - r is the damped spring of SPEC 2.3.
    const BehaviourForce distance(std::make_shared<DistanceConstraintBehaviour>(rest), {0, 1}, ks,
                                  kd);
    SpringList springs;
    springs.add(0, 1, rest, ks, kd);
    f = forcesOf(distance, s);
    const auto g = forcesOf(SpringForce(springs), s);
    expectVector(f.col(0), g.col(0));
    expectVector(f.col(1), g.col(1));
  }
}

// Random systems: every pairwise force sums to zero (momentum is conserved).
TEST(Forces, PairwiseForcesObeyNewtonsThirdLaw) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  ParticleSystem s;
  for (int i = 0; i < 30; ++i)
    s.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 1.0 + std::abs(u(rng)), u(rng));
  SpringList springs;
  for (int i = 0; i < 29; ++i)
    springs.add(i, (i * 7 + 3) % 30, 2.0, 4.0, 0.5);  // never i: 6i + 3 is odd
  std::vector<std::unique_ptr<Force>> pairwise;
  pairwise.push_back(std::make_unique<PairwiseGravitation>(1.0));
  pairwise.push_back(std::make_unique<PairwiseCoulomb>(200.0));
  pairwise.push_back(std::make_unique<SpringForce>(springs));
  pairwise.push_back(std::make_unique<BehaviourForce>(std::make_shared<ZeroLengthSpringBehaviour>(),
                                                      std::vector<int>{4, 9}, 2.0, 1.0));
  pairwise.push_back(std::make_unique<BehaviourForce>(
      std::make_shared<DistanceConstraintBehaviour>(3.0), std::vector<int>{2, 17}, 2.0, 1.0));
  for (const auto& force : pairwise) {
    const auto f = forcesOf(*force, s);
    const double scale = f.colwise().norm().maxCoeff();
    ASSERT_GT(scale, 0.0) << force->name();
    EXPECT_LE(f.rowwise().sum().norm(), 1e-12 * scale * s.size()) << force->name();
  }
}

// f = -grad U by central differences; the error bound is the O(d^2) truncation.
TEST(Forces, PotentialsAreConsistentWithTheForces) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  ParticleSystem s;
  for (int i = 0; i < 6; ++i)
    s.add({u(rng), u(rng), u(rng)}, Eigen::Vector3d::Zero(), 2.0 + u(rng) / 5, 1.0);
  SpringList springs;
  springs.add(0, 1, 1.0, 3.0, 0.0);
  springs.add(2, 4, 0.5, 1.0, 0.0);
  std::vector<std::unique_ptr<Force>> conservative;
  conservative.push_back(std::make_unique<Weight>(Eigen::Vector3d(0, -9, 1)));
  conservative.push_back(std::make_unique<PairwiseGravitation>(1.0));
  conservative.push_back(std::make_unique<PairwiseCoulomb>(200.0));
  conservative.push_back(std::make_unique<SpringForce>(springs));
  conservative.push_back(std::make_unique<BehaviourForce>(
      std::make_shared<DistanceConstraintBehaviour>(0.5), std::vector<int>{3, 5}, 2.0, 0.0));
  const double d = 1e-5;
  for (const auto& force : conservative) {
    const auto f = forcesOf(*force, s);
    Eigen::Matrix3Xd x = s.positions();
    for (int i = 0; i < s.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        const double x0 = x(a, i);
        x(a, i) = x0 + d;
        const double up = *force->potentialEnergy(s, x);
        x(a, i) = x0 - d;
        const double down = *force->potentialEnergy(s, x);
        x(a, i) = x0;
        EXPECT_NEAR(-(up - down) / (2 * d), f(a, i), 1e-5 * (1.0 + std::abs(f(a, i))))
            << force->name() << " particle " << i << " axis " << a;
      }
    }
  }
  EXPECT_FALSE(Viscosity(0.1).potentialEnergy(s, s.positions()).has_value());
}

TEST(Forces, ForceSetSumsInOrderAndValidatesSprings) {
  ParticleSystem s;
  s.add({0, 0, 0}, {1, 0, 0}, 2.0);
  ForceSet forces;
  forces.add<Weight>(Eigen::Vector3d(0, -9, 0));
  auto& drag = forces.add<Viscosity>(0.5);
  Eigen::Matrix3Xd f;
  forces.evaluate(s, s.positions(), s.velocities(), 0.0, f);
  expectVector(f.col(0), {-0.5, -18, 0});
  drag.k = 1.0;  // the returned reference keeps tuning the force in the set
  forces.evaluate(s, s.positions(), s.velocities(), 0.0, f);
  expectVector(f.col(0), {-1.0, -18, 0});

  SpringList springs;
  springs.add(0, 3, 1.0, 1.0, 0.0);
  forces.add<SpringForce>(springs);
  try {
    forces.validate(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "SpringForce: spring 0 joins particles 0 and 3, but the system has 1 particles");
  }
}

TEST(Forces, RefusesBadInput) {
  SpringList springs;
  try {
    springs.add(4, 4, 1.0, 1.0, 0.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SpringList::add: a spring cannot join particle 4 to itself");
  }
  EXPECT_THROW(springs.add(0, 1, -1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(springs.add(0, 1, 1.0, NAN, 0.0), std::invalid_argument);
  EXPECT_THROW(Viscosity(-1.0), std::invalid_argument);
  EXPECT_THROW(PairwiseGravitation(-1.0), std::invalid_argument);
  EXPECT_THROW(BehaviourForce(std::make_shared<ZeroLengthSpringBehaviour>(), {1}, 1.0, 0.0),
               std::invalid_argument);
  EXPECT_THROW(BehaviourForce(std::make_shared<ZeroLengthSpringBehaviour>(), {1, 1}, 1.0, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace opensim::sim
