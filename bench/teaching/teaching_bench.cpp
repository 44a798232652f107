// Prints ratios measured in one run (the machine is shared: each figure is the minimum of
// interleaved rounds, absolute times are noise):
//  1. `opensim render rope --sweep integrator=euler,velocity-verlet,rk4` at 1280x720 (three
//     tiles sharing the frame and the encoder) against each tile rendered alone at its tile
//     size; the ratio to the slowest alone (target <= 1.3);
//  2. per frame at 1280x720: the rope drawn and read back with no text, against the same with
//     its title, solver line and legend and the plot strip of three curves of a whole run
//     (the largest strip: the last frame's), and the tile labels of a three-tile sweep
//     (target <= 5 % added).
// Usage: opensim_teaching_bench [rounds] [seconds]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>

#include "app/plots.h"
#include "app/progress.h"
#include "app/render_job.h"
#include "app/tiled_render.h"
#include "demos/canvas.h"
#include "demos/frame_source.h"
#include "demos/plot_strip.h"
#include "demos/sweep.h"
#include "render/context.h"
#include "render/renderer.h"

namespace od = opensim::demos;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

const char* const kIntegrators[] = {"euler", "velocity-verlet", "rk4"};

od::RenderOptions renderOptions(const fs::path& out, int width, int height, double seconds) {
  od::RenderOptions o;
  o.out = out;
  o.width = width;
  o.height = height;
  o.seconds = seconds;
  o.stillTimes = std::vector<double>{};  // no stills: the video alone
  od::setVerbosity(od::Verbosity::Quiet);
  return o;
}

double timed(const std::function<void()>& f) {
  const auto start = Clock::now();
  f();
  return since(start);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const double seconds = argc > 2 ? std::max(0.1, std::atof(argv[2])) : 2;
  const fs::path out = fs::temp_directory_path() / "opensim_teaching_bench";
  fs::remove_all(out);
  const od::DemoInfo& rope = od::findDemo("rope");
  const od::TileGrid grid = od::tileGrid(3, 1280, 720, false);

  // 1. The sweep against each tile alone.
  double sweep = std::numeric_limits<double>::infinity();
  double alone[3] = {sweep, sweep, sweep};
  for (int round = 0; round < rounds; ++round) {
    auto o = renderOptions(out / "sweep", 1280, 720, seconds);
    o.sweeps = {"integrator=euler,velocity-verlet,rk4"};
    sweep = std::min(sweep, timed([&] { od::renderTiledDemos({&rope}, o); }));
    for (int k = 0; k < 3; ++k) {
      auto a = renderOptions(out / "alone", grid.tileWidth, grid.tileHeight, seconds);
      a.settings = {std::string("integrator=") + kIntegrators[k]};
      alone[k] = std::min(alone[k], timed([&] { od::renderDemos({&rope}, a); }));
    }
  }
  const double slowest = *std::max_element(alone, alone + 3);
  std::printf("sweep of 3 integrators, rope, %g s at 30 fps, minimum of %d rounds:\n", seconds,
              rounds);
  std::printf("  1280x720, 3 tiles of %dx%d  %8.3f s\n", grid.tileWidth, grid.tileHeight, sweep);
  for (int k = 0; k < 3; ++k)
    std::printf("  %-16s alone at %dx%d  %8.3f s\n", kIntegrators[k], grid.tileWidth,
                grid.tileHeight, alone[k]);
  std::printf("  sweep / slowest tile alone: %.2f (target <= 1.3)\n", sweep / slowest);
  // Drawing is done by one GL context, so the tiles' pictures cost what they cost alone:
  // what sharing the frame and the encoder saves or adds shows against their sum.
  std::printf("  sweep / the three alone together: %.2f\n\n",
              sweep / (alone[0] + alone[1] + alone[2]));

  // 2. Text and plots per frame.
  const od::Assets assets = od::Assets::locate();
  opensim::render::OffscreenContext context({1280, 720, 4});
  opensim::render::Renderer renderer(context, od::locateShaders());
  const od::Overlays overlays = od::Overlays::parse(rope.defaultOverlays);
  od::DrawContext draw{renderer, overlays, assets, 1280, 720};
  od::FrameSource source(rope, rope.make({}, assets), 30);
  od::PlotRecorder energy("energy");
  energy.startReference(rope, {}, assets, 30);
  const int frames = od::frameCount(seconds, 30);
  for (int f = 0; f < frames; ++f) {
    source.advanceTo(f);
    energy.record(source.demo());
  }
  od::PlotPanel panel{"energy (J)", seconds, {}};
  for (size_t k = 0; k < 3; ++k)
    panel.curves.push_back({"series", od::curveColour(k), &energy.series()[k].values});
  const int repeats = 30;
  double plain = std::numeric_limits<double>::infinity(), text = plain, strip = plain;
  opensim::image::Image frame;
  for (int round = 0; round < rounds * 3; ++round) {
    plain = std::min(plain, timed([&] {
                              for (int i = 0; i < repeats; ++i) {
                                source.demo().draw(draw);
                                renderer.finishFrame(frame);
                              }
                            }) / repeats);
    text = std::min(text, timed([&] {
                            for (int i = 0; i < repeats; ++i) {
                              source.demo().draw(draw);
                              od::drawTitle(renderer, rope, source.demo(), 720, overlays);
                              renderer.finishFrame(frame);
                            }
                          }) / repeats);
    strip = std::min(strip, timed([&] {
                              for (int i = 0; i < repeats; ++i) {
                                od::Canvas canvas(frame);
                                od::drawStrip(canvas, 0, 720 - 158, 1280, 158, {panel});
                                for (int k = 0; k < 3; ++k)
                                  canvas.text(900, 100 + 200 * k, "integrator = velocity-verlet",
                                              26, od::curveColour(size_t(k)));
                              }
                            }) / repeats);
  }
  std::printf("one 1280x720 frame of the rope, minimum of %d rounds of %d:\n", rounds * 3, repeats);
  std::printf("  drawn and read back, no text     %8.3f ms\n", plain * 1e3);
  std::printf("  with title, solver line, legend  %8.3f ms\n", text * 1e3);
  std::printf("  plot strip (3 curves of %d points) and 3 tile labels  %8.3f ms\n", frames,
              strip * 1e3);
  std::printf("  text and plots add %.1f %% per frame (target <= 5 %%)\n",
              100 * (text + strip - plain) / plain);
  fs::remove_all(out);
  return 0;
}
