// Barnes-Hut against the direct O(n^2) sum: theta = 0 is the direct sum to rounding, the
// error grows with the opening angle and stays small at theta = 0.5, and threads change no bit.
#include "sim/barnes_hut.h"

#include <gtest/gtest.h>

#include <cstring>

#include "sim/forces.h"
#include "sim/random.h"
#include "sim/task_pool.h"

namespace opensim::sim {
namespace {

ParticleSystem cluster(int n) {  // a Plummer-like clump in a sparse halo
  ParticleSystem ps;
  Random rng(6);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = (i % 4 ? 5 : 40) * rng.inSphere();
    ps.add(x, Eigen::Vector3d::Zero(), rng.uniform(0.5, 1.5), rng.uniform(0.5, 1.5));
  }
  return ps;
}

Eigen::Matrix3Xd evaluate(const Force& force, const ParticleSystem& ps) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, ps.size());
  force.accumulate(ps, ps.positions(), ps.velocities(), 0, f);
  return f;
}

// RMS over particles of |f - f_direct| / RMS |f_direct|.
double relativeError(const Eigen::Matrix3Xd& f, const Eigen::Matrix3Xd& direct) {
  return (f - direct).norm() / direct.norm();
}

TEST(BarnesHut, ConvergesToTheDirectSum) {
  const ParticleSystem ps = cluster(2000);
  for (auto law : {BarnesHutForce::Law::Gravitation, BarnesHutForce::Law::Coulomb}) {
    const bool coulomb = law == BarnesHutForce::Law::Coulomb;
    const Eigen::Matrix3Xd direct = coulomb ? evaluate(PairwiseCoulomb(200, 0.05), ps)
                                            : evaluate(PairwiseGravitation(3, 0.05), ps);
    const double k = coulomb ? 200 : 3;
    EXPECT_LT(relativeError(evaluate(BarnesHutForce(law, k, 0, 0.05), ps), direct), 1e-12);
    const double half = relativeError(evaluate(BarnesHutForce(law, k, 0.5, 0.05), ps), direct);
    const double one = relativeError(evaluate(BarnesHutForce(law, k, 1.0, 0.05), ps), direct);
    EXPECT_LT(half, 0.01);
    EXPECT_GT(half, 1e-6);  // it does approximate
    EXPECT_GT(one, half);
  }
}

TEST(BarnesHut, SameBytesForAnyThreadCount) {
  const ParticleSystem ps = cluster(3000);
  const BarnesHutForce force(BarnesHutForce::Law::Gravitation, 1, 0.7);
  setThreadCount(1);
  const Eigen::Matrix3Xd one = evaluate(force, ps);
  setThreadCount(3);
  const Eigen::Matrix3Xd three = evaluate(force, ps);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), sizeof(double) * size_t(one.size())), 0);
  setThreadCount(defaultThreadCount());
}

}  // namespace
}  // namespace opensim::sim
