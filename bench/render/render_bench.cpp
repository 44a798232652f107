// Renderer throughput at 1280x720: drawing alone (glFinish), drawing + read-back, encoding
// alone, and the whole path to MP4, against a bare raw-GL instanced sprite draw measured
// in the same run. Prints a summary with the ratios the issue sets targets for.
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "bench/render/bare_sprites.h"
#include "bench/render/bench_scenes.h"
#include "render/mp4_writer.h"

namespace opensim::render::bench {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kFps = 30;

// CPU time of the whole process (all threads: llvmpipe's rasterizers, the encoder's), to
// show how much of the 2 cores each stage occupies.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Sets the "cpu_ms" counter (process CPU per frame) at the end of a run.
class CpuMeter {
 public:
  explicit CpuMeter(benchmark::State& state) : state_(state), start_(processCpuSeconds()) {}
  ~CpuMeter() {
    const double frames =
        static_cast<double>(std::max<benchmark::IterationCount>(1, state_.iterations()));
    state_.counters["cpu_ms"] = 1e3 * (processCpuSeconds() - start_) / frames;
  }

 private:
  benchmark::State& state_;
  double start_;
};

struct Setup {
  OffscreenContext context{{kWidth, kHeight, 4}};
  Renderer renderer{context, OPENSIM_SHADER_DIR};
  std::map<std::string, std::unique_ptr<Workload>> workloads;
  std::unique_ptr<BareSprites> bare = std::make_unique<BareSprites>();
  Setup() {
    std::unique_ptr<Workload> all[] = {spritesWorkload(1000), spritesWorkload(20000),
                                       meshWorkload(64), linesWorkload(10000)};
    for (auto& w : all) workloads[w->name] = std::move(w);
  }
};
Setup* setup = nullptr;

std::filesystem::path videoPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("opensim_render_bench_" + std::to_string(::getpid()) + "_" + name + ".mp4");
}

void draw(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  int frame = 0;
  {
    CpuMeter cpu(state);
    for (auto _ : state) {
      w.drawFrame(setup->renderer, frame++);
      glFinishNow();
    }
  }
  setup->renderer.finishFrame();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
}

void drawReadback(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  int frame = 0;
  CpuMeter cpu(state);
  for (auto _ : state) {
    w.drawFrame(setup->renderer, frame++);
    benchmark::DoNotOptimize(setup->renderer.finishFrame());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
}

// The encoder thread's work alone: distinct pre-rendered frames fed as fast as it takes them.
void encodeOnly(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  std::vector<image::Image> frames;
  for (int i = 0; i < 30; ++i) {
    w.drawFrame(setup->renderer, i);
    frames.push_back(setup->renderer.finishFrame());
  }
  const auto path = videoPath(name + "_encode");
  {
    Mp4Writer writer(path, kWidth, kHeight, VideoOptions{kFps});
    const auto total = state.max_iterations;
    benchmark::IterationCount i = 0;
    CpuMeter cpu(state);
    for (auto _ : state) {
      writer.addFrame(frames[static_cast<size_t>(i) % frames.size()]);
      if (++i == total) writer.finish();  // the tail of the queue counts too
    }
  }
  std::filesystem::remove(path);
}

void wholePath(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  const auto path = videoPath(name);
  {
    Mp4Writer writer(path, kWidth, kHeight, VideoOptions{kFps});
    const auto total = state.max_iterations;
    benchmark::IterationCount i = 0;
    CpuMeter cpu(state);
    for (auto _ : state) {
      w.drawFrame(setup->renderer, static_cast<int>(i));
      writer.addFrame(setup->renderer.finishFrame());
      if (++i == total) writer.finish();
    }
  }
  std::filesystem::remove(path);
}

void bareSprites(benchmark::State& state, int count) {
  Renderer& r = setup->renderer;
  r.beginFrame(benchCamera());  // for its matrices
  const Eigen::Matrix4f vp = r.viewProjection(), view = benchCamera().view();
  r.finishFrame();
  int frame = 0;
  CpuMeter cpu(state);
  for (auto _ : state) {
    const std::vector<Vec3f> centres = spriteCentres(count, frame++);
    setup->bare->draw(centres, vp, view, kSpriteSize, kSpriteColour, r.softSpot().glName(),
                      setup->context.drawFramebuffer(), kWidth, kHeight);
    glFinishNow();
  }
}

// Keeps, for each benchmark, the fastest repetition's wall and process-CPU ms per frame
// (run with --benchmark_repetitions=N to take the best of N under a noisy machine).
struct Timing {
  double wallMs = 0, cpuMs = 0;
};
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, Timing> best;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      std::string name = run.benchmark_name();
      name = name.substr(0, name.find("/iterations"));
      const double wall = 1e3 * run.real_accumulated_time / static_cast<double>(run.iterations);
      const auto cpu = run.counters.find("cpu_ms");
      Timing& t = best[name];
      if (t.wallMs == 0 || wall < t.wallMs) {
        t = {wall, cpu == run.counters.end() ? 0.0 : static_cast<double>(cpu->second)};
      }
    }
  }
};

void printSummary(const std::map<std::string, Timing>& best) {
  auto get = [&](const std::string& key) {
    auto it = best.find(key);
    return it == best.end() ? Timing{} : it->second;
  };
  auto fps = [](double msFrame) { return msFrame > 0 ? 1e3 / msFrame : 0.0; };
  const double cores = static_cast<double>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  std::printf("\nframes per second at %dx%d, 4x MSAA (cpu = process CPU ms per frame, %g cores)\n",
              kWidth, kHeight, cores);
  std::printf("%-14s %7s %7s %10s %8s %8s | %6s %6s %6s %6s | %9s %13s %11s\n", "workload", "bare",
              "draw", "draw+read", "encode", "whole", "cpu:d", "d+r", "enc", "whole", "draw/bare",
              "whole/slowest", "whole/floor");
  for (const char* w : {"sprites_1000", "sprites_20000", "mesh_64x64", "lines_10000"}) {
    const std::string name = w;
    const Timing bare = get("bare/" + name), d = get("draw/" + name);
    const Timing dr = get("draw_readback/" + name), e = get("encode/" + name);
    const Timing whole = get("whole_path/" + name);
    const double read = std::max(dr.wallMs - d.wallMs, 0.0);
    const double slowest = std::max({d.wallMs, read, e.wallMs});
    // No schedule can beat the slowest stage, nor the CPU work of all stages spread on all
    // cores: the floor is the larger of the two.
    const double floor = std::max(slowest, (dr.cpuMs + e.cpuMs) / cores);
    char bareText[16] = "-", ratioText[16] = "-";
    if (bare.wallMs > 0) {
      std::snprintf(bareText, sizeof bareText, "%.1f", fps(bare.wallMs));
      std::snprintf(ratioText, sizeof ratioText, "%.2fx", d.wallMs / bare.wallMs);
    }
    std::printf(
        "%-14s %7s %7.1f %10.1f %8.1f %8.1f | %6.1f %6.1f %6.1f %6.1f | %9s %12.2fx %10.2fx\n", w,
        bareText, fps(d.wallMs), fps(dr.wallMs), fps(e.wallMs), fps(whole.wallMs), d.cpuMs,
        dr.cpuMs, e.cpuMs, whole.cpuMs, ratioText, whole.wallMs / slowest, whole.wallMs / floor);
  }
  std::printf("targets: draw/bare <= 1.25x; whole path <= 1.15x the slowest stage\n");
}

}  // namespace
}  // namespace opensim::render::bench

int main(int argc, char** argv) {
  using namespace opensim::render::bench;
  benchmark::Initialize(&argc, argv);
  Setup s;
  setup = &s;
  // Fixed frame counts (no auto-scaling): wall-clock time, as the encoder runs on its own thread.
  auto configure = [](benchmark::internal::Benchmark* b, int n) {
    b->Iterations(n)->UseRealTime()->Unit(benchmark::kMillisecond);
  };
  const std::pair<const char*, int> frames[] = {
      {"sprites_1000", 90}, {"sprites_20000", 30}, {"mesh_64x64", 90}, {"lines_10000", 60}};
  for (const auto& [name, n] : frames) {
    const std::string w = name;
    if (w.rfind("sprites_", 0) == 0) {
      const int count = std::stoi(w.substr(8));
      configure(benchmark::RegisterBenchmark(("bare/" + w).c_str(), bareSprites, count), n);
    }
    configure(benchmark::RegisterBenchmark(("draw/" + w).c_str(), draw, w), n);
    configure(benchmark::RegisterBenchmark(("draw_readback/" + w).c_str(), drawReadback, w), n);
    configure(benchmark::RegisterBenchmark(("encode/" + w).c_str(), encodeOnly, w), n);
    configure(benchmark::RegisterBenchmark(("whole_path/" + w).c_str(), wholePath, w), n);
  }
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter.best);
  benchmark::Shutdown();
  setup = nullptr;
  return 0;
}
