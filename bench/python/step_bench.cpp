// Steps a builtin demo FRAMES frames at 30 fps from C++ and prints the wall seconds of the
// stepping alone (construction not timed): the baseline bench_step.py divides by.
//   opensim_step_bench DEMO FRAMES
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "demos/demo.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: opensim_step_bench DEMO FRAMES\n");
    return 2;
  }
  try {
    auto demo = opensim::demos::findDemo(argv[1]).make({}, opensim::demos::Assets::locate());
    const int frames = std::atoi(argv[2]);
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) demo->step(1.0 / 30);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%.6f\n", seconds);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "opensim_step_bench: %s\n", e.what());
    return 1;
  }
}
