#include "sim/collision.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/forces.h"
#include "sim/simulation.h"

namespace opensim::sim {
namespace {

const Plane kFloor({0, 1, 0}, 0.0);

TEST(PlaneSegment, CrossingGivesTheCollisionPoint) {
  const auto hit = intersectSegment(kFloor, {1, 3, 0}, {2, -1, 0});
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 0.75);  // t = (k - n.x0) / (n.(x1 - x0)) = -3 / -4
  EXPECT_LE((hit->point - Eigen::Vector3d(1.75, 0, 0)).norm(), 1e-15);
}

TEST(PlaneSegment, EdgeCases) {
  // A step ending exactly on the plane hits at t = 1.
  auto hit = intersectSegment(kFloor, {0, 2, 0}, {0, 0, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->t, 1.0);
  // Leaving the plane, moving parallel above or on it, or coming from behind: no hit.
  EXPECT_FALSE(intersectSegment(kFloor, {0, 0, 0}, {0, 1, 0}));
  EXPECT_FALSE(intersectSegment(kFloor, {0, 1, 0}, {5, 1, 0}));
  EXPECT_FALSE(intersectSegment(kFloor, {0, 0, 0}, {5, 0, 0}));
  EXPECT_FALSE(intersectSegment(kFloor, {0, -2, 0}, {0, -3, 0}));
  EXPECT_FALSE(intersectSegment(kFloor, {0, 1, 0}, {0, 0.5, 0}));
}

TEST(PlaneResponse, ElasticConservesEnergyAndDampedScalesTheNormalSpeed) {
  const Plane tilted(Eigen::Vector3d(1, 2, 2), 3.0);  // normalised to (1,2,2)/3, k = 1
  EXPECT_NEAR(tilted.n.norm(), 1.0, 1e-15);
  EXPECT_NEAR(tilted.k, 1.0, 1e-15);
  const Eigen::Vector3d x(0.1, 0.2, 0.1), v(1.0, -4.0, 0.5);
  const double vn = tilted.n.dot(v);
  const Eigen::Vector3d vt = v - vn * tilted.n;
  const State elastic = reflectElastic(tilted, x, v);
  EXPECT_NEAR(elastic.v.squaredNorm(), v.squaredNorm(), 1e-13);
  for (double alpha : {0.0, 0.4, 0.8, 1.0}) {
    const State s = reflectDamped(tilted, x, v, alpha);
    EXPECT_NEAR(tilted.n.dot(s.v), -alpha * vn, 1e-14) << "v_n' = -alpha v_n, alpha = " << alpha;
    EXPECT_LE((s.v - tilted.n.dot(s.v) * tilted.n - vt).norm(), 1e-14) << "tangent kept";
    EXPECT_NEAR(tilted.signedDistance(s.x), -alpha * tilted.signedDistance(x), 1e-14);
  }
  // The thesis's (1 - alpha) [(v'.n) - k] form would leave an elastic particle moving in.
  EXPECT_GT(tilted.n.dot(reflectDamped(tilted, x, v, 1.0).v), 0.0);
}

TEST(PlaneCollider, ElasticBounceInASimulationConservesKineticEnergy) {
  Simulation sim(Integrator::RK4);
  sim.particles().add({0, 1, 0}, {0.3, -2.0, 0.1});
  sim.colliders().add<PlaneCollider>(kFloor, 1.0);
  const double e0 = sim.kineticEnergy();
  int bounces = 0;
  for (int s = 0; s < 100; ++s) {
    sim.step(0.013);
    bounces += sim.lastCollisions();
    EXPECT_GE(sim.particles().position(0).y(), 0.0);
  }
  EXPECT_EQ(bounces, 1);
  EXPECT_NEAR(sim.kineticEnergy(), e0, 1e-13 * e0);
  EXPECT_NEAR(sim.particles().velocity(0).y(), 2.0, 1e-14);
}

// Dropped on a damped floor under gravity: never below it; for alpha <= 0.9 the bounces
// die out (a real ball's do after sqrt(2H/g)(1 + alpha)/(1 - alpha) = 28 s at 0.9), then it
// rests exactly on the plane with no further bounces. Nearly elastic ones keep bouncing.
TEST(PlaneCollider, BouncesDieOutAndTheParticleRestsWithoutJitterOrSinking) {
  for (Integrator m : allIntegrators()) {
    for (double alpha : {0.0, 0.5, 0.8, 0.9, 0.99, 1.0}) {
      Simulation sim(m);
      sim.particles().add({0, 10, 0}, {1, 0, 0});
      sim.forces().add<Weight>(Eigen::Vector3d(0, -9, 0));
      sim.colliders().add<PlaneCollider>(kFloor, alpha);
      const int steps = 6000;  // 60 s
      int lastUpwardStep = -1;
      for (int s = 0; s < steps; ++s) {
        sim.step(0.01);
        const auto x = sim.particles().position(0), v = sim.particles().velocity(0);
        ASSERT_GE(x.y(), 0.0) << name(m) << " alpha " << alpha << " step " << s;
        if (v.y() > 0.0) lastUpwardStep = s;
      }
      if (alpha <= 0.9) {
        // Settled well before the end: on the plane, no normal motion, sliding on at its
        // tangential speed.
        EXPECT_LT(lastUpwardStep, 4000) << name(m) << " alpha " << alpha;
        EXPECT_EQ(sim.particles().position(0).y(), 0.0) << name(m) << " alpha " << alpha;
        EXPECT_EQ(sim.particles().velocity(0).y(), 0.0);
        EXPECT_NEAR(sim.particles().velocity(0).x(), 1.0, 1e-12);
      } else {
        EXPECT_GT(lastUpwardStep, 5000) << name(m) << " alpha " << alpha << " still bounces";
      }
    }
  }
}

// A step that ends exactly on the plane bounces there; the next step leaves it.
TEST(PlaneCollider, StepEndingExactlyOnThePlaneBouncesOnce) {
  Simulation sim(Integrator::Euler);
  sim.particles().add({0, 1, 0}, {2, -1, 0});
  sim.colliders().add<PlaneCollider>(kFloor, 0.5);
  sim.run(2, 0.5);
  EXPECT_EQ(sim.particles().position(0), Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(sim.particles().velocity(0), Eigen::Vector3d(2, 0.5, 0));
  EXPECT_EQ(sim.lastCollisions(), 1);
  sim.step(0.5);
  EXPECT_EQ(sim.lastCollisions(), 0);
  EXPECT_EQ(sim.particles().position(0), Eigen::Vector3d(3, 0.25, 0));
}

// Moving parallel to the plane, on it or above it, never collides.
TEST(PlaneCollider, MotionParallelToThePlaneNeverCollides) {
  for (double height : {0.0, 0.3}) {
    Simulation sim(Integrator::RK4);
    sim.particles().add({0, height, 0}, {1, 0, -2});
    sim.colliders().add<PlaneCollider>(kFloor, 0.8);
    for (int s = 0; s < 100; ++s) {
      sim.step(0.1);
      ASSERT_EQ(sim.lastCollisions(), 0);
      ASSERT_EQ(sim.particles().position(0).y(), height);
    }
  }
}

TEST(PlaneCollider, AParticleRestingOnThePlaneStaysThere) {
  for (double alpha : {0.0, 0.8, 1.0}) {
    Simulation sim(Integrator::RK4);
    sim.particles().add({0, 0, 0});
    sim.forces().add<Weight>(Eigen::Vector3d(0, -9, 0));
    sim.colliders().add<PlaneCollider>(kFloor, alpha);
    for (int s = 0; s < 500; ++s) {
      sim.step(0.02);
      ASSERT_EQ(sim.particles().position(0).y(), 0.0) << "alpha " << alpha << " step " << s;
      ASSERT_EQ(sim.particles().velocity(0).y(), 0.0) << "alpha " << alpha << " step " << s;
    }
  }
}

class UnitTriangle : public ::testing::Test {
 protected:
  // In z = 0, normal +z.
  Triangle tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bool hits(double x, double y) const {
    return intersectSegment(tri, {x, y, 1}, {x, y, -1}).has_value();
  }
};

TEST_F(UnitTriangle, HitsAndMissesNearEdgesAndVertices) {
  const double e = 1e-9;
  EXPECT_TRUE(hits(0.25, 0.25));
  EXPECT_TRUE(hits(0.5, e));
  EXPECT_FALSE(hits(0.5, -e));
  EXPECT_TRUE(hits(e, 0.5));
  EXPECT_FALSE(hits(-e, 0.5));
  EXPECT_TRUE(hits(0.5 - e, 0.5 - e));  // hypotenuse x + y = 1
  EXPECT_FALSE(hits(0.5 + e, 0.5 + e));
  EXPECT_TRUE(hits(e, e));  // corners
  EXPECT_FALSE(hits(-e, -e));
  EXPECT_TRUE(hits(1 - 2 * e, e));
  EXPECT_FALSE(hits(1 + e, 0));
  EXPECT_FALSE(hits(0, 1 + e));
  EXPECT_TRUE(hits(0.5, 0.0));  // exactly on an edge counts as inside
  // Two-sided: from below as well.
  EXPECT_TRUE(intersectSegment(tri, {0.2, 0.2, -1}, {0.2, 0.2, 1}));
  // A tolerance (a distance) widens it.
  EXPECT_TRUE(intersectSegment(tri, {0.5, -0.01, 1}, {0.5, -0.01, -1}, 0.02));
}

TEST_F(UnitTriangle, EdgeFunctionsAgreeWithTheThesisAreaTestAwayFromEdges) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), 0);
    const Eigen::Vector3d l = tri.barycentric(p);
    EXPECT_NEAR(l.sum(), 1.0, 1e-14);
    if (l.minCoeff() > -1e-3 && l.minCoeff() < 1e-3) continue;  // too near an edge to call
    EXPECT_EQ(tri.contains(p), tri.containsByArea(p, 1e-9)) << p.transpose();
    EXPECT_EQ(tri.contains(p), l.minCoeff() >= 0.0);
  }
}

TEST(Triangle, EdgeFunctionsStayExactFarFromTheOriginWhereTheAreaTestFails) {
  // SPEC 5 item 7: a small triangle far away. 1e-9 outside an edge.
  const Eigen::Vector3d o(1e6, 1e6, 0);
  const Triangle tri(o, o + Eigen::Vector3d(1e-3, 0, 0), o + Eigen::Vector3d(0, 1e-3, 0));
  const Eigen::Vector3d outside = o + Eigen::Vector3d(5e-4, -1e-6, 0);
  EXPECT_FALSE(tri.contains(outside));
  EXPECT_TRUE(tri.contains(o + Eigen::Vector3d(5e-4, 1e-6, 0)));
  // With the demo's tolerance 0.01 the area test accepts points far outside.
  EXPECT_TRUE(tri.containsByArea(o + Eigen::Vector3d(5e-4, -1.0, 0), 0.01));
}

TEST(Triangle, RefusesDegenerateTriangles) {
  try {
    Triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Triangle: degenerate"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Triangle({0, 0, 0}, {0, 0, 0}, {1, 0, 0}), std::invalid_argument);
  EXPECT_THROW(Triangle({0, 0, 0}, {NAN, 0, 0}, {1, 0, 0}), std::invalid_argument);
  EXPECT_THROW(Plane({0, 0, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(PlaneCollider(kFloor, 1.5), std::invalid_argument);
}

// Demo 4: falls from (0, 130, 0) onto the tilted triangle, bounces off it, leaves it and
// bounces on the plane y = 0, never passing through either.
TEST(TriangleCollider, DemoFourFallsOntoTheTriangleThenThePlane) {
  Simulation sim(Integrator::RK4);
  sim.particles().add({0, 130, 0});
  sim.forces().add<Weight>(Eigen::Vector3d(0, -9, 0));
  const Triangle tri({0, 60, -10}, {20, 55, 40}, {-20, 55, 40});
  sim.colliders().add<TriangleCollider>(tri, 0.4, 0.01, TriangleCollider::InsideTest::ThesisArea);
  sim.colliders().add<PlaneCollider>(kFloor, 0.8);
  double firstHit = -1, floorHit = -1;
  for (int s = 0; s < 2000; ++s) {
    const Eigen::Vector3d before = sim.particles().position(0);
    sim.step(0.01);
    const Eigen::Vector3d after = sim.particles().position(0);
    if (sim.lastCollisions() > 0 && firstHit < 0) firstHit = sim.time();
    if (sim.lastCollisions() > 0 && after.y() < 1.0 && floorHit < 0) floorHit = sim.time();
    // Never crosses the triangle's plane inside the triangle (sliding on it, the distance
    // flickers by a few ulps about 0: not a crossing).
    const double d0 = tri.plane().signedDistance(before), d1 = tri.plane().signedDistance(after);
    if ((d0 < -1e-9 && d1 > 1e-9) || (d0 > 1e-9 && d1 < -1e-9)) {
      EXPECT_FALSE(tri.contains(before + d0 / (d0 - d1) * (after - before)));
    }
    ASSERT_GE(after.y(), 0.0);
  }
  // The triangle's plane meets the line x = z = 0 at y = 59: free fall from 130 takes
  // sqrt(2 * 71 / 9) s, detected within one step.
  EXPECT_NEAR(firstHit, std::sqrt(2.0 * 71.0 / 9.0), 0.01 + 1e-9);
  EXPECT_GT(floorHit, firstHit);
  EXPECT_GT(sim.particles().position(0).z(), 0.0) << "the tilt sends it towards +z";
}

}  // namespace
}  // namespace opensim::sim
