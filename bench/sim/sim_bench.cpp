// Steps a cloth spring grid (16x16, 64x64, 256x256) and pairwise Coulomb (n = 100, 500,
// 2000) with RK4, through the library and through plain loops over flat arrays doing the
// same arithmetic (bench/sim/plain_loops.h), in the same run. Reports particle-steps per
// second and, at the end, each library/plain time ratio (target: <= 1.3).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/sim/plain_loops.h"
#include "sim/forces.h"
#include "sim/integrator.h"
#include "sim/mesh.h"
#include "sim/random.h"
#include "sim/spring_system.h"
#include "sim/task_pool.h"

namespace {

using namespace opensim;

constexpr double kDt = 1e-3;

// Demo 9's cloth on an n x n grid: edges as springs (ks 30, kd 2, rest = edge length),
// weight, viscosity 0.1, the first row blocked.
struct ClothScene {
  sim::ParticleSystem system;
  sim::ForceSet forces;
  bench::FlatState flat;
  bench::FlatCloth flatCloth;

  explicit ClothScene(int n) {
    const sim::Mesh mesh = sim::gridMesh(n, n, 100.0 / (n - 1));
    sim::addParticlesFromMesh(system, mesh, 1.0);
    for (int c = 0; c < n; ++c) system.block(c);
    const sim::SpringList springs =
        sim::springsFromMesh(mesh, sim::RestLength::edgeLength(), 30, 2);
    forces.add<sim::Weight>(Eigen::Vector3d(0, -9, 0));
    forces.add<sim::Viscosity>(0.1);
    forces.add<sim::SpringForce>(springs);
    flat = flatten(system);
    for (const sim::Spring& s : springs.springs()) {
      flatCloth.i.push_back(s.i);
      flatCloth.j.push_back(s.j);
      flatCloth.rest.push_back(s.rest);
      flatCloth.ks.push_back(s.ks);
      flatCloth.kd.push_back(s.kd);
    }
  }

  static bench::FlatState flatten(const sim::ParticleSystem& s) {
    bench::FlatState f;
    f.x.assign(s.positions().data(), s.positions().data() + s.positions().size());
    f.v.assign(s.velocities().data(), s.velocities().data() + s.velocities().size());
    f.inverseMass.assign(s.inverseMasses().data(), s.inverseMasses().data() + s.size());
    f.mass.assign(s.masses().data(), s.masses().data() + s.size());
    f.charge.assign(s.charges().data(), s.charges().data() + s.size());
    return f;
  }
};

// n unit charges scattered in a cube, C = 200.
struct CoulombScene {
  sim::ParticleSystem system;
  sim::ForceSet forces;
  bench::FlatState flat;

  explicit CoulombScene(int n) {
    sim::Random rng(1);
    for (int i = 0; i < n; ++i)
      system.add(rng.inBox({-100, -100, -100}, {100, 100, 100}), Eigen::Vector3d::Zero(), 1.0, 1.0);
    forces.add<sim::PairwiseCoulomb>(200.0);
    flat = ClothScene::flatten(system);
  }
};

void setCounters(benchmark::State& state, int particles) {
  state.counters["particle-steps/s"] =
      benchmark::Counter(static_cast<double>(particles) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_ClothRk4_Library(benchmark::State& state) {
  ClothScene scene(static_cast<int>(state.range(0)));
  sim::Solver solver(sim::Integrator::RK4);
  for (auto _ : state) {
    solver.step(scene.system, scene.forces, kDt);
    benchmark::DoNotOptimize(scene.system.positions().data());
  }
  setCounters(state, scene.system.size());
}

void BM_ClothRk4_Plain(benchmark::State& state) {
  ClothScene scene(static_cast<int>(state.range(0)));
  bench::PlainRk4 plain;
  for (auto _ : state) {
    plain.stepCloth(scene.flat, scene.flatCloth, kDt);
    benchmark::DoNotOptimize(scene.flat.x.data());
  }
  setCounters(state, scene.flat.size());
}

void BM_CoulombRk4_Library(benchmark::State& state) {
  CoulombScene scene(static_cast<int>(state.range(0)));
  sim::Solver solver(sim::Integrator::RK4);
  for (auto _ : state) {
    solver.step(scene.system, scene.forces, kDt);
    benchmark::DoNotOptimize(scene.system.positions().data());
  }
  setCounters(state, scene.system.size());
}

void BM_CoulombRk4_Plain(benchmark::State& state) {
  CoulombScene scene(static_cast<int>(state.range(0)));
  bench::PlainRk4 plain;
  for (auto _ : state) {
    plain.stepCoulomb(scene.flat, 200.0, kDt);
    benchmark::DoNotOptimize(scene.flat.x.data());
  }
  setCounters(state, scene.flat.size());
}

BENCHMARK(BM_ClothRk4_Library)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClothRk4_Plain)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CoulombRk4_Library)->Arg(100)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CoulombRk4_Plain)->Arg(100)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

// Console output as usual, plus a table pairing each _Library run with its _Plain run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const std::string name = run.benchmark_name();
      if (times_.emplace(name, run.GetAdjustedCPUTime()).second) order_.push_back(name);
    }
  }
  void printRatios() const {
    std::printf("\n%-28s %14s %14s %10s\n", "case", "library", "plain loop", "ratio");
    for (const std::string& name : order_) {
      const double libraryTime = times_.at(name);
      const auto at = name.find("_Library");
      if (at == std::string::npos) continue;
      std::string plainName = name;
      plainName.replace(at, 8, "_Plain");
      const auto plain = times_.find(plainName);
      if (plain == times_.end()) continue;
      std::string label = name;
      label.erase(at, 8);
      std::printf("%-28s %11.1f us %11.1f us %9.2fx%s\n", label.c_str(), libraryTime, plain->second,
                  libraryTime / plain->second,
                  libraryTime / plain->second <= 1.3 ? "" : "  (above the 1.3x target)");
    }
  }

 private:
  std::map<std::string, double> times_;
  std::vector<std::string> order_;  // as run
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  sim::setThreadCount(1);  // like for like with the one-threaded plain loops
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
