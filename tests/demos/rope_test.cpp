// The rope demo (thesis 5.1.3): the pinned end never moves, and with some air drag the rope
// settles hanging straight down in the static equilibrium of its springs.
#include <gtest/gtest.h>

#include <cmath>

#include "demos/particle_demo.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;

std::unique_ptr<Demo> makeRope(const std::vector<std::string>& settings = {}) {
  return findDemo("rope").make(settings, Assets::locate());
}

TEST(RopeDemo, PinnedEndNeverMovesWhileTheRopeFalls) {
  auto demo = makeRope();
  const auto& ps = demo->particles();
  ASSERT_EQ(ps.size(), 20);
  const Eigen::Vector3d pin(0, 100, 0);
  for (int f = 0; f < 300; ++f) {
    demo->step(kFrame);
    ASSERT_EQ(ps.position(0), pin) << "t = " << demo->time();
    ASSERT_EQ(ps.velocity(0), Eigen::Vector3d::Zero());
  }
  // It has fallen: the free end, which started level with the pin, is far below it.
  EXPECT_LT(ps.position(19).y(), 0);
  // The motion stays in the vertical plane x = 0 it started in (no force leaves it).
  EXPECT_LT(ps.positions().row(0).cwiseAbs().maxCoeff(), 1e-12);
}

class Settling : public testing::TestWithParam<double> {};

TEST_P(Settling, HangsInTheStaticEquilibriumOfItsSprings) {
  const double ks = GetParam(), m = 1, g = 9, rest = 10, drag = 0.3;
  auto demo = makeRope({"ks=" + std::to_string(ks), "drag=0.3"});
  const double seconds = 90;
  for (int f = 0; f < int(seconds * 30); ++f) demo->step(kFrame);
  const auto& ps = demo->particles();
  const int n = ps.size();
  // Static equilibrium: spring k carries the weight of the n-1-k particles below it, so its
  // length is rest + (n-1-k) m g / ks and the rope hangs straight down from the pin.
  // Tolerance: air drag f = -k v damps every mode at least at the rate k/(2m) (the springs'
  // own damping only adds to it; the slowest swing, ~1.2 sqrt(g/L) = 0.22 rad/s, stays
  // underdamped), so any deviation decays like A0 exp(-k t/(2m)), A0 = the free end's start
  // distance from its resting place (~335); sqrt(n) for the n modes adding up.
  double length = 0;
  for (int k = 0; k + 1 < n; ++k) length += rest + (n - 1 - k) * m * g / ks;
  const double a0 = std::hypot(rest * (n - 1), length);
  const double tolerance = std::sqrt(double(n)) * a0 * std::exp(-drag / (2 * m) * seconds);
  ASSERT_LT(tolerance, 0.01);
  for (int k = 0; k + 1 < n; ++k) {
    const double expected = rest + (n - 1 - k) * m * g / ks;
    EXPECT_NEAR((ps.position(k + 1) - ps.position(k)).norm(), expected, tolerance)
        << "spring " << k;
  }
  EXPECT_NEAR(ps.position(n - 1).y(), 100 - length, tolerance);
  EXPECT_NEAR(ps.position(n - 1).z(), 0, tolerance);
}

// The thesis's ks = 20 hangs 275.5 long; ks = 40 shows `ks` changes it (232.75).
INSTANTIATE_TEST_SUITE_P(Stiffness, Settling, testing::Values(20.0, 40.0));

TEST(RopeDemo, WithoutDragTheSpringDampingAloneKeepsItSwinging) {
  // The springs damp only motion along them (rate kd w^2 / (2 ks) per mode, 0.006/s for the
  // slowest), so after 30 s the thesis's rope still moves: kinetic energy far from zero.
  auto demo = makeRope();
  for (int f = 0; f < 900; ++f) demo->step(kFrame);
  EXPECT_GT(static_cast<const ParticleDemo&>(*demo).simulation().kineticEnergy(), 100);
}

TEST(RopeDemo, BadValuesAreRefusedNamingTheParameter) {
  try {
    makeRope({"particles=1"});
    FAIL() << "particles=1 accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'particles'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeRope({"ks=stiff"}), ParamError);
  EXPECT_THROW(makeRope({"particles=2.5"}), ParamError);
}

}  // namespace
}  // namespace opensim::demos
