// Frames per second against particle count for the million-sparks scene
// (scenes/scale/million.toml) at 1280x720, 4x MSAA: the simulation alone, the drawing with
// read-back, and the whole path to MP4 (simulation + drawing + read-back + encoding, through
// the frame pipeline as `opensim render` runs it), each with the sprites on the automatic path
// (the CPU splat from kSplatRule.minCount on) and forced to GL quads; beside them, in the same
// frames, the bare-GL baselines: the same sprites drawn by raw GL as instanced quads and as
// GL_POINTS, nothing else. Figures, not pass/fail (docs/performance.md).
//   opensim_million_bench [FRAMES [COUNT...]]   (default 10 frames; 1000 10000 100000 1000000)
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/render/bare_sprites.h"
#include "demos/frame_source.h"
#include "demos/scene_demo.h"
#include "render/frame_pipeline.h"
#include "render/mp4_writer.h"
#include "sim/task_pool.h"

namespace opensim::bench {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kFps = 30;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string load() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

struct Gl {
  render::OffscreenContext context{{kWidth, kHeight, 4}};
  render::Renderer renderer{context, OPENSIM_SHADER_DIR};
  render::bench::BareSprites quads;
  render::bench::BarePoints points;
};

std::unique_ptr<demos::Demo> makeDemo(const demos::DemoInfo& info, const demos::Assets& assets,
                                      long count, const std::string& path) {
  auto demo = info.createFromSettings(
      {"sparks=" + std::to_string(count), "look.sprites=\"" + path + "\""}, assets);
  for (int f = 0; f < kFps; ++f) demo->step(1.0 / kFps);  // a second: the shells spread
  return demo;
}

// The living particles, as drawn.
std::vector<Eigen::Vector3f> living(const demos::Demo& demo) {
  const auto& ps = demo.particles();
  std::vector<Eigen::Vector3f> out;
  out.reserve(size_t(ps.size()));
  for (int i = 0; i < ps.size(); ++i)
    if (!ps.isBlocked(i)) out.push_back(ps.position(i).cast<float>());
  return out;
}

struct Stages {
  double sim = 0, draw = 0, quads = 0, points = 0;
};

// Per frame: a step, the frame drawn and read back, then the bare baselines of its sprites.
Stages stages(Gl& gl, const demos::DemoInfo& info, demos::Demo& demo, const demos::Assets& assets,
              int frames) {
  const demos::Overlays none;
  demos::DrawContext context{gl.renderer, none, assets, kWidth, kHeight};
  Stages s;
  image::Image pixels;
  const float size = 0.28f;  // the scene's style_size
  const Eigen::Vector4f colour(1, 0.7f, 0.3f, 0.6f);
  for (int f = 0; f < frames; ++f) {
    auto start = Clock::now();
    demo.step(1.0 / kFps);
    s.sim += since(start);
    start = Clock::now();
    demos::drawScene(info, demo, context);
    gl.renderer.finishFrame(pixels);
    s.draw += since(start);
    const Eigen::Matrix4f vp = gl.renderer.viewProjection(), view = gl.renderer.camera().view();
    const float pixelsPerUnit =
        gl.renderer.camera().projection(float(kWidth) / kHeight)(1, 1) * 0.5f * kHeight;
    const std::vector<Eigen::Vector3f> centres = living(demo);
    const unsigned fb = gl.context.drawFramebuffer(), tex = gl.renderer.softSpot().glName();
    start = Clock::now();
    gl.quads.draw(centres, vp, view, size, colour, tex, fb, kWidth, kHeight);
    render::bench::glFinishNow();
    s.quads += since(start);
    start = Clock::now();
    gl.points.draw(centres, vp, pixelsPerUnit, size, colour, tex, fb, kWidth, kHeight);
    render::bench::glFinishNow();
    s.points += since(start);
  }
  s.sim /= frames;
  s.draw /= frames;
  s.quads /= frames;
  s.points /= frames;
  return s;
}

// Seconds a frame of the whole path: step, draw, submit to the pipeline; the encoder's tail
// (finish) included.
double wholePath(Gl& gl, const demos::DemoInfo& info, demos::Demo& demo,
                 const demos::Assets& assets, int frames) {
  const demos::Overlays none;
  demos::DrawContext context{gl.renderer, none, assets, kWidth, kHeight};
  const auto video = std::filesystem::temp_directory_path() /
                     ("opensim_million_bench_" + std::to_string(::getpid()) + ".mp4");
  const auto start = Clock::now();
  {
    render::Mp4Writer writer(video, kWidth, kHeight, render::VideoOptions{kFps});
    render::FramePipeline pipeline(gl.renderer, &writer, {});
    for (int f = 0; f < frames; ++f) {
      demo.step(1.0 / kFps);
      demos::drawScene(info, demo, context);
      pipeline.submit();
    }
    pipeline.finish();
    writer.finish();
  }
  const double seconds = since(start) / frames;
  std::filesystem::remove(video);
  return seconds;
}

int run(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 10;
  std::vector<long> counts;
  for (int a = 2; a < argc; ++a) counts.push_back(std::atol(argv[a]));
  if (counts.empty()) counts = {1000, 10000, 100000, 1000000};
  if (frames < 1) {
    std::fprintf(stderr, "usage: %s [FRAMES [COUNT...]]\n", argv[0]);
    return 2;
  }
  Gl gl;
  gl.renderer.setSplatThreads(sim::threadCount());
  const demos::Assets assets = demos::Assets::locate();
  const demos::DemoInfo info = demos::sceneDemoInfo(OPENSIM_MILLION_SCENE);
  std::printf("1280x720, 4x MSAA, %d threads, %d frames a point; load at start %s\n",
              sim::threadCount(), frames, load().c_str());
  std::printf("frames per second (1 / mean frame time); auto = the splat from %zu sprites on\n",
              render::kSplatRule.minCount);
  std::printf("%9s | %8s | %8s %8s | %8s %8s | %8s %8s | %7s %7s\n", "particles", "sim", "draw",
              "draw gl", "bare quad", "bare pt", "whole", "whole gl", "w/w gl", "d/pt");
  for (long n : counts) {
    auto demo = makeDemo(info, assets, n, "auto");
    auto glDemo = makeDemo(info, assets, n, "gl");
    const Stages a = stages(gl, info, *demo, assets, frames);
    const int glFrames = n >= 1000000 ? std::max(1, frames / 3) : frames;
    const Stages g = stages(gl, info, *glDemo, assets, glFrames);
    const double whole = wholePath(gl, info, *demo, assets, frames);
    const double wholeGl = wholePath(gl, info, *glDemo, assets, glFrames);
    std::printf("%9ld | %8.1f | %8.1f %8.1f | %8.1f %8.1f | %8.2f %8.2f | %6.2fx %6.2fx\n", n,
                1 / a.sim, 1 / a.draw, 1 / g.draw, 1 / a.quads, 1 / a.points, 1 / whole,
                1 / wholeGl, wholeGl / whole, a.points / a.draw);
    std::fflush(stdout);
  }
  std::printf("load at end %s\n", load().c_str());
  return 0;
}

}  // namespace
}  // namespace opensim::bench

int main(int argc, char** argv) {
  try {
    return opensim::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "opensim_million_bench: %s\n", e.what());
    return 1;
  }
}
