// Each demo's default solver is the one the measurement picks (issue 6): the cheapest
// integrator and sub-steps in `opensim bench demos`'s sweep that keep the demo's own error
// under its stated tolerance. Changing a demo's physics, measure or tolerance without
// re-choosing its default fails here (regenerate with `opensim bench demos`).
// Covered: every demo whose default came from the sweep (the thesis listings). Not covered: the
// demos whose default states a reason instead (ErrorMeasure::solverReason, a scene's [solver]
// reason: gases, flock, smoke, sparks): their sweeps' RK4 references at 256 steps a frame take
// minutes each, past the CI's budget, so the reason names the test of their own that backs
// it, and TheDemosLeftOutOfTheSweepSayWhy below keeps that list from growing unseen.
#include "demos/solver_choice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "demos/error_measures.h"
#include "sim/integrator.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

const ParamSpec& param(const DemoInfo& d, const std::string& key) {
  for (const auto& p : d.params)
    if (p.key == key) return p;
  throw std::logic_error(d.name + " has no parameter " + key);
}

SolverChoice chooseAtDefaults(const DemoInfo& d, double tolerance) {
  return chooseSolver(d, Assets::locate(), {tolerance, 30, d.defaultSeconds, {}});
}

class DemoSolver : public testing::TestWithParam<std::string> {};

TEST_P(DemoSolver, DefaultIsTheCheapestThatMeetsTheStatedTolerance) {
  const DemoInfo& d = findDemo(GetParam());
  const SolverChoice c = chooseAtDefaults(d, d.accuracy.tolerance);
  ASSERT_NE(c.pick(), nullptr) << choiceText(c);
  const SolverTrial& t = *c.pick();
  EXPECT_LE(t.error, d.accuracy.tolerance);
  EXPECT_EQ(sim::name(t.method), param(d, "integrator").choices.front()) << choiceText(c);
  const double dt = param(d, "dt").defaultValue;
  EXPECT_NEAR(t.dt, dt, 1e-12 * dt) << choiceText(c);
  // Nothing cheaper in the sweep meets the tolerance.
  for (const SolverTrial& other : c.trials) {
    if (other.cost < t.cost) {
      EXPECT_FALSE(other.meets(d.accuracy.tolerance)) << choiceText(c);
    }
  }
}

// The demos whose default solver the sweep chose.
std::vector<std::string> sweptDemoNames() {
  std::vector<std::string> names;
  for (const auto& d : registry())
    if (d.accuracy.solverReason.empty()) names.push_back(d.name);
  return names;
}
INSTANTIATE_TEST_SUITE_P(EverySweptDemo, DemoSolver, testing::ValuesIn(sweptDemoNames()),
                         [](const auto& test) { return test.param; });

TEST(SolverChoice, TheDemosLeftOutOfTheSweepSayWhy) {
  // Leaving the sweep is a choice written here, not a side effect of a scene file; each
  // reason names the test that backs it, and that test exists.
  const std::set<std::string> expected = {"flock", "gases", "smoke", "sparks"};
  std::set<std::string> leftOut;
  const std::filesystem::path source = std::filesystem::path(OPENSIM_SOURCE_ASSETS).parent_path();
  for (const auto& d : registry()) {
    if (d.accuracy.solverReason.empty()) continue;
    leftOut.insert(d.name);
    std::smatch test;
    ASSERT_TRUE(std::regex_search(d.accuracy.solverReason, test, std::regex(R"(tests/\S+\.cpp)")))
        << d.name << ": " << d.accuracy.solverReason;
    EXPECT_TRUE(std::filesystem::exists(source / test.str())) << d.name << ": " << test.str();
  }
  EXPECT_EQ(leftOut, expected);
  EXPECT_GE(sweptDemoNames().size(), 10u);  // the thesis demos (chapter 5) stay in the sweep
}

TEST(SolverChoice, AStricterToleranceNeverCostsLess) {
  const DemoInfo& d = findDemo("rope");
  long long previous = 0;
  for (double tolerance : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const SolverChoice c = chooseAtDefaults(d, tolerance);
    ASSERT_NE(c.pick(), nullptr) << choiceText(c);
    EXPECT_GE(c.pick()->cost, previous) << "tolerance " << tolerance << "\n" << choiceText(c);
    EXPECT_LE(c.pick()->error, tolerance);
    previous = c.pick()->cost;
  }
}

TEST(SolverChoice, ErrorsShrinkWithTheStepAtTheMethodsOrder) {
  // Euler on the charges: halving the step from 32 to 64 sub-steps halves the error (order 1);
  // the measured errors must show it, or the measure is not measuring the solver.
  const DemoInfo& d = findDemo("charges");
  const SolverChoice c = chooseAtDefaults(d, 1e-12);  // nothing meets: every step is tried
  double e32 = 0, e64 = 0;
  for (const auto& t : c.trials) {
    if (t.method != sim::Integrator::Euler) continue;
    if (t.substeps == 32) e32 = t.error;
    if (t.substeps == 64) e64 = t.error;
  }
  ASSERT_GT(e64, 0);
  EXPECT_NEAR(std::log2(e32 / e64), 1.0, 0.15);
}

TEST(SolverChoice, GivesUpWhereTheErrorHasAFloorTheStepDoesNotSet) {
  // A measure stuck at 1% whatever the step (as a grid or the contacts can make one): no step
  // meets 1e-3, and each method stops after 4 rungs without a 10% fall instead of running
  // the whole ladder.
  DemoInfo d = findDemo("explosion");
  d.accuracy.needsReference = false;
  d.accuracy.atFrame = [](const Demo&, const Eigen::Matrix3Xd*) { return 0.01; };
  const SolverChoice c = chooseSolver(d, Assets::locate(), {1e-3, 30, 1, {}});
  EXPECT_EQ(c.pick(), nullptr) << choiceText(c);
  std::map<sim::Integrator, int> tried;
  for (const auto& t : c.trials) ++tried[t.method];
  for (const auto& [method, count] : tried) EXPECT_EQ(count, 5) << sim::name(method);
  EXPECT_EQ(c.trials.back().note, "error stopped falling with the step");
}

TEST(SolverChoice, TheAssignmentsSelectThePick) {
  const SolverChoice c = chooseAtDefaults(findDemo("planets"), 1e-6);
  ASSERT_NE(c.pick(), nullptr);
  const auto a = c.assignments();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], "integrator=" + std::string(sim::name(c.pick()->method)));
  EXPECT_EQ(a[1].substr(0, 3), "dt=");
  EXPECT_DOUBLE_EQ(std::stod(a[1].substr(3)), c.pick()->dt);
  auto demo = findDemo("planets").make(a, Assets::locate());
  demo->step(1.0 / 30);
  EXPECT_NEAR(demo->time(), 1.0 / 30, 1e-15);
  // The demo took exactly the pick's sub-steps in that frame.
  const auto& sim = simulationOf(*demo, "test");
  EXPECT_EQ(sim.integrator(), c.pick()->method);
  EXPECT_EQ(sim.solver().stats().evaluations,
            c.pick()->substeps * sim::forceEvaluationsPerStep(c.pick()->method));
}

TEST(SolverChoice, RefusesSettingsItMustChooseAndBadTolerances) {
  const DemoInfo& d = findDemo("rope");
  for (const char* s : {"integrator=rk4", "dt=0.01"}) {
    try {
      chooseSolver(d, Assets::locate(), {1e-3, 30, 1, {s}});
      ADD_FAILURE() << s << " was accepted";
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(chooseSolver(d, Assets::locate(), {0.0, 30, 1, {}}), ParamError);
  EXPECT_THROW(chooseSolver(d, Assets::locate(), {1e-3, 30, 1, {"ks=-1"}}), ParamError);
}

TEST(SolverChoice, OtherParametersChangeTheChoice) {
  // A rope 100 times stiffer needs more work for the same error than the thesis's rope.
  const DemoInfo& d = findDemo("rope");
  const auto soft = chooseSolver(d, Assets::locate(), {1e-4, 30, 4, {}});
  const auto stiff = chooseSolver(d, Assets::locate(), {1e-4, 30, 4, {"ks=2000"}});
  ASSERT_NE(soft.pick(), nullptr);
  ASSERT_NE(stiff.pick(), nullptr) << choiceText(stiff);
  EXPECT_GT(stiff.pick()->cost, soft.pick()->cost) << choiceText(soft) << choiceText(stiff);
}

}  // namespace
}  // namespace opensim::demos
