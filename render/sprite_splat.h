// Small additive sprites splatted on the CPU: past a few hundred thousand sprites, llvmpipe's
// per-vertex work (not its fill rate) makes a million GL quads cost over a second a frame,
// while a sprite of a few pixels is a handful of pixel additions. The splatter projects each
// sprite as Renderer::drawSprites's camera-facing quad would (its corners snapped to 1/256 of
// a pixel, as llvmpipe snaps vertices), samples its texture as GL does (trilinear, from GL's
// own mip levels; only alpha when the texture's colour is the same everywhere), and adds round(255
// colour * texel * alpha) to every pixel whose centre the quad covers, saturating at 255: the
// unorm8 additive blend of (SRC_ALPHA, ONE). Sums of non-negative integers saturated at 255 do not
// depend on their order, so the result is the same bytes for any thread count and any partition.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "image/image.h"
#include "render/camera.h"

namespace opensim::render {

// Which way Renderer::drawSprites draws additive sprites (alpha-blended ones, whose result
// depends on their order, always go to GL).
enum class SpritePath {
  Auto,   // by kSplatRule
  Gl,     // GL quads (or points in draft quality)
  Splat,  // every additive sprite on the CPU, whatever its size
};
// "auto", "gl", "splat"; throws RenderError naming the text and the valid names.
SpritePath parseSpritePath(std::string_view name);
std::string_view spritePathName(SpritePath path);

// The automatic choice, in one place: a drawSprites call of at least minCount additive
// sprites splats those whose projected side is at most maxPixels and draws the larger ones
// with GL. Below minCount GL's vertex work is small and the splat's fixed cost (a full-frame
// buffer, its upload and composite) is not worth it; above maxPixels a sprite's pixels, not
// its vertices, are the cost, and GL fills them on every core. Measured by
// bench/render/million_bench.cpp (docs/performance.md).
struct SplatRule {
  std::size_t minCount;
  float maxPixels;
};
inline constexpr SplatRule kSplatRule{20000, 8.0f};

// A texture's mip levels as GL stores them (raw bytes, row 0 at t = 0), level 0 first.
struct MipChain {
  std::vector<image::Image> levels;
};

// Where the sprites land: the frame's view-projection, its size in pixels, and
// projection(1, 1) (the side in pixels of a unit at w = 1 is projection(1, 1) * height / 2),
// and its MSAA samples (a pixel at the rim of a sprite gets the share of its samples covered).
struct SplatFrame {
  Eigen::Matrix4f viewProjection;
  float projectionYY;
  int width, height;
  int samples = 1;
};

class SpriteSplatter {
 public:
  explicit SpriteSplatter(int threads);  // >= 1
  void setThreads(int threads);
  int threads() const { return threads_; }

  // Adds the sprites of projected side <= maxPixels into `target` (frame.width x
  // frame.height RGBA8, rows bottom-up as GL's framebuffer; alpha is left alone) and returns
  // the indices, ascending, of the larger ones (for GL). colours: one per sprite or one for
  // all. Sprites behind the near plane or beyond the far plane are dropped, as GL clips
  // them. bounds: the rows [first, last) touched, for a composite that skips the rest.
  struct Result {
    std::vector<std::uint32_t> left;
    int firstRow = 0, lastRow = 0;
  };
  Result splat(std::span<const Vec3f> centres, std::span<const Color> colours, float size,
               const MipChain& texture, const SplatFrame& frame, float maxPixels,
               image::Image& target);

 private:
  struct Projected {
    float x0, y1, side;  // window coordinates of the quad's left and top edges, its side
  };
  // A sprite in a band's list, with its colour: the bands read their lists in order.
  struct Binned {
    Projected at;
    float colour[4];
  };
  template <class Task>
  void parallel(int count, const Task& task);

  int threads_;
  std::vector<Projected> projected_;
  std::vector<std::uint8_t> taken_;  // per sprite: 0 dropped, 1 splatted, 2 left for GL
  std::vector<std::uint32_t> bandCounts_, bandStarts_;
  std::vector<Binned> binned_;
};

}  // namespace opensim::render
