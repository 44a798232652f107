// Renderer throughput at 1280x720, 4x MSAA: drawing alone (glFinish), drawing + read-back,
// encoding alone, and the whole path to MP4 (serial: as before the frame pipeline; whole: the
// pipeline, against the ideal for the cores there are); the sprite workloads also draw a bare
// raw-GL instanced baseline in the same iterations (interleaved, so machine load hits both alike).
// A summary at the end prints the ratios the issue sets targets for.
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "bench/render/bare_sprites.h"
#include "bench/render/bench_scenes.h"
#include "render/frame_pipeline.h"
#include "render/mp4_writer.h"

namespace opensim::render::bench {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kFps = 30;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the whole process (all threads: llvmpipe's rasterizers, the encoder's), to
// show how much of the cores each stage occupies.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Sets the "cpu_ms" counter (process CPU per frame) when the run ends.
class CpuMeter {
 public:
  explicit CpuMeter(benchmark::State& state) : state_(state), start_(processCpuSeconds()) {}
  ~CpuMeter() {
    const auto frames =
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
  BareSprites bare;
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

// Manual time = the framework's frame; for sprites the bare baseline's frame follows in the
// same iteration and is reported as the "bare_ms" counter.
void draw(benchmark::State& state, const std::string& name, int bareCount) {
  Workload& w = *setup->workloads.at(name);
  Renderer& r = setup->renderer;
  r.beginFrame(benchCamera());
  const Eigen::Matrix4f vp = r.viewProjection(), view = benchCamera().view();
  r.finishFrame();
  int frame = 0;
  double bareSeconds = 0, cpuSeconds = 0;  // CPU of the framework's frames only
  {
    for (auto _ : state) {
      const auto start = Clock::now();
      const double cpuStart = processCpuSeconds();
      w.drawFrame(r, frame);
      glFinishNow();
      cpuSeconds += processCpuSeconds() - cpuStart;
      state.SetIterationTime(secondsSince(start));
      if (bareCount > 0) {
        const auto bareStart = Clock::now();
        const std::vector<Vec3f> centres = spriteCentres(bareCount, frame);
        setup->bare.draw(centres, vp, view, kSpriteSize, kSpriteColour, r.softSpot().glName(),
                         setup->context.drawFramebuffer(), kWidth, kHeight);
        glFinishNow();
        bareSeconds += secondsSince(bareStart);
      }
      ++frame;
    }
  }
  r.finishFrame();
  state.counters["cpu_ms"] = 1e3 * cpuSeconds / frame;
  if (bareCount > 0) state.counters["bare_ms"] = 1e3 * bareSeconds / frame;
}

void drawReadback(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  int frame = 0;
  image::Image pixels;  // reused, as a program writing PNGs would
  CpuMeter cpu(state);
  for (auto _ : state) {
    const auto start = Clock::now();
    w.drawFrame(setup->renderer, frame++);
    setup->renderer.finishFrame(pixels);
    benchmark::DoNotOptimize(pixels.rgba.data());
    state.SetIterationTime(secondsSince(start));
  }
}

// The whole path as `opensim render` runs it (render/frame_pipeline.h): drawing frame n
// while frame n-1 is read back and frame n-2 converted and encoded.
void pipelinedRun(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  const auto path = videoPath(name + "_pipelined");
  {
    Mp4Writer writer(path, kWidth, kHeight, VideoOptions{kFps});
    FramePipeline pipeline(setup->renderer, &writer, {});
    const auto total = state.max_iterations;
    benchmark::IterationCount i = 0;
    double finishSeconds = 0;
    CpuMeter cpu(state);
    for (auto _ : state) {
      const auto start = Clock::now();
      w.drawFrame(setup->renderer, static_cast<int>(i));
      pipeline.submit();
      if (++i == total) {
        const auto finishStart = Clock::now();
        pipeline.finish();
        writer.finish();
        finishSeconds = secondsSince(finishStart);
      }
      state.SetIterationTime(secondsSince(start));
    }
    const auto n = static_cast<double>(total);
    state.counters["enc_busy_ms"] = 1e3 * writer.encodeSeconds() / n;
    state.counters["blocked_ms"] = 1e3 * finishSeconds / n;
    state.counters["async"] = pipeline.asynchronous() ? 1 : 0;
    const FramePipeline::Waits waits = pipeline.waits();
    state.counters["start_ms"] = 1e3 * waits.start / n;
    state.counters["read_wait_ms"] = 1e3 * waits.read / n;
    state.counters["worker_wait_ms"] = 1e3 * waits.worker / n;
  }
  std::filesystem::remove(path);
}

// Feeds `frames` into an MP4 (cycling), the last iteration including finish(); manual time
// per iteration, so the encoder's tail is counted. `drawEach` draws and reads each frame.
void encodeRun(benchmark::State& state, const std::string& name, bool drawEach) {
  Workload& w = *setup->workloads.at(name);
  std::vector<image::Image> frames;
  if (!drawEach) {
    for (int i = 0; i < 30; ++i) {  // distinct frames: the encoder must not see stills
      w.drawFrame(setup->renderer, i);
      frames.push_back(setup->renderer.finishFrame());
    }
  }
  const auto path = videoPath(name + (drawEach ? "_whole" : "_encode"));
  {
    Mp4Writer writer(path, kWidth, kHeight, VideoOptions{kFps});
    const auto total = state.max_iterations;
    benchmark::IterationCount i = 0;
    double finishSeconds = 0;
    CpuMeter cpu(state);
    for (auto _ : state) {
      const auto start = Clock::now();
      if (drawEach) {
        w.drawFrame(setup->renderer, static_cast<int>(i));
        image::Image frame = writer.recycledFrame();
        setup->renderer.finishFrame(frame);
        writer.addFrame(std::move(frame));
      } else {
        writer.addFrame(frames[static_cast<size_t>(i) % frames.size()]);
      }
      if (++i == total) {
        const auto finishStart = Clock::now();
        writer.finish();  // waiting for the encoder's tail: not the drawing thread's work
        finishSeconds = secondsSince(finishStart);
      }
      state.SetIterationTime(secondsSince(start));
    }
    const auto n = static_cast<double>(total);
    state.counters["enc_busy_ms"] = 1e3 * writer.encodeSeconds() / n;
    state.counters["blocked_ms"] = 1e3 * (writer.blockedSeconds() + finishSeconds) / n;
  }
  std::filesystem::remove(path);
}

// The fastest repetition of each benchmark (--benchmark_repetitions=N: best of N).
struct Timing {
  double wallMs = 0;
  std::map<std::string, double> counters;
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
      Timing& t = best[name];
      if (t.wallMs == 0 || wall < t.wallMs) {
        t.wallMs = wall;
        for (const auto& [key, counter] : run.counters) t.counters[key] = counter.value;
      }
    }
  }
};

void printSummary(const std::map<std::string, Timing>& best) {
  auto get = [&](const std::string& key) {
    auto it = best.find(key);
    return it == best.end() ? Timing{} : it->second;
  };
  auto fps = [](double ms) { return ms > 0 ? 1e3 / ms : 0.0; };
  std::printf("\nframes/s at %dx%d, 4x MSAA, %ld cores; cpu = process CPU ms per frame\n", kWidth,
              kHeight, sysconf(_SC_NPROCESSORS_ONLN));
  const double cores = static_cast<double>(sysconf(_SC_NPROCESSORS_ONLN));
  std::printf(
      "%-13s %6s %6s %9s %7s %6s %6s | %5s %5s %5s %5s %5s | %9s %13s | %8s %8s %10s | "
      "%11s %12s\n",
      "workload", "bare", "draw", "draw+read", "encode", "serial", "whole", "cpu:d", "d+r", "enc",
      "ser", "whole", "draw/bare", "serial/slow", "main_ms", "enc_ms", "ser/busy", "whole/ideal",
      "serial/whole");
  for (const char* w : {"sprites_1000", "sprites_20000", "mesh_64x64", "lines_10000"}) {
    const std::string n = w;
    Timing d = get("draw/" + n), dr = get("draw_readback/" + n);
    Timing e = get("encode/" + n), serial = get("serial_path/" + n), whole = get("whole_path/" + n);
    const double bare = d.counters.count("bare_ms") ? d.counters.at("bare_ms") : 0;
    const double read = std::max(dr.wallMs - d.wallMs, 0.0);
    const double slowest = std::max({d.wallMs, read, e.wallMs});
    // In the whole-path run itself: the drawing thread's busy time (wall minus waiting for
    // the queue) and the encoder thread's; perfect overlap makes whole = the larger one.
    const double mainMs = serial.wallMs - serial.counters["blocked_ms"];
    const double encMs = serial.counters["enc_busy_ms"];
    // The best the cores allow: the slowest stage alone, or all the CPU the path needs
    // spread over every core.
    const double ideal = std::max(slowest, whole.counters["cpu_ms"] / cores);
    char bareText[16] = "-", ratioText[16] = "-";
    if (bare > 0) {
      std::snprintf(bareText, sizeof bareText, "%.1f", fps(bare));
      std::snprintf(ratioText, sizeof ratioText, "%.2fx", d.wallMs / bare);
    }
    std::printf(
        "%-13s %6s %6.1f %9.1f %7.1f %6.1f %6.1f | %5.0f %5.0f %5.0f %5.0f %5.0f | %9s %12.2fx | "
        "%8.1f %8.1f %9.2fx | %10.2fx %11.2fx\n",
        w, bareText, fps(d.wallMs), fps(dr.wallMs), fps(e.wallMs), fps(serial.wallMs),
        fps(whole.wallMs), d.counters["cpu_ms"], dr.counters["cpu_ms"], e.counters["cpu_ms"],
        serial.counters["cpu_ms"], whole.counters["cpu_ms"], ratioText, serial.wallMs / slowest,
        mainMs, encMs, serial.wallMs / std::max(mainMs, encMs), whole.wallMs / ideal,
        serial.wallMs / whole.wallMs);
  }
  std::printf(
      "serial = drawing and read-back on one thread, the encoder on its own (before the frame "
      "pipeline); whole = the frame pipeline (render/frame_pipeline.h)\n"
      "ideal = max(slowest stage, whole-path CPU per frame / %.0f cores)\n"
      "targets: draw/bare <= 1.25x; whole path <= 1.15x the ideal\n",
      cores);
}

}  // namespace
}  // namespace opensim::render::bench

int main(int argc, char** argv) {
  using namespace opensim::render::bench;
  opensim::render::keepFreedMemoryForEncoders();  // as the opensim program does
  benchmark::Initialize(&argc, argv);
  Setup s;
  setup = &s;
  // Fixed frame counts and manual (wall) time: the encoder and rasterizers run on threads.
  auto configure = [](benchmark::internal::Benchmark* b, int n) {
    b->Iterations(n)->UseManualTime()->Unit(benchmark::kMillisecond);
  };
  const std::pair<const char*, int> frames[] = {
      {"sprites_1000", 90}, {"sprites_20000", 30}, {"mesh_64x64", 90}, {"lines_10000", 60}};
  for (const auto& [name, n] : frames) {
    const std::string w = name;
    const int bareCount = w.rfind("sprites_", 0) == 0 ? std::stoi(w.substr(8)) : 0;
    configure(benchmark::RegisterBenchmark(("draw/" + w).c_str(), draw, w, bareCount), n);
    configure(benchmark::RegisterBenchmark(("draw_readback/" + w).c_str(), drawReadback, w), n);
    configure(benchmark::RegisterBenchmark(("encode/" + w).c_str(), encodeRun, w, false), n);
    configure(benchmark::RegisterBenchmark(("serial_path/" + w).c_str(), encodeRun, w, true), n);
    configure(benchmark::RegisterBenchmark(("whole_path/" + w).c_str(), pipelinedRun, w), n);
  }
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter.best);
  benchmark::Shutdown();
  setup = nullptr;
  return 0;
}
