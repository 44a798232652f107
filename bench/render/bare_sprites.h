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

void glFinishNow();  // glFinish, for callers without GL headers

}  // namespace opensim::render::bench
