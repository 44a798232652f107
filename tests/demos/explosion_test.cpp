// The explosion demo (thesis 5.2.3): with no forces each particle moves at its burst velocity,
// components uniform in [-a/2, a/2); so the centroid stays at the origin (to sampling
// error), the cloud is a cube of half-size a t / 2, and a seed makes it reproducible.
#include <gtest/gtest.h>

#include <cmath>

#include "demos/particle_demo.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;

std::unique_ptr<Demo> makeExplosion(const std::vector<std::string>& settings = {}) {
  return findDemo("explosion").make(settings, Assets::locate());
}

void runUntil(Demo& demo, double t) {
  while (demo.time() < t - 1e-9) demo.step(kFrame);
}

std::uint64_t hashOf(const Demo& demo) {
  return static_cast<const ParticleDemo&>(demo).simulation().stateHash();
}

class Cloud : public testing::TestWithParam<double> {};

TEST_P(Cloud, CentroidStaysAtTheOriginAndTheCloudIsACubeOfHalfSizeATOverTwo) {
  const double a = GetParam();
  auto demo = makeExplosion({"a=" + std::to_string(a)});
  const auto& ps = demo->particles();
  runUntil(*demo, 0.5);
  EXPECT_EQ(ps.positions().cwiseAbs().maxCoeff(), 0) << "nothing moves before the burst";
  EXPECT_EQ(ps.velocities().cwiseAbs().maxCoeff(), 0);

  const double burst = 1, n = ps.size();  // default first = 1 s, then every 4 s
  for (double t : {1.5, 3.0, 4.5}) {
    runUntil(*demo, t);
    const double age = demo->time() - burst;
    // The centroid is age * (mean velocity); each component's mean has standard deviation
    // (a / sqrt(12)) / sqrt(n). Five of them: a chance of 6e-7 per axis to fail by accident.
    const Eigen::Vector3d centroid = ps.positions().rowwise().mean();
    const double sigma = a / std::sqrt(12.0) / std::sqrt(n) * age;
    EXPECT_LT(centroid.cwiseAbs().maxCoeff(), 5 * sigma) << "t = " << t;
    // Extent per axis: velocities are below a/2, so |x| < a age / 2 strictly; and the largest
    // of n uniform draws falls short of a/2 by 5% with probability (1 - 0.025)^n = 3e-6.
    const double half = a / 2 * age;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LE(ps.positions().row(axis).maxCoeff(), half * (1 + 1e-12));
      EXPECT_GE(ps.positions().row(axis).minCoeff(), -half * (1 + 1e-12));
      EXPECT_GT(ps.positions().row(axis).maxCoeff(), 0.95 * half) << "axis " << axis;
      EXPECT_LT(ps.positions().row(axis).minCoeff(), -0.95 * half) << "axis " << axis;
    }
  }
  // The next burst (t = 5) starts the cloud again from the origin.
  runUntil(*demo, 5.5);
  EXPECT_LE(ps.positions().cwiseAbs().maxCoeff(), a / 2 * 0.5 * (1 + 1e-9));
}

// The amplitude is a parameter: 30 gives half the cloud of 60 (the default).
INSTANTIATE_TEST_SUITE_P(Amplitudes, Cloud, testing::Values(60.0, 30.0));

TEST(ExplosionDemo, TheSeedMakesItReproducible) {
  auto one = makeExplosion({"seed=7"}), again = makeExplosion({"seed=7"});
  auto other = makeExplosion({"seed=8"});
  runUntil(*one, 6);  // two bursts
  runUntil(*again, 6);
  runUntil(*other, 6);
  EXPECT_EQ(hashOf(*one), hashOf(*again));
  EXPECT_NE(hashOf(*one), hashOf(*other));
  // Each burst is a fresh draw: the second cloud is not the first one again.
  auto first = makeExplosion({"seed=7"});
  runUntil(*first, 2);  // 1 s after its first burst, as `one` is 1 s after its second
  EXPECT_GT((first->particles().positions() - one->particles().positions()).cwiseAbs().maxCoeff(),
            1);
}

TEST(ExplosionDemo, BadValuesAreRefusedNamingTheParameter) {
  try {
    makeExplosion({"seed=-1"});
    FAIL() << "seed=-1 accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'seed'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeExplosion({"particles=0"}), ParamError);
  EXPECT_THROW(makeExplosion({"a=big"}), ParamError);
}

}  // namespace
}  // namespace opensim::demos
