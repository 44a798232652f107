// Scenes shared by the render tests (and the benchmark): built from the public API only.
#pragma once

#include <memory>

#include "render/renderer.h"

namespace opensim::render::testing {

// A camera at (0, 0, distance) looking at the origin with a 90 degree field of view, so the
// z = 0 plane shows x, y in [-distance, distance] (times the aspect ratio across).
Camera frontCamera(float distance = 10);
Background blackBackground();

// A checkerboard picture: `cells` x `cells` squares of `cellPixels`, alternating a and b.
image::Image checkerImage(int cells, int cellPixels, const std::uint8_t a[4],
                          const std::uint8_t b[4]);

// An n x n grid in the y = 0 plane, side `size`, centred at the origin, with uvs 0..1 and a
// gentle wave of height `wave` at phase t; smooth normals.
MeshData waveGrid(int n, float size, float wave, float t);

// Everything at once (ground, lit textured mesh, spheres, springs, arrows, additive
// sprites, text) at animation time t: the scene of the determinism and MP4 tests.
class ShowcaseScene {
 public:
  explicit ShowcaseScene(Renderer& renderer);
  void draw(double t);

 private:
  Renderer& renderer_;
  std::unique_ptr<Texture> checker_;
};

}  // namespace opensim::render::testing
