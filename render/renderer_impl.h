// Internal: the Renderer's GL state, shared by renderer.cpp (frames, textures),
// renderer_draw.cpp (geometry) and renderer_text.cpp (text).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "render/gl.h"
#include "render/renderer.h"
#include "render/shader_program.h"

namespace opensim::render {

struct GlyphAtlas;  // renderer_text.cpp

struct Renderer::Impl {
  OffscreenContext& context;
  std::unique_ptr<ShaderProgram> background, mesh, sphere, sprite, line, text, pointSprite,
      splatComposite;
  bool pointSprites = false;  // setPointSprites
  std::map<std::string, std::unique_ptr<Texture>> textures;
  std::unique_ptr<Texture> softSpot;

  // Samples sRGB textures without decoding them (EXT_texture_sRGB_decode): sprites are
  // blended in sRGB space, so decoding and re-encoding every fragment would be wasted work.
  GLuint rawSampler = 0;
  GLuint emptyVao = 0;
  GLuint meshVao = 0, meshPositions = 0, meshNormals = 0, meshUvs = 0, meshIndices = 0;
  GLuint sphereVao[2] = {0, 0}, sphereVertices[2] = {0, 0}, sphereIndices[2] = {0, 0};
  GLsizei sphereIndexCount[2] = {0, 0};
  GLuint sphereCentres = 0;
  GLuint spriteVao = 0, spriteCentres = 0, spriteColours = 0;
  GLuint lineVao = 0, lineEndpoints = 0;
  GLuint textVao = 0, textVertices = 0, textIndices = 0;
  GLsizei textIndexCapacity = 0;
  std::shared_ptr<GlyphAtlas> glyphs;  // made on the first drawText

  // The CPU splat path (renderer_splat.cpp): the splatter, its frame-sized buffer and the
  // texture it is composited from, and each sprite texture's mip levels read back from GL.
  SpriteSplatter splatter;
  image::Image splatBuffer;
  GLuint splatTexture = 0;
  std::map<std::uint64_t, MipChain> mipChains;  // by Texture::serial()

  // The background gradient, painted once into its own buffer and copied every frame.
  GLuint backgroundFbo = 0, backgroundColor = 0;
  bool backgroundPainted = false;
  Background paintedBackground;

  // The current frame.
  bool inFrame = false;
  Camera camera;
  std::optional<Camera> cameraOverride;  // overrideCamera
  Light light;
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity(), projection = view, viewProjection = view;

  explicit Impl(OffscreenContext& c);
  ~Impl();
  void createBuffers();
  void requireFrame(const char* call) const;
  Eigen::Vector2f viewport() const {
    return {static_cast<float>(context.width()), static_cast<float>(context.height())};
  }
  void setLighting(ShaderProgram& program, const Material& material);
  void applyBlend(Blend blend);
  void paintBackground(const Background& colours);
  void drawSpritesGl(std::span<const Vec3f> centres, std::span<const Color> colours, float size,
                     const Texture* tex, Blend blend);
  // Splats the additive sprites of projected side <= maxPixels, composites them into the
  // frame, and returns the indices of the rest.
  std::vector<std::uint32_t> splatSprites(std::span<const Vec3f> centres,
                                          std::span<const Color> colours, float size,
                                          const Texture& tex, float maxPixels);
};

// Streams data into a buffer object (orphaning the old storage, so no stall on llvmpipe).
inline void streamBuffer(GLenum target, GLuint buffer, const void* data, size_t bytes) {
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

// Throws RenderError naming the call and index if any component is NaN or infinite: a
// simulation that blew up must not turn silently into an empty or garbage frame.
void requireFinite(std::span<const Vec3f> points, const char* call, const char* what);

}  // namespace opensim::render
