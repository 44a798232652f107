// The sweep machinery: ladders, order estimates, the cheapest setting under a tolerance.
#include "analysis/sweep.h"

#include <gtest/gtest.h>

#include <cmath>

namespace opensim::analysis {
namespace {

using sim::Integrator;

// A synthetic scene: error = h^order(method), evaluations = steps per unit time.
RunResult synthetic(const SolverSetting& s) {
  RunResult r;
  const double h = s.adaptive() ? std::pow(s.tolerance, 0.2) : s.step;
  r.error = std::pow(h, sim::order(s.method));
  r.evaluations = (long long)std::llround(sim::forceEvaluationsPerStep(s.method) / h);
  r.seconds = 1e-9 * double(r.evaluations);
  r.stable = true;
  return r;
}

TEST(Sweep, LaddersHalveTheStepAndDivideTheTolerance) {
  SweepPlan plan;
  plan.methods = {Integrator::RK4, Integrator::Dopri5};
  plan.coarsestStep = 0.1;
  plan.halvings = 3;
  plan.minSeconds = 0.0;
  const auto points = sweep("s", plan, synthetic);
  ASSERT_EQ(points.size(), 12u);  // rk4, dopri5-fixed, dopri5: 4 each
  EXPECT_EQ(points[3].setting.step, 0.1 / 8);
  EXPECT_EQ(points[4].setting.label(), "dopri5-fixed");
  EXPECT_EQ(points[8].setting.label(), "dopri5");
  EXPECT_NEAR(points[11].setting.tolerance, 1e-6, 1e-20);
  EXPECT_EQ(labels(points, "s"), (std::vector<std::string>{"rk4", "dopri5-fixed", "dopri5"}));
}

TEST(Sweep, ObservedOrderIsTheLogLogSlopeOverTheUsableRun) {
  SweepPlan plan;
  plan.methods = {Integrator::Heun};
  plan.coarsestStep = 0.5;
  plan.halvings = 6;
  plan.minSeconds = 0.0;
  auto points = sweep("s", plan, synthetic);
  points[3].result.stable = false;  // a blow-up splits the run: 0..2 and 4..6
  const auto estimate = observedOrder(points, 1e-12, 1.0);
  ASSERT_TRUE(estimate.has_value());
  EXPECT_NEAR(estimate->order, 2.0, 1e-3);
  EXPECT_EQ(estimate->points, 3);
  EXPECT_FALSE(observedOrder(points, 1e-12, 1e-12).has_value()) << "nothing under the ceiling";
}

// The per-demo choice in one call: the cheapest setting that meets the tolerance.
TEST(Sweep, ChooseSolverPicksTheCheapestSettingUnderTheTolerance) {
  SweepPlan plan;
  plan.methods = {Integrator::Euler, Integrator::Heun, Integrator::RK4};
  plan.coarsestStep = 0.5;
  plan.halvings = 10;
  plan.minSeconds = 0.0;
  // error <= 1e-6: Euler needs h = 2^-20 (beyond the ladder), Heun h = 2^-10 (2048
  // evaluations), RK4 h = 2^-5 (128 evaluations).
  const auto choice = chooseSolver("s", plan, synthetic, 1e-6);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(choice->setting.method, Integrator::RK4);
  EXPECT_EQ(choice->setting.step, 1.0 / 32.0);
  EXPECT_FALSE(chooseSolver("s", plan, synthetic, 1e-40).has_value());
  const auto all = sweep("s", plan, synthetic);
  EXPECT_EQ(cheapestUnder(all, 1e-6)->setting.step, choice->setting.step);
}

TEST(Sweep, RefusalsAndBlowUpsAreUnstableRunsWithTheirReason) {
  const RunFunction throws = [](const SolverSetting&) -> RunResult {
    throw std::runtime_error("refused: no Jacobian");
  };
  const RunResult r = measure(throws, {Integrator::ImplicitEuler, 0.1, 0.0}, 0.0);
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.note, "refused: no Jacobian");
  EXPECT_TRUE(std::isinf(r.error));
}

}  // namespace
}  // namespace opensim::analysis
