// Drawing shared by the demos: sim state (doubles) to the renderer's float arrays, and the
// thesis's teaching overlays (velocities blue, forces red, springs orange).
#pragma once

#include <vector>

#include "render/renderer.h"
#include "sim/mesh.h"
#include "sim/simulation.h"
#include "sim/spring.h"

namespace opensim::demos {

std::vector<render::Vec3f> toFloat(const Eigen::Matrix3Xd& points);
// Positions, smooth normals and uvs of a mesh, ready for Renderer::drawMesh.
render::MeshData toMeshData(const sim::Mesh& mesh);

// Velocity arrows (blue) of every particle, scaled so the longest is `longest` units.
void drawVelocities(render::Renderer& r, const sim::ParticleSystem& ps, float longest);
// Force arrows (red): the forces are evaluated afresh at the current state, as the thesis
// drew its accumulators. The longest arrow is `longest` units.
void drawForces(render::Renderer& r, const sim::Simulation& sim, float longest);
// One orange line per spring.
void drawSprings(render::Renderer& r, const sim::ParticleSystem& ps, const sim::SpringList& springs,
                 float widthPixels = 1.5f);
// The last `capacity` positions of a moving point (one per frame), drawn as a line that fades
// from the newest backwards in `chunks` steps: the planet's orbit, the bouncing particle's path.
class Trail {
 public:
  explicit Trail(int capacity) : points_(static_cast<size_t>(capacity)) {}
  void record(const render::Vec3f& x);
  // The position `age` records ago (0 = the newest); age < size().
  const render::Vec3f& at(int age) const;
  int size() const { return count_; }
  // Chunk k of `chunks` has colour.w() * (1 - k / chunks) alpha.
  void draw(render::Renderer& r, int chunks, const render::Color& colour, float width) const;

 private:
  std::vector<render::Vec3f> points_;
  int head_ = 0, count_ = 0;
};

// The overlays asked for on the command line that apply to a particle simulation.
void drawParticleOverlays(render::Renderer& r, const sim::Simulation& sim, const struct Overlays& o,
                          float longestArrow);

}  // namespace opensim::demos
