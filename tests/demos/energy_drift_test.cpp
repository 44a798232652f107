// The energy report's pieces (issue 15): which methods stand beside a demo's solver, and how
// a run's energy change is read.
#include "demos/energy_drift.h"

#include <gtest/gtest.h>

#include <cmath>

namespace opensim::demos {
namespace {

using sim::Integrator;

TEST(EnergyDrift, NeighboursAreTheNextCheaperAndDearerByEvaluationsAStep) {
  const auto all = sim::allIntegrators();
  const Neighbours verlet = costNeighbours(Integrator::VelocityVerlet, all);
  EXPECT_EQ(verlet.cheaper, Integrator::SymplecticEuler);  // 1 evaluation, same kind
  EXPECT_EQ(verlet.dearer, Integrator::RK4);               // 4
  const Neighbours rk4 = costNeighbours(Integrator::RK4, all);
  EXPECT_EQ(rk4.cheaper, Integrator::Heun);  // 2, first-order systems too, order 2
  EXPECT_EQ(rk4.dearer, Integrator::Dopri5);
  const Neighbours euler = costNeighbours(Integrator::Euler, all);
  EXPECT_FALSE(euler.cheaper.has_value());
  EXPECT_EQ(euler.dearer, Integrator::Heun);
  // Implicit Euler is never a neighbour (its real cost is the Jacobian and the solve).
  const Neighbours symplectic = costNeighbours(Integrator::SymplecticEuler, all);
  EXPECT_FALSE(symplectic.cheaper.has_value());
  EXPECT_EQ(symplectic.dearer, Integrator::VelocityVerlet);
  // Only the applicable methods count.
  const std::vector<Integrator> some{Integrator::Euler, Integrator::RK4};
  EXPECT_EQ(costNeighbours(Integrator::RK4, some).cheaper, Integrator::Euler);
}

TEST(EnergyDrift, TheChangeIsTheLargestDeviationFromTheStartOverTheScale) {
  EnergyRun run;
  run.total = {1.0, 1.2, 0.7, 1.0};
  run.scale = 3.0;
  EXPECT_DOUBLE_EQ(EnergyDrift::relativeChange(run), 0.1);  // |0.7 - 1| / 3
  run.note = "blew up";
  EXPECT_TRUE(std::isnan(EnergyDrift::relativeChange(run)));
}

}  // namespace
}  // namespace opensim::demos
