// The collision demo (thesis 5.1.4): the particle hits the triangle first, leaves it over its
// lower edge, never goes below the plane, and its apex heights on the plane fall by alpha^2
// per bounce (restitution alpha on the normal velocity, energy ~ v^2).
#include <gtest/gtest.h>

#include <cmath>

#include "demos/particle_demo.h"
#include "tests/demos/pinned_solver.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30, kG = 9;
// dt 0.01 splits a frame into 4 steps of 1/120 s.
constexpr double kStep = kFrame / 4;

std::unique_ptr<Demo> makeCollision(const std::vector<std::string>& settings = {}) {
  // The bounds below are RK4's at dt 0.01.
  return makeWithSolver("collision", "rk4", "0.01", settings);
}

struct Bounce {
  double time, y, z;
  double apex;  // y + vy^2 / 2g after it: exact in free flight (RK4 is exact under constant g)
  double apexBefore;
};

// Runs `seconds` and lists every bounce (vertical velocity turning from down to up between
// two frames); checks the particle never goes below the plane.
std::vector<Bounce> bounces(Demo& demo, double seconds) {
  std::vector<Bounce> out;
  const auto& ps = demo.particles();
  double vyBefore = 0, apexBefore = ps.position(0).y();
  for (int f = 0; f < int(seconds / kFrame); ++f) {
    demo.step(kFrame);
    const Eigen::Vector3d x = ps.position(0), v = ps.velocity(0);
    EXPECT_GE(x.y(), -1e-12) << "below the plane at t = " << demo.time();
    const double apex = x.y() + v.y() * v.y() / (2 * kG);
    if (vyBefore < 0 && v.y() > 0) out.push_back({demo.time(), x.y(), x.z(), apex, apexBefore});
    if (v.y() < 0) apexBefore = apex;
    vyBefore = v.y();
  }
  return out;
}

class PlaneBounces : public testing::TestWithParam<std::tuple<double, const char*>> {};

TEST_P(PlaneBounces, HitTheTriangleFirstThenLoseAlphaSquaredOfTheirHeightPerBounce) {
  const auto [alpha, inside] = GetParam();
  auto demo =
      makeCollision({"planeAlpha=" + std::to_string(alpha), std::string("inside=") + inside});
  const auto list = bounces(*demo, 60);
  ASSERT_GE(list.size(), 4u);
  // The first bounce is on the triangle, where x = 0 crosses it: z = 0, y = 60 - 5 (10/50).
  EXPECT_NEAR(list[0].y, 59, 2);
  // It fell straight down x = z = 0 at u = sqrt(2 g 71); the bounce gives it the normal's
  // share of (1 + alpha) u along +z (n_z = 0.0995: the triangle tilts downhill towards +z),
  // which carries it at most that far in the rest of the frame.
  const double fall = std::sqrt(2 * kG * (130 - 59)), nz = 5 / std::hypot(50.0, 5.0);
  EXPECT_GT(list[0].z, 0);
  EXPECT_LT(list[0].z, (1 + 0.4) * fall * nz * kFrame);
  EXPECT_GT(list[0].time, std::sqrt(2 * (130 - 59) / kG) - kFrame);  // free fall from 130

  std::vector<Bounce> plane;
  for (const auto& b : list) {
    if (b.y < 30) plane.push_back(b);
  }
  ASSERT_GE(plane.size(), 3u);
  // It left the triangle over its lower edge z = 40 before reaching the plane.
  EXPECT_GT(plane[0].z, 40);
  // Each bounce keeps alpha of the normal speed u, so the apex falls by alpha^2. The step
  // reflects the end-of-step state, which carries the gravity of the part of the step after
  // impact (tau <= h): apex error alpha (1 + alpha) (u tau + g tau^2 / 2), relative
  // 2 g (1 + alpha) (u h + g h^2/2) / (alpha u^2). A ratio of two apexes adds both errors.
  auto relativeError = [&](double apexBefore) {
    const double u = std::sqrt(2 * kG * apexBefore);
    return 2 * kG * (1 + alpha) * (u * kStep + kG * kStep * kStep / 2) / (alpha * u * u);
  };
  for (size_t n = 0; n + 1 < plane.size() && n < 3; ++n) {
    ASSERT_NEAR(plane[n].apexBefore, n == 0 ? plane[0].apexBefore : plane[n - 1].apex,
                1e-6 * plane[n].apexBefore);  // nothing else happened in between
    const double ratio = plane[n].apex / plane[n].apexBefore;
    const double tolerance = alpha * alpha *
                             (relativeError(plane[n].apexBefore) +
                              (n == 0 ? 0.0 : relativeError(plane[n - 1].apexBefore)));
    EXPECT_NEAR(ratio, alpha * alpha, tolerance + 1e-9) << "plane bounce " << n;
  }
}

// The thesis's restitution 0.8 with both inside tests, and 0.5 to show `planeAlpha` matters.
INSTANTIATE_TEST_SUITE_P(Restitution, PlaneBounces,
                         testing::Values(std::make_tuple(0.8, "edges"),
                                         std::make_tuple(0.8, "area"),
                                         std::make_tuple(0.5, "edges")));

TEST(CollisionDemo, AStartJustAboveTheTriangleHitsItAtOnce) {
  // A start height of 61 is just above the triangle's top corner (y = 60 at z = -10) but
  // still above it at z = 0 (y = 59): the hit comes sooner, after sqrt(2 * 2 / g) s.
  auto demo = makeCollision({"height=61"});
  const auto list = bounces(*demo, 3);
  ASSERT_FALSE(list.empty());
  EXPECT_NEAR(list[0].y, 59, 1);
  EXPECT_GT(list[0].time, std::sqrt(2 * 2 / kG) - 1e-9);
  EXPECT_LE(list[0].time, std::sqrt(2 * 2 / kG) + kFrame + 1e-9);  // seen at the frame's end
}

TEST(CollisionDemo, BadValuesAreRefusedNamingTheParameter) {
  try {
    makeCollision({"planeAlpha=1.5"});
    FAIL() << "planeAlpha=1.5 accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'planeAlpha'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeCollision({"inside=barycentric"}), ParamError);
}

}  // namespace
}  // namespace opensim::demos
