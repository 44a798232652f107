// The benchmark's workloads at 1280x720, each a function of the frame number.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace opensim::render::bench {

struct Workload {
  std::string name;
  virtual ~Workload() = default;
  virtual void drawFrame(Renderer& renderer, int frame) = 0;  // beginFrame + draws
};

// Additive sprites in a box drifting with time, textured with the soft spot.
std::unique_ptr<Workload> spritesWorkload(int count);
// A 64x64-vertex wave grid, lit and textured (a checkerboard), re-uploaded every frame.
std::unique_ptr<Workload> meshWorkload(int n);
// Short random segments, 2 px wide, turning with time.
std::unique_ptr<Workload> linesWorkload(int count);

// The sprite centres of spritesWorkload at a frame (shared with the bare baseline).
std::vector<Vec3f> spriteCentres(int count, int frame);
Camera benchCamera();
constexpr float kSpriteSize = 4;  // world units: about 17 pixels across at 720p
inline const Color kSpriteColour{1.0f, 0.8f, 1.0f, 0.35f};

}  // namespace opensim::render::bench
