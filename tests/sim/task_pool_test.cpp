// The task pool runs every task once and passes errors on; the threaded pair forces give the
// same bytes for any thread count and agree with a direct sum to rounding.
#include "sim/task_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "sim/forces.h"
#include "sim/random.h"

namespace opensim::sim {
namespace {

TEST(TaskPool, RunsEveryTaskExactlyOnce) {
  TaskPool pool(3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> runs(997);
    pool.run(997, [&](int k) { ++runs[size_t(k)]; });
    for (const auto& r : runs) ASSERT_EQ(r.load(), 1);
  }
}

TEST(TaskPool, NestedRunsAndTheLowestFailureIsRethrown) {
  TaskPool pool(2);
  std::atomic<int> inner{0};
  pool.run(4, [&](int) { pool.run(5, [&](int) { ++inner; }); });
  EXPECT_EQ(inner.load(), 20);
  try {
    pool.run(10, [](int k) {
      if (k == 3 || k == 7) throw std::runtime_error("task " + std::to_string(k));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 3");
  }
  std::atomic<int> after{0};
  pool.run(6, [&](int) { ++after; });  // still usable
  EXPECT_EQ(after.load(), 6);
}

TEST(TaskPool, ThreadCountFromTheEnvironment) {
  ::setenv("OPENSIM_THREADS", "3", 1);
  EXPECT_EQ(defaultThreadCount(), 3);
  for (const char* bad : {"0", "-2", "two", "4x", "5000"}) {
    ::setenv("OPENSIM_THREADS", bad, 1);
    try {
      defaultThreadCount();
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("OPENSIM_THREADS"), std::string::npos) << e.what();
    }
  }
  ::unsetenv("OPENSIM_THREADS");
  EXPECT_GE(defaultThreadCount(), 1);
  EXPECT_THROW(TaskPool(0), std::invalid_argument);
}

// n charges and masses scattered in a cube, with random charges of both signs.
ParticleSystem scattered(int n) {
  ParticleSystem ps;
  Random rng(5);
  for (int i = 0; i < n; ++i)
    ps.add(rng.inBox({-50, -50, -50}, {50, 50, 50}), Eigen::Vector3d::Zero(), rng.uniform(0.5, 2),
           rng.uniform(-1, 1));
  return ps;
}

Eigen::Matrix3Xd forceWithThreads(const Force& force, const ParticleSystem& ps, int threads) {
  setThreadCount(threads);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Constant(3, ps.size(), 0.25);  // other forces' share
  force.accumulate(ps, ps.positions(), ps.velocities(), 0, f);
  return f;
}

// Both sizes: 300 (one block, the plain loop) and 2,000 (16 row blocks).
TEST(ThreadedPairForces, SameBytesForAnyThreadCountAndCloseToADirectSum) {
  for (int n : {300, 2000}) {
    const ParticleSystem ps = scattered(n);
    const PairwiseCoulomb coulomb(200, 0.1);
    const PairwiseGravitation gravitation(3, 0.1);
    for (const Force* force :
         {static_cast<const Force*>(&coulomb), static_cast<const Force*>(&gravitation)}) {
      const Eigen::Matrix3Xd one = forceWithThreads(*force, ps, 1);
      for (int threads : {2, 3, 8}) {
        const Eigen::Matrix3Xd many = forceWithThreads(*force, ps, threads);
        EXPECT_EQ(std::memcmp(one.data(), many.data(), sizeof(double) * size_t(one.size())), 0)
            << force->name() << " n = " << n << ", " << threads << " threads";
      }
      // Each particle's sum over all others, in long double: the half loop's rounding
      // is n ulp of the largest term at most.
      const bool isCoulomb = force == &coulomb;
      double worst = 0, scale = 0;
      for (int j = 0; j < n; ++j) {
        long double s[3] = {0.25L, 0.25L, 0.25L};
        for (int i = 0; i < n; ++i) {
          if (i == j) continue;
          const Eigen::Vector3d d = ps.position(j) - ps.position(i);
          const double r2 = d.squaredNorm() + 0.01;
          const double c =
              isCoulomb ? 200 * ps.charge(i) * ps.charge(j) : -3 * ps.mass(i) * ps.mass(j);
          for (int a = 0; a < 3; ++a) s[a] += (long double)(c)*d[a] / (r2 * std::sqrt(r2));
        }
        for (int a = 0; a < 3; ++a) {
          worst = std::max(worst, std::abs(double(s[a]) - one(a, j)));
          scale = std::max(scale, std::abs(double(s[a])));
        }
      }
      EXPECT_LT(worst, n * 0x1p-52 * scale) << force->name() << " n = " << n;
    }
  }
  setThreadCount(defaultThreadCount());
}

}  // namespace
}  // namespace opensim::sim
