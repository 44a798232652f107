// The linearly implicit Euler step and the force Jacobians it is built on.
#include "sim/implicit_euler.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "analysis/springs.h"
#include "sim/force_jacobian.h"
#include "sim/forces.h"
#include "sim/integrator.h"
#include "sim/simulation.h"

namespace opensim::sim {
namespace {

// Central differences of the whole force set: d F / d(x or v), 3n x 3n.
Eigen::MatrixXd numericJacobian(const ParticleSystem& s, const ForceSet& forces, bool velocity) {
  const int n = s.size();
  Eigen::MatrixXd J(3 * n, 3 * n);
  Eigen::Matrix3Xd x = s.positions(), v = s.velocities(), fp, fm;
  for (int j = 0; j < n; ++j) {
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix3Xd& z = velocity ? v : x;
      const double d = 1e-5 * std::max(1.0, std::abs(z(a, j)));
      const double original = z(a, j);
      z(a, j) = original + d;
      forces.evaluate(s, x, v, 0.0, fp);
      z(a, j) = original - d;
      forces.evaluate(s, x, v, 0.0, fm);
      z(a, j) = original;
      J.col(3 * j + a) = (fp - fm).reshaped() / (2.0 * d);
    }
  }
  return J;
}

Eigen::MatrixXd analyticJacobian(const ParticleSystem& s, const ForceSet& forces, bool velocity,
                                 bool symmetricDefinite) {
  ForceJacobian jacobian(symmetricDefinite);
  for (int k = 0; k < forces.size(); ++k) {
    EXPECT_TRUE(forces[k].hasJacobians()) << forces[k].name();
    EXPECT_TRUE(forces[k].addJacobians(s, s.positions(), s.velocities(), 0.0, jacobian));
  }
  return velocity ? jacobian.denseVelocity(s.size()) : jacobian.densePosition(s.size());
}

// Random particles with stretched and compressed damped springs, gravitation, Coulomb
// (softened), viscosity, weight.
void randomScene(ParticleSystem& s, ForceSet& forces, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 6; ++i)
    s.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 1.0 + std::abs(u(rng)), u(rng));
  SpringList springs;
  for (int i = 0; i + 1 < s.size(); ++i)
    springs.add(i, i + 1, i % 2 ? 0.5 : 8.0, 3.0 + i, 0.7);  // compressed and stretched
  forces.add<SpringForce>(springs);
  forces.add<PairwiseGravitation>(2.0);
  forces.add<PairwiseCoulomb>(5.0, 0.3);
  forces.add<Viscosity>(0.4);
  forces.add<Weight>(Eigen::Vector3d(0, -9, 0));
}

// The exact Jacobians against central differences, whose error is O(d^2 f''') ~ 1e-10 of
// the forces' scale here; 1e-6 relative leaves room for the cancellation in the quotient.
TEST(ForceJacobians, ExactFormsMatchFiniteDifferences) {
  for (unsigned seed : {1u, 2u, 3u}) {
    ParticleSystem s;
    ForceSet forces;
    randomScene(s, forces, seed);
    for (bool velocity : {false, true}) {
      const Eigen::MatrixXd numeric = numericJacobian(s, forces, velocity);
      const Eigen::MatrixXd exact = analyticJacobian(s, forces, velocity, false);
      EXPECT_LE((exact - numeric).norm(), 1e-6 * (1.0 + numeric.norm()))
          << "seed " << seed << (velocity ? " dF/dv" : " dF/dx");
    }
  }
}

// The symmetric-definite form of the springs' Jacobians: -dF/dx and -dF/dv symmetric and
// positive semidefinite, even with compressed springs.
TEST(ForceJacobians, SpringsSymmetricDefiniteFormIsSymmetricPositiveSemidefinite) {
  ParticleSystem s;
  ForceSet forces;
  randomScene(s, forces, 4);
  ForceSet springsOnly;
  springsOnly.add<SpringForce>(dynamic_cast<const SpringForce&>(forces[0]).springs);
  for (bool velocity : {false, true}) {
    const Eigen::MatrixXd J = analyticJacobian(s, springsOnly, velocity, true);
    EXPECT_LE((J - J.transpose()).norm(), 1e-12 * J.norm());
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(-J).eigenvalues();
    EXPECT_GE(eig.minCoeff(), -1e-10 * J.norm()) << (velocity ? "dF/dv" : "dF/dx");
  }
}

// On a linear problem the linearised step is backward Euler exactly: the step map is
// (I - hA)^-1 with A = [[0, 1], [-w^2, -2 zeta w]].
TEST(ImplicitEuler, IsBackwardEulerOnTheLinearSpring) {
  for (double zeta : {0.0, 0.3}) {
    for (double h : {0.01, 1.0, 100.0}) {
      const Eigen::Matrix2d step = analysis::measuredStepMatrix(Integrator::ImplicitEuler, zeta, h);
      Eigen::Matrix2d A;
      A << 0.0, 1.0, -1.0, -2.0 * zeta;
      const Eigen::Matrix2d expected = (Eigen::Matrix2d::Identity() - h * A).inverse();
      EXPECT_LE((step - expected).norm(), 1e-9) << "zeta " << zeta << " h " << h;
      EXPECT_LT(analysis::spectralRadius(step), 1.0) << "unconditionally stable";
    }
  }
}

// Pinned particles are filtered out of the system: they never move, whatever pulls them.
TEST(ImplicitEuler, BlockedParticlesStayExactlyPut) {
  Simulation sim = analysis::clothScene(2e4, Integrator::ImplicitEuler).sim;
  const Eigen::Matrix3Xd start = sim.particles().positions();
  for (int k = 0; k < 30; ++k) sim.step(1.0 / 30.0);
  for (int i = 1; i < 15; ++i) {
    EXPECT_EQ(sim.particles().position(i), Eigen::Vector3d(start.col(i))) << "particle " << i;
    EXPECT_EQ(sim.particles().velocity(i), Eigen::Vector3d::Zero());
  }
  // The far edge falls (freely, at first: g t^2 / 2 = 4.5 in the first second).
  EXPECT_LT(sim.particles().position(240).y(), start(1, 240) - 3.0) << "the rest falls";
}

// A force without analytic Jacobians: differentiated numerically in a small system (it
// then steps like the equivalent spring), refused by name in a large one.
TEST(ImplicitEuler, DifferentiatesSmallSystemsNumericallyAndRefusesLargeOnes) {
  const auto chain = [](int n, bool behaviour) {
    Simulation sim(Integrator::ImplicitEuler);
    for (int i = 0; i < n; ++i) sim.particles().add({1.5 * i, 0.0, 0.0}, {0.0, 0.1 * i, 0.0});
    sim.particles().block(0);
    SpringList springs;
    for (int i = 0; i + 1 < n; ++i) {
      if (behaviour) {
        sim.forces().add<BehaviourForce>(std::make_shared<DistanceConstraintBehaviour>(1.0),
                                         std::vector<int>{i + 1, i}, 40.0, 0.5);
      } else {
        springs.add(i, i + 1, 1.0, 40.0, 0.5);
      }
    }
    if (!behaviour) sim.forces().add<SpringForce>(springs);
    sim.forces().add<Weight>(Eigen::Vector3d(0, -9, 0));
    return sim;
  };
  Simulation numeric = chain(8, true), analytic = chain(8, false);
  for (int k = 0; k < 20; ++k) {
    numeric.step(0.01);
    analytic.step(0.01);
  }
  // Same equations; the spring form's dropped terms and the differences' O(sqrt(eps))
  // change the step by O(h^2) each: over 20 steps of 0.01, well under 1e-3.
  EXPECT_LE((numeric.particles().positions() - analytic.particles().positions()).norm(), 1e-3);
  EXPECT_TRUE(supports(Integrator::ImplicitEuler, numeric.forces(), 8));

  Simulation large = chain(100, true);
  const auto reason = unsupportedReason(Integrator::ImplicitEuler, large.forces(), 100);
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("BehaviourForce(DistanceConstraint)"), std::string::npos) << *reason;
  for (Integrator m : applicableIntegrators(large.forces(), 100))
    EXPECT_NE(m, Integrator::ImplicitEuler);
  EXPECT_EQ(applicableIntegrators(large.forces(), 100).size(), allIntegrators().size() - 1);
  try {
    large.step(0.01);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("implicit-euler: force 'BehaviourForce(DistanceConstraint)'"),
        std::string::npos)
        << e.what();
  }
  EXPECT_EQ(large.time(), 0.0);
}

TEST(ImplicitEuler, EveryBuiltInForceHasJacobians) {
  ParticleSystem s;
  ForceSet forces;
  randomScene(s, forces, 5);
  for (int k = 0; k < forces.size(); ++k) EXPECT_TRUE(forces[k].hasJacobians()) << forces[k].name();
  EXPECT_TRUE(supports(Integrator::ImplicitEuler, forces, 100000));
  EXPECT_EQ(applicableIntegrators(forces, 100000).size(), allIntegrators().size());
}

}  // namespace
}  // namespace opensim::sim
