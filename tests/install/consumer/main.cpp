// A program a user of the library would write: a projectile under the weight, stepped with
// RK4, which is exact for a constant acceleration (thesis 3.3), so the analytic answer holds.
#include <opensim/sim/forces.h>
#include <opensim/sim/simulation.h>
#include <opensim/version.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace opensim::sim;
  Simulation sim(Integrator::RK4);
  sim.particles().add({0, 10, 0}, {2, 3, 0});
  sim.forces().add<ConstantAcceleration>(Eigen::Vector3d(0, -9, 0));
  sim.run(100, 0.01);
  const double t = sim.time();
  const Eigen::Vector3d expected(2 * t, 10 + 3 * t - 4.5 * t * t, 0);
  const double error = (sim.particles().position(0) - expected).norm();
  std::printf("OpenSIM %s (%s): t = %g, error %.3g\n", OPENSIM_VERSION, OPENSIM_COMMIT, t, error);
  return std::abs(t - 1.0) < 1e-12 && error < 1e-9 ? 0 : 1;
}
