// The bare baseline: the same instanced textured additive sprites drawn with raw GL and
// nothing around it (no validation, no state tracking, no background pass: a glClear).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace opensim::render::bench {

class BareSprites {
 public:
  BareSprites();  // needs the current context
  BareSprites(const BareSprites&) = delete;
  BareSprites& operator=(const BareSprites&) = delete;
  ~BareSprites();
  void draw(const std::vector<Eigen::Vector3f>& centres, const Eigen::Matrix4f& viewProjection,
            const Eigen::Matrix4f& view, float size, const Eigen::Vector4f& colour,
            unsigned texture, unsigned framebuffer, int width, int height);

 private:
  unsigned program_ = 0, vao_ = 0, buffer_ = 0;
};

// The same sprites as GL points (one vertex each, gl_PointSize the quad's projected side):
// the cheaper GL baseline for many small sprites.
class BarePoints {
 public:
  BarePoints();  // needs the current context
  BarePoints(const BarePoints&) = delete;
  BarePoints& operator=(const BarePoints&) = delete;
  ~BarePoints();
  // pixelsPerUnit: projection(1, 1) * height / 2, the side in pixels of a unit at w = 1.
  void draw(const std::vector<Eigen::Vector3f>& centres, const Eigen::Matrix4f& viewProjection,
            float pixelsPerUnit, float size, const Eigen::Vector4f& colour, unsigned texture,
            unsigned framebuffer, int width, int height);

 private:
  unsigned program_ = 0, vao_ = 0, buffer_ = 0;
};

void glFinishNow();  // glFinish, for callers without GL headers

}  // namespace opensim::render::bench
