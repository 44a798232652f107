// Draws a scene into the OffscreenContext and reads it back as a top-down RGBA image.
// One frame: beginFrame(camera) ... draw calls in painter's order for blended things ...
// finishFrame(). Shaders are GLSL files loaded from shaderDir when the Renderer is made.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "image/image.h"
#include "render/camera.h"
#include "render/context.h"
#include "render/error.h"
#include "render/sprite_splat.h"
#include "render/texture.h"

namespace opensim::render {

// The thesis's drawing conventions.
namespace palette {
inline const Color velocity{0.25f, 0.45f, 1.0f, 1};  // velocity vectors: blue
inline const Color force{1.0f, 0.2f, 0.15f, 1};      // force accumulators: red
inline const Color spring{1.0f, 0.6f, 0.1f, 1};      // springs: orange
inline const Color text{0.95f, 0.95f, 0.95f, 1};
}  // namespace palette

// Triangles: indices index positions (and normals/uvs, which are per vertex when given).
// normals empty -> flat shading from each triangle's geometric normal; uvs empty -> (0, 0).
// uv (0, 0) is the picture's bottom-left and v points up, as in OBJ/ASE files and assimp.
struct MeshData {
  std::vector<Vec3f> positions, normals;
  std::vector<Eigen::Vector2f> uvs;
  std::vector<std::uint32_t> indices;
};

struct Material {
  Color color{1, 1, 1, 1};  // multiplies the texture; alpha < 1 blends
  const Texture* texture = nullptr;
  bool lit = true;  // false: colour (x texture) as is
  float specular = 0.3f, shininess = 32;
  bool doubleSided = true;  // back faces lit with the flipped normal
};

enum class Blend {
  Opaque,    // depth tested and written
  Alpha,     // (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), sorted back to front, depth mask off
  Additive,  // (SRC_ALPHA, ONE), depth mask off: fire, glow
};

class Renderer {
 public:
  // Compiles every shader in shaderDir; throws RenderError naming a missing file, or the
  // file and the GLSL log of one that does not compile or link. The context must outlive
  // the Renderer (and any Texture): declare it first.
  Renderer(OffscreenContext& context, const std::filesystem::path& shaderDir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const;
  int height() const;

  // Loaded once per path (PNG, JPEG), kept for the Renderer's life; throws naming the file.
  const Texture& texture(const std::filesystem::path& file);
  // The default sprite: a soft round spot, white with a smooth alpha falloff.
  const Texture& softSpot() const;

  void beginFrame(const Camera& camera, const Background& background = {}, const Light& light = {});
  // The tiles of a sweep show one camera: while one is set, beginFrame uses it instead of
  // the camera it is given (nullopt: the given one again). camera(): the current frame's.
  void overrideCamera(std::optional<Camera> camera);
  const Camera& camera() const;
  // Streams the mesh to GL each call (meshes that follow particles change every frame).
  void drawMesh(const MeshData& mesh, const Material& material);
  void drawSpheres(std::span<const Vec3f> centres, float radius, const Color& color);  // lit
  void drawPoints(std::span<const Vec3f> centres, float pixelSize, const Color& color);
  // Camera-facing squares of side `size` (world units), one instanced draw call.
  // colours: one per sprite, or a single colour for all. tex nullptr = softSpot().
  // Additive sprites go through the CPU splatter (render/sprite_splat.h) when `path` says
  // so, or by kSplatRule when it is Auto; the result is composited here, in painter's order.
  // The splatted ones are not depth tested (they are drawn over opaque geometry).
  void drawSprites(std::span<const Vec3f> centres, std::span<const Color> colours, float size,
                   const Texture* tex, Blend blend, SpritePath path = SpritePath::Auto);
  void drawLines(std::span<const Vec3f> endpoints /* pairs */, const Color& color,
                 float widthPixels = 2);
  // Shaft from each origin to origin + scale * vector, with a head; zero vectors are skipped.
  void drawArrows(std::span<const Vec3f> origins, std::span<const Vec3f> vectors, float scale,
                  const Color& color, float widthPixels = 2);
  // A lit square plane at height y, centred under the camera target, with a faint grid
  // every `spacing` (0 = none) and a rim that fades into the background. Draw it first.
  void drawGround(float y, float halfExtent, float spacing,
                  const Color& color = {0.33f, 0.35f, 0.38f, 1});
  // Screen-space text, (x, y) = top-left corner in pixels from the frame's top-left;
  // pixelHeight is the line height. A soft shadow keeps it readable on any background.
  void drawText(int x, int y, std::string_view text, float pixelHeight, const Color& color);
  static int textWidth(std::string_view text, float pixelHeight);

  // Resolves MSAA and reads the frame back: top-down RGBA8, alpha 255.
  image::Image finishFrame();
  // The same into `frame`, reusing its memory when it already has the size: at 720p that
  // spares allocating and clearing 3.7 MB a frame. Feed it Mp4Writer::recycledFrame().
  void finishFrame(image::Image& frame);
  // finishFrame without the read-back, for render/frame_pipeline.h: ends the frame, resolves
  // MSAA and leaves the single-sampled frame bound as GL_READ_FRAMEBUFFER. Throws RenderError
  // if GL reported an error during the frame.
  void resolveFrame();

  // Draft quality (render/quality.h): drawSprites draws GL points, square on screen, instead
  // of camera-facing quads. Off by default.
  void setPointSprites(bool on);
  // Threads of the sprite splatter (>= 1; default: the machine's hardware threads). The
  // frames are the same bytes for any number.
  void setSplatThreads(int threads);

  // Test hook: the view-projection matrix of the current frame.
  Eigen::Matrix4f viewProjection() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace opensim::render
