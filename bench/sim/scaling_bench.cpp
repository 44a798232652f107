// How the simulation scales. Threads: one pairwise Coulomb evaluation of 2,000 charges on 1
// thread and on every hardware thread (the results are the same bytes, tests/sim/
// task_pool_test.cpp), wall and process CPU time, and their ratio (target >= 1.8x on 2 idle
// cores; on a loaded machine the CPU time shows whether the work itself grew).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "sim/forces.h"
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

// Console output, then each case's time against its family's first (baseline) run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration && !run.error_occurred)
        runs_.push_back(
            {run.benchmark_name(), run.GetAdjustedRealTime(), run.GetAdjustedCPUTime()});
  }
  void printRatios() const {
    std::printf("\n%-34s %12s %12s %14s %12s\n", "case", "wall", "process CPU", "speed-up",
                "CPU ratio");
    std::map<std::string, const Entry*> baseline;
    for (const Entry& e : runs_) {
      const std::string family = e.name.substr(0, e.name.find('/'));
      const Entry* base = baseline.emplace(family, &e).first->second;
      std::printf("%-34s %9.2f ms %9.2f ms %13.2fx %11.2fx\n", e.name.c_str(), e.wall, e.cpu,
                  base->wall / e.wall, e.cpu / base->cpu);
    }
  }

 private:
  struct Entry {
    std::string name;
    double wall, cpu;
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
