// How the simulation scales. Threads: one pairwise Coulomb evaluation of 2,000 charges on 1
// thread and on every hardware thread (the results are the same bytes, tests/sim/
// task_pool_test.cpp), wall and process CPU time, and their ratio (target >= 1.8x on 2 idle
// cores; on a loaded machine the CPU time shows whether the work itself grew). Flock: one
// step of 1k, 10k and 100k boids at the same density (so the same neighbours a boid), and
// each size's cost per boid against 1k's (1.0 = linear in n). Barnes-Hut: gravitation of
// 2k and 20k particles at theta 0.5 against the direct sum, with its force error (RMS of
// |f - f_direct| over RMS |f_direct|).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "sim/barnes_hut.h"
#include "sim/boids.h"
#include "sim/forces.h"
#include "sim/integrator.h"
#include "sim/random.h"
#include "sim/task_pool.h"

namespace {

using namespace opensim;

sim::ParticleSystem charges(int n) {
  sim::ParticleSystem ps;
  sim::Random rng(1);
  for (int i = 0; i < n; ++i)
    ps.add(rng.inBox({-100, -100, -100}, {100, 100, 100}), Eigen::Vector3d::Zero(), 1.0, 1.0);
  return ps;
}

int hardwareThreads() {
  return std::max(2, int(std::thread::hardware_concurrency()));
}

void BM_CoulombThreads(benchmark::State& state) {
  const sim::ParticleSystem ps = charges(int(state.range(0)));
  const sim::PairwiseCoulomb coulomb(200.0);
  sim::setThreadCount(int(state.range(1)));
  Eigen::Matrix3Xd f(3, ps.size());
  for (auto _ : state) {
    f.setZero();
    coulomb.accumulate(ps, ps.positions(), ps.velocities(), 0, f);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["pairs/s"] = benchmark::Counter(
      0.5 * double(ps.size()) * double(ps.size() - 1) * double(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CoulombThreads)
    ->ArgsProduct({{2000}, {1, hardwareThreads()}})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_FlockStep(benchmark::State& state) {
  const int n = int(state.range(0));
  const double side = std::cbrt(n / 0.5);  // 0.5 boids a unit volume: ~17 in a radius of 2
  sim::ParticleSystem ps;
  sim::Random rng(2);
  for (int i = 0; i < n; ++i) ps.add(rng.inBox({0, 0, 0}, {side, side, side}), rng.onSphere());
  sim::ForceSet forces;
  forces.add<sim::BoidsForce>(sim::BoidRules{});
  sim::Solver solver(sim::Integrator::SymplecticEuler);
  sim::setThreadCount(sim::defaultThreadCount());
  for (auto _ : state) {
    solver.step(ps, forces, 0.02);
    benchmark::DoNotOptimize(ps.positions().data());
  }
}
BENCHMARK(BM_FlockStep)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Gravitation on n particles in a clump and halo, direct (theta < 0) or Barnes-Hut.
void BM_Gravitation(benchmark::State& state) {
  const int n = int(state.range(0));
  sim::ParticleSystem ps;
  sim::Random rng(6);
  for (int i = 0; i < n; ++i) ps.add((i % 4 ? 5 : 40) * rng.inSphere());
  const sim::PairwiseGravitation direct(1, 0.05);
  const sim::BarnesHutForce tree(sim::BarnesHutForce::Law::Gravitation, 1, 0.5, 0.05);
  const bool useTree = state.range(1) != 0;
  sim::setThreadCount(sim::defaultThreadCount());
  Eigen::Matrix3Xd f(3, n);
  for (auto _ : state) {
    f.setZero();
    (useTree ? static_cast<const sim::Force&>(tree) : direct)
        .accumulate(ps, ps.positions(), ps.velocities(), 0, f);
    benchmark::DoNotOptimize(f.data());
  }
  if (useTree) {
    Eigen::Matrix3Xd exact = Eigen::Matrix3Xd::Zero(3, n);
    direct.accumulate(ps, ps.positions(), ps.velocities(), 0, exact);
    state.counters["error"] = (f - exact).norm() / exact.norm();
  }
}
BENCHMARK(BM_Gravitation)
    ->ArgsProduct({{2000, 20000}, {0, 1}})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The first argument of a case's name (BM_X/2000/...): its particle count.
double particles(const std::string& name) {
  return std::stod(name.substr(name.find('/') + 1));
}

// Console output, then each case against its family's first (baseline) run (same name but
// the last argument): wall speed-up,
// process CPU ratio, and CPU per particle (1.00x = linear in n).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration && !run.error_occurred)
        runs_.push_back({run.benchmark_name(), run.GetAdjustedRealTime(), run.GetAdjustedCPUTime(),
                         particles(run.benchmark_name())});
  }
  void printRatios() const {
    std::printf("\n%-50s %12s %12s %9s %9s %14s\n", "case", "wall", "process CPU", "speed-up",
                "CPU ratio", "CPU/particle");
    std::map<std::string, const Entry*> baseline;
    for (const Entry& e : runs_) {
      // The family: the name without its last argument (threads, n, direct/tree).
      const std::string args = e.name.substr(0, e.name.find("/process_time"));
      const std::string family = args.substr(0, args.rfind('/'));
      const Entry* base = baseline.emplace(family, &e).first->second;
      std::printf("%-50s %9.2f ms %9.2f ms %8.2fx %8.2fx %13.2fx\n", e.name.c_str(), e.wall, e.cpu,
                  base->wall / e.wall, e.cpu / base->cpu, (e.cpu / e.n) / (base->cpu / base->n));
    }
  }

 private:
  struct Entry {
    std::string name;
    double wall, cpu, n;
  };
  std::vector<Entry> runs_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
