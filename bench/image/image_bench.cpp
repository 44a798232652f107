// How long comparing two 1280x720 images takes, tier by tier, and idiff on the same pair.
//
// The pair is a render-like scene against the same scene with +-2 levels of noise and a
// few changed pixels, so the pixel tier fails and the perceptual tier has to run: the
// slowest path. idiff is timed end to end (a process: start, read both PNGs, compare),
// so ours is also timed end to end (read both PNGs, compare) beside the in-memory figure.
// Everything here is single-threaded.
#include <benchmark/benchmark.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include "image/compare.h"
#include "tests/image/test_images.h"

namespace {

using namespace opensim::image;

constexpr int kW = 1280, kH = 720;

struct Pair {
  Image expected, actual;
  std::filesystem::path expectedFile, actualFile, tinyFile;
  Pair() {
    expected = testing::scene(kW, kH);
    actual = testing::withPixels(testing::withNoise(expected, 2), 12, 60);
    const auto dir = std::filesystem::temp_directory_path() / "opensim_image_bench";
    std::filesystem::create_directories(dir);
    expectedFile = dir / "expected.png", actualFile = dir / "actual.png",
    tinyFile = dir / "tiny.png";
    writePngAtomic(expectedFile, expected);
    writePngAtomic(actualFile, actual);
    writePngAtomic(tinyFile, testing::uniform(1, 1, 0, 0, 0));
  }
};

const Pair& pair() {
  static const Pair p;
  return p;
}

void compareWith(benchmark::State& state, Metric metric) {
  const Pair& p = pair();
  CompareOptions o;
  o.metric = metric;
  for (auto _ : state) {
    CompareResult r = compareImages(p.expected, p.actual, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(compareImages(p.expected, p.actual, o).summary().substr(0, 60));
}

void BM_Compare_Pixel(benchmark::State& s) {
  compareWith(s, Metric::Pixel);
}
void BM_Compare_FLIP(benchmark::State& s) {
  compareWith(s, Metric::FLIP);
}
void BM_Compare_SSIM(benchmark::State& s) {
  compareWith(s, Metric::SSIM);
}

void BM_LoadAndCompare_FLIP(benchmark::State& state) {
  const Pair& p = pair();
  CompareOptions o;
  o.metric = Metric::FLIP;
  for (auto _ : state) {
    CompareResult r = compareImages(loadImage(p.expectedFile), loadImage(p.actualFile), o);
    benchmark::DoNotOptimize(r);
  }
}

double runSeconds(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const auto t1 = std::chrono::steady_clock::now();
  if (!WIFEXITED(status) || WEXITSTATUS(status) > 2) return -1;  // 0-2 are verdicts
  return std::chrono::duration<double>(t1 - t0).count();
}

void idiffOn(benchmark::State& state, const std::filesystem::path& a,
             const std::filesystem::path& b) {
  const std::string cmd =
      std::string(OPENSIM_IDIFF) + " -q '" + a.string() + "' '" + b.string() + "' >/dev/null 2>&1";
  for (auto _ : state) {
    const double s = runSeconds(cmd);
    if (s < 0) {
      state.SkipWithError(
          (std::string(OPENSIM_IDIFF) + " did not run (openimageio-tools)").c_str());
      break;
    }
    state.SetIterationTime(s);
  }
}

void BM_Idiff_Process(benchmark::State& s) {
  idiffOn(s, pair().expectedFile, pair().actualFile);
}
// idiff on two 1x1 images: its start-up alone, to separate it from its comparison.
void BM_Idiff_Startup(benchmark::State& s) {
  idiffOn(s, pair().tinyFile, pair().tinyFile);
}

BENCHMARK(BM_Compare_Pixel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compare_FLIP)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compare_SSIM)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndCompare_FLIP)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Idiff_Process)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Idiff_Startup)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);

// Prints the usual table, remembering each benchmark's real time (the median when run
// with repetitions) for the summary.
class Recorder : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms, cpuMs;  // wall and CPU time of this thread
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string name = r.run_name.function_name;
      if (r.error_occurred) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (median || (r.run_type == Run::RT_Iteration && !ms.count(name))) {
        ms[name] = r.GetAdjustedRealTime();
        cpuMs[name] = r.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Recorder rec;
  benchmark::RunSpecifiedBenchmarks(&rec);
  auto get = [&](const char* name, bool cpu = false) {
    const auto& m = cpu ? rec.cpuMs : rec.ms;
    const auto it = m.find(name);
    return it == m.end() ? -1.0 : it->second;
  };
  const double flip = get("BM_Compare_FLIP"), flipCpu = get("BM_Compare_FLIP", true);
  const double e2e = get("BM_LoadAndCompare_FLIP"), pixel = get("BM_Compare_Pixel");
  const double idiff = get("BM_Idiff_Process"), startup = get("BM_Idiff_Startup");
  double load[1] = {-1};
  getloadavg(load, 1);
  // Under load the wall time also counts the time this process waited for a core. The FLIP
  // map is filtered in strips on every core, so its CPU column is the calling thread's
  // share only; the pixel tier and SSIM run on one thread.
  std::printf(
      "\n%dx%d pair, load average %.1f on %u cores (wall / CPU of the calling thread; "
      "FLIP strips on every core):\n",
      kW, kH, load[0], std::thread::hardware_concurrency());
  for (const char* n :
       {"BM_Compare_Pixel", "BM_Compare_FLIP", "BM_Compare_SSIM", "BM_LoadAndCompare_FLIP"}) {
    std::printf("  %-24s %8.2f / %6.2f ms\n", n + 3, get(n), get(n, true));
  }
  std::printf("  FLIP tier target < 50 ms: %s by wall time (calling thread's CPU %.1f ms)\n",
              flip > 0 && flip < 50 ? "met" : "NOT met", flipCpu);
  if (idiff > 0) {
    std::printf("  idiff process            %8.2f ms wall (start-up alone %.2f ms)\n", idiff,
                startup);
    std::printf("  idiff / ours end to end (read PNGs + compare, FLIP tier included): %.1fx\n",
                idiff / e2e);
    std::printf("  idiff minus its start-up / our pixel tier in memory: %.1fx\n",
                (idiff - startup) / pixel);
  }
  benchmark::Shutdown();
  return 0;
}
