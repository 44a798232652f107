// A scene file builds the same simulation as the thesis's listing written in C++: the rope
// (5.1.3) and the charges (5.1.1) as the C++ demos they replaced built them, stepped alike,
// give the same state bit for bit.
#include <gtest/gtest.h>

#include "demos/demo.h"
#include "sim/forces.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

TEST(ThesisListing, RopeSceneIsTheListingBitForBit) {
  sim::Simulation listing(sim::Integrator::VelocityVerlet);
  auto& ps = listing.particles();
  for (int i = 0; i < 20; ++i) ps.add({0, 100, 10.0 * i}, {0, 0, 0}, 1.0);  // (0, 100, i*10)
  sim::SpringList springs;
  for (int i = 0; i + 1 < 20; ++i) springs.add(i, i + 1, 10, 20, 2);  // setConstants(10, 20, 2)
  ps.block(0);
  listing.forces().add<sim::SpringForce>(springs);
  listing.forces().add<sim::Weight>(Eigen::Vector3d(0, -9.0, 0));

  auto scene = findDemo("rope").make({}, Assets::locate());
  for (int frame = 0; frame < 60; ++frame) {
    listing.step(1.0 / 30);
    scene->step(1.0 / 30);
  }
  EXPECT_EQ(scene->simulation().particles().positions(), listing.particles().positions());
  EXPECT_EQ(scene->simulation().particles().velocities(), listing.particles().velocities());
  EXPECT_EQ(scene->simulation().stateHash(), listing.stateHash());
}

TEST(ThesisListing, ChargesSceneIsTheListingBitForBit) {
  sim::Simulation listing(sim::Integrator::VelocityVerlet);
  auto& ps = listing.particles();
  for (double x : {-10.0, -5.0, 5.0, 10.0}) ps.add({x, 0, 0}, {0, 0, 0}, 1.0, 1.0);  // q = 1
  ps.block(0);  // the outer charges are fixed
  ps.block(3);
  listing.forces().add<sim::PairwiseCoulomb>(200.0);  // Force::electric(ps, 200)

  auto scene = findDemo("charges").make({}, Assets::locate());
  for (int frame = 0; frame < 90; ++frame) {
    listing.step(1.0 / 30);
    scene->step(1.0 / 30);
  }
  EXPECT_EQ(scene->simulation().stateHash(), listing.stateHash());
  EXPECT_NE(listing.particles().position(1).x(), -5.0);  // it moved
}

}  // namespace
}  // namespace opensim::demos
