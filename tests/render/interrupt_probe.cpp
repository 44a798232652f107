// A frame loop shaped like the program's: render, add to the MP4, check interrupted().
// Usage: opensim_render_interrupt_probe <out.mp4> <frames before "ready"> [wait|stall]
// Prints "ready" after that many frames (with "wait": before any frame, then idles until a
// signal arrives), and on interruption "frames N"; exits with 128 + the signal. With
// "stall" it prints "stalled" when interrupted and hangs instead of finishing, as a stuck
// encoder would: only a second signal ends it.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "render/interrupt.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"

using namespace opensim::render;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s out.mp4 frames-before-ready [wait]\n", argv[0]);
    return 2;
  }
  installInterruptHandlers();
  const int readyAfter = std::atoi(argv[2]);
  const std::string mode = argc > 3 ? argv[3] : "";
  const bool waitFirst = mode == "wait";
  try {
    OffscreenContext context({64, 64, 4});
    Renderer renderer(context, OPENSIM_SHADER_DIR);
    Mp4Writer writer(argv[1], 64, 64, VideoOptions{});
    if (waitFirst) {
      std::printf("ready\n");
      std::fflush(stdout);
      while (!interrupted()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    for (int frame = 0; frame < 100000 && !interrupted(); ++frame) {
      const auto t = static_cast<float>(frameTime(frame, 30));
      renderer.beginFrame(Camera::orbit({0, 0, 0}, 20, 40 * t, 10));
      const Vec3f centre(0, 0, 0);
      renderer.drawSpheres(std::span(&centre, 1), 4, {0.8f, 0.4f, 0.2f, 1});
      opensim::image::Image pixels = writer.recycledFrame();
      renderer.finishFrame(pixels);
      writer.addFrame(std::move(pixels));
      if (writer.framesWritten() == readyAfter && !waitFirst) {
        std::printf("ready\n");
        std::fflush(stdout);
      }
    }
    if (interrupted() && mode == "stall") {
      std::printf("stalled\n");
      std::fflush(stdout);
      for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (interrupted()) {
      // Keep what was done: a playable file of the frames so far (or nothing if none).
      if (writer.framesWritten() > 0) writer.finish();
      std::printf("frames %d\n", writer.framesWritten());
      return 128 + interruptSignal();
    }
    writer.finish();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
