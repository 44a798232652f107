// The fireworks demo (thesis 5.2.4): the fountain reaches a steady state whose mean height and
// visible fraction match the renewal-theory expectation, and since lifetimes run on simulated
// time the fountain does not depend on the frame rate.
#include <gtest/gtest.h>

#include <cmath>

#include "demos/particle_demo.h"
#include "sim/simulation.h"
#include "tests/demos/pinned_solver.h"

namespace opensim::demos {
namespace {

std::unique_ptr<Demo> makeFireworks(const std::vector<std::string>& settings = {}) {
  // The bounds below are Euler's at dt 1/60.
  return makeWithSolver("fireworks", "euler", "0.016666666666666666", settings);
}

// Steady-state statistics of one spark's height, exact for the demo's scheme. A spark starts
// at the origin with vy uniform in {0..rise-1} and lifetime L0 uniform in [0, 1]; it is seen
// after steps n = 0..N-1 with N = floor(L0 / (fade h)) + 1 (uniform in 1..1/(fade h)), at
// Euler's height y_n = vy n h - g h^2 n (n-1) / 2. By the renewal-reward theorem a random
// moment finds it at y with weight 1 per step: E[f(y)] = sum f(y_n) / sum N over all draws.
// (The continuous limit of the mean is (E[vy] E[D^2]/2 - g E[D^3]/6) / E[D] = 13.3 for the
// thesis's values, D = L0 / fade.)
struct Steady {
  double mean = 0, variance = 0, visible = 0;  // E[y], Var[y], P(y > 0)
};
Steady steadyState(double h, int rise = 40, double g = 9, double fade = 0.3) {
  const int steps = int(std::lround(1 / (fade * h)));
  double count = 0, sum = 0, sum2 = 0, above = 0;
  for (int vy = 0; vy < rise; ++vy) {
    for (int n = 1; n <= steps; ++n) {  // N = n steps seen
      for (int k = 0; k < n; ++k) {
        const double y = vy * k * h - g * h * h * k * (k - 1) / 2;
        sum += y;
        sum2 += y * y;
        above += y > 0;
      }
      count += n;
    }
  }
  Steady s;
  s.mean = sum / count;
  s.variance = sum2 / count - s.mean * s.mean;
  s.visible = above / count;
  return s;
}

struct Sample {
  double mean = 0, visible = 0;
  int snapshots = 0;
};

// Averages of the mean height and of the fraction above the ground over snapshots 3.5 s
// apart: longer than the longest life (1 / fade = 3.33 s), so each snapshot sees sparks
// drawn afresh since the previous one.
Sample sample(Demo& demo, double fps, double from, int snapshots) {
  Sample s;
  const auto& ps = demo.particles();
  for (int k = 0; k < snapshots; ++k) {
    while (demo.time() < from + 3.5 * k - 1e-9) demo.step(1 / fps);
    s.mean += ps.positions().row(1).mean() / snapshots;
    s.visible += (ps.positions().row(1).array() > 0).cast<double>().mean() / snapshots;
    ++s.snapshots;
  }
  return s;
}

class SteadyFountain : public testing::TestWithParam<double> {};

TEST_P(SteadyFountain, TwoLateWindowsMatchTheRenewalExpectation) {
  const double fps = GetParam();
  auto demo = makeFireworks();
  // The solver step: dt 1/60 splits each frame into equal steps no longer than 1/60.
  const double h = 1 / fps / std::ceil(60 / fps - 1e-9);
  const Steady theory = steadyState(h);
  const double n = demo->particles().size();
  const int snapshots = 10;
  // The two windows start after four lifetimes' worth of transient.
  for (double from : {14.0, 14.0 + 3.5 * snapshots}) {
    const Sample s = sample(*demo, fps, from, snapshots);
    // n sparks per snapshot, independent snapshots: standard error sigma / sqrt(n K); four
    // of them (a chance of 6e-5 to fail by accident).
    const double heightError = 4 * std::sqrt(theory.variance / (n * snapshots));
    const double visibleError =
        4 * std::sqrt(theory.visible * (1 - theory.visible) / (n * snapshots));
    EXPECT_NEAR(s.mean, theory.mean, heightError) << "window from " << from << " s";
    EXPECT_NEAR(s.visible, theory.visible, visibleError) << "window from " << from << " s";
  }
}

// 60 fps and 24 fps: different frame lengths and solver steps, the same fountain.
INSTANTIATE_TEST_SUITE_P(FrameRates, SteadyFountain, testing::Values(60.0, 24.0));

TEST(FireworksDemo, TheLookDoesNotDependOnTheFrameRate) {
  // Lifetimes fall per simulated second, so the same solver steps give the same fountain
  // whatever the frame rate: at 30 and 60 fps dt 1/60 gives identical steps, bit for bit.
  auto at30 = makeFireworks({"dt=0.016666666666666666"}),
       at60 = makeFireworks({"dt=0.016666666666666666"});
  while (at30->time() < 5 - 1e-9) at30->step(1.0 / 30);
  while (at60->time() < 5 - 1e-9) at60->step(1.0 / 60);
  const auto& a = static_cast<const ParticleDemo&>(*at30).simulation();
  const auto& b = static_cast<const ParticleDemo&>(*at60).simulation();
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_EQ(a.particles().lifetimes(), b.particles().lifetimes());
  // The steady states for steps 1/60 and 1/72 (24 fps) differ only by Euler's O(h) bias.
  EXPECT_NEAR(steadyState(1.0 / 60).mean, steadyState(1.0 / 72).mean, 0.05);
}

TEST(FireworksDemo, ParametersChangeTheFountain) {
  // rise = 20 halves the launch speeds: the steady fountain is much lower.
  auto low = makeFireworks({"rise=20"});
  const Sample s = sample(*low, 30, 14, 6);
  const Steady theory = steadyState(1.0 / 60, 20);
  EXPECT_LT(theory.mean, steadyState(1.0 / 60).mean / 2);
  EXPECT_NEAR(s.mean, theory.mean, 4 * std::sqrt(theory.variance / (500.0 * 6)));
  // A different seed: a different fountain, the same statistics.
  auto a = makeFireworks({"seed=3"}), b = makeFireworks({"seed=4"});
  a->step(1.0 / 30);
  b->step(1.0 / 30);
  EXPECT_NE(static_cast<const ParticleDemo&>(*a).simulation().stateHash(),
            static_cast<const ParticleDemo&>(*b).simulation().stateHash());
}

TEST(FireworksDemo, BadValuesAreRefusedNamingTheParameter) {
  try {
    makeFireworks({"fade=0"});
    FAIL() << "fade=0 accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'fade'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeFireworks({"rise=1.5"}), ParamError);
}

}  // namespace
}  // namespace opensim::demos
