// Renderer throughput at 1280x720: drawing alone (glFinish), drawing + read-back, encoding
// alone, and the whole path to MP4, against a bare raw-GL instanced sprite draw measured
// in the same run. Prints a summary with the ratios the issue sets targets for.
#include <benchmark/benchmark.h>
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
  for (auto _ : state) {
    w.drawFrame(setup->renderer, frame++);
    glFinishNow();
  }
  setup->renderer.finishFrame();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
}

void drawReadback(benchmark::State& state, const std::string& name) {
  Workload& w = *setup->workloads.at(name);
  int frame = 0;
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
  for (auto _ : state) {
    const std::vector<Vec3f> centres = spriteCentres(count, frame++);
    setup->bare->draw(centres, vp, view, kSpriteSize, kSpriteColour, r.softSpot().glName(),
                      setup->context.drawFramebuffer(), kWidth, kHeight);
    glFinishNow();
  }
}

// Collects ms per frame of each run for the summary.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> msPerFrame;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const double seconds = run.real_accumulated_time / static_cast<double>(run.iterations);
      msPerFrame[run.benchmark_name()] = 1e3 * seconds;
    }
  }
};

void printSummary(const std::map<std::string, double>& ms) {
  auto get = [&](const std::string& key) {
    auto it = std::find_if(ms.begin(), ms.end(),
                           [&](const auto& kv) { return kv.first.rfind(key, 0) == 0; });
    return it == ms.end() ? 0.0 : it->second;
  };
  std::printf("\n%-14s %9s %9s %9s %10s %9s %9s | %9s %13s %13s\n", "workload", "bare", "draw",
              "draw+read", "encode", "whole", "read(ms)", "draw/bare", "whole/slowest",
              "whole/(d+r|e)");
  for (const char* w : {"sprites_1000", "sprites_20000", "mesh_64x64", "lines_10000"}) {
    const std::string name = w;
    const double bare = get("bare/" + name), d = get("draw/" + name);
    const double dr = get("draw_readback/" + name), e = get("encode/" + name);
    const double whole = get("whole_path/" + name), read = std::max(dr - d, 0.0);
    const double slowest = std::max({d, read, e}), slowestSerial = std::max(dr, e);
    auto fps = [](double msFrame) { return msFrame > 0 ? 1e3 / msFrame : 0.0; };
    char bareText[16] = "-", ratioText[16] = "-";
    if (bare > 0) {
      std::snprintf(bareText, sizeof bareText, "%.1f", fps(bare));
      std::snprintf(ratioText, sizeof ratioText, "%.2fx", d / bare);
    }
    std::printf("%-14s %9s %9.1f %9.1f %10.1f %9.1f %9.2f | %9s %12.2fx %12.2fx\n", w, bareText,
                fps(d), fps(dr), fps(e), fps(whole), read, ratioText, whole / slowest,
                whole / slowestSerial);
  }
  std::printf(
      "(frames/s; read(ms) = (draw+read) - draw; targets: draw/bare <= 1.25, "
      "whole/slowest <= 1.15)\n");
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
  printSummary(reporter.msPerFrame);
  benchmark::Shutdown();
  setup = nullptr;
  return 0;
}
