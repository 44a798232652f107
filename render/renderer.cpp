#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "render/renderer_impl.h"

namespace opensim::render {
namespace {

// A white spot whose alpha falls smoothly from 1 at the centre to 0 at the rim.
image::Image softSpotImage(int size) {
  image::Image img(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float dx = (static_cast<float>(x) + 0.5f) / static_cast<float>(size) * 2 - 1;
      const float dy = (static_cast<float>(y) + 0.5f) / static_cast<float>(size) * 2 - 1;
      const float r2 = std::min(dx * dx + dy * dy, 1.0f);
      const float falloff = (1 - r2) * (1 - r2);
      std::uint8_t* p = img.pixel(x, y);
      p[0] = p[1] = p[2] = 255;
      p[3] = static_cast<std::uint8_t>(std::lround(255 * falloff));
    }
  }
  return img;
}

}  // namespace

void requireFinite(std::span<const Vec3f> points, const char* call, const char* what) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream msg;
      msg << call << ": " << what << " " << i << " is not finite (" << points[i].x() << ", "
          << points[i].y() << ", " << points[i].z() << ")";
      throw RenderError(msg.str());
    }
  }
}

Renderer::Renderer(OffscreenContext& context, const std::filesystem::path& shaderDir)
    : impl_(std::make_unique<Impl>(context)) {
  context.makeCurrent();
  if (!std::filesystem::is_directory(shaderDir)) {
    throw RenderError("shader folder " + shaderDir.string() + " does not exist");
  }
  auto load = [&](const char* vert, const char* frag) {
    return std::make_unique<ShaderProgram>(shaderDir / vert, shaderDir / frag);
  };
  impl_->background = load("background.vert", "background.frag");
  impl_->mesh = load("mesh.vert", "lit.frag");
  impl_->sphere = load("sphere.vert", "lit.frag");
  impl_->sprite = load("sprite.vert", "sprite.frag");
  impl_->pointSprite = load("point_sprite.vert", "point_sprite.frag");
  impl_->line = load("line.vert", "flat.frag");
  impl_->text = load("glyph.vert", "glyph.frag");
  impl_->splatComposite = load("splat.vert", "splat.frag");
  impl_->createBuffers();
  impl_->softSpot = std::make_unique<Texture>(softSpotImage(64));
}

Renderer::~Renderer() = default;

Renderer::Impl::Impl(OffscreenContext& c)
    : context(c), splatter(int(std::max(1u, std::thread::hardware_concurrency()))) {}

Renderer::Impl::~Impl() {
  context.makeCurrent();
  const GLuint vaos[] = {emptyVao,  meshVao, sphereVao[0], sphereVao[1],
                         spriteVao, lineVao, textVao};
  const GLuint buffers[] = {
      meshPositions,     meshNormals,      meshUvs,          meshIndices,   sphereVertices[0],
      sphereVertices[1], sphereIndices[0], sphereIndices[1], sphereCentres, spriteCentres,
      spriteColours,     lineEndpoints,    textVertices,     textIndices};
  glDeleteVertexArrays(static_cast<GLsizei>(std::size(vaos)), vaos);
  if (rawSampler) glDeleteSamplers(1, &rawSampler);
  if (splatTexture) glDeleteTextures(1, &splatTexture);
  if (backgroundFbo) glDeleteFramebuffers(1, &backgroundFbo);
  if (backgroundColor) glDeleteRenderbuffers(1, &backgroundColor);
  glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
}

int Renderer::width() const {
  return impl_->context.width();
}
int Renderer::height() const {
  return impl_->context.height();
}

const Texture& Renderer::texture(const std::filesystem::path& file) {
  const std::string key = std::filesystem::weakly_canonical(file).string();
  auto it = impl_->textures.find(key);
  if (it == impl_->textures.end()) {
    it = impl_->textures.emplace(key, std::make_unique<Texture>(Texture::fromFile(file))).first;
  }
  return *it->second;
}

const Texture& Renderer::softSpot() const {
  return *impl_->softSpot;
}

void Renderer::setPointSprites(bool on) {
  impl_->pointSprites = on;
}

Eigen::Matrix4f Renderer::viewProjection() const {
  return impl_->viewProjection;
}

void Renderer::Impl::requireFrame(const char* call) const {
  if (!inFrame)
    throw RenderError(std::string(call) + ": called outside beginFrame()/finishFrame()");
}

void Renderer::overrideCamera(std::optional<Camera> camera) {
  impl_->cameraOverride = std::move(camera);
}

const Camera& Renderer::camera() const {
  return impl_->camera;
}

void Renderer::beginFrame(const Camera& given, const Background& background, const Light& light) {
  Impl& s = *impl_;
  const Camera& camera = s.cameraOverride ? *s.cameraOverride : given;
  if (!(camera.eye - camera.target).allFinite() || (camera.eye - camera.target).norm() == 0) {
    throw RenderError("beginFrame: camera eye and target must be finite and distinct");
  }
  s.camera = camera;
  s.light = light;
  s.view = camera.view();
  s.projection = camera.projection(static_cast<float>(width()) / static_cast<float>(height()));
  s.viewProjection = s.projection * s.view;
  s.inFrame = true;

  glViewport(0, 0, width(), height());
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  if (!s.backgroundPainted || !s.paintedBackground.top.cwiseEqual(background.top).all() ||
      !s.paintedBackground.bottom.cwiseEqual(background.bottom).all()) {
    s.paintBackground(background);
  }
  // Copying the painted gradient is a memory copy; shading it anew every frame is not.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.backgroundFbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.context.drawFramebuffer());
  const int w = width(), h = height();
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, s.context.drawFramebuffer());
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  // The background made every pixel opaque; keep alpha at 1 whatever is blended on top.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
}

void Renderer::Impl::paintBackground(const Background& colours) {
  if (!backgroundFbo) {
    glGenFramebuffers(1, &backgroundFbo);
    glGenRenderbuffers(1, &backgroundColor);
    glBindRenderbuffer(GL_RENDERBUFFER, backgroundColor);
    const int w = context.width(), h = context.height();
    if (context.samples() > 1) {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, context.samples(), GL_RGBA8, w, h);
    } else {
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, backgroundFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              backgroundColor);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("background framebuffer of " + std::to_string(w) + "x" + std::to_string(h) +
                        " is incomplete (out of memory?)");
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, backgroundFbo);
  background->use();
  background->set("topColor", colours.top);
  background->set("bottomColor", colours.bottom);
  constexpr int kBands = 48;  // 15 px each at 720p: the sRGB curve is linear enough within
  background->set("bands", kBands);
  glBindVertexArray(emptyVao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * (kBands + 1));
  paintedBackground = colours;
  backgroundPainted = true;
}

image::Image Renderer::finishFrame() {
  image::Image frame;
  finishFrame(frame);
  return frame;
}

void Renderer::resolveFrame() {
  Impl& s = *impl_;
  s.requireFrame("finishFrame");
  s.inFrame = false;
  const int w = width(), h = height();
  if (s.context.drawFramebuffer() != s.context.resolveFramebuffer()) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.context.drawFramebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.context.resolveFramebuffer());
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.context.resolveFramebuffer());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw RenderError("OpenGL reported error " + std::to_string(error) + " during the frame");
  }
}

void Renderer::finishFrame(image::Image& frame) {
  resolveFrame();
  const int w = width(), h = height();
  frame.width = w;
  frame.height = h;
  frame.rgba.resize(static_cast<size_t>(w) * h * 4);  // no new memory if it already fits
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, frame.rgba.data());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw RenderError("OpenGL reported error " + std::to_string(error) + " reading the frame back");
  }
  image::flipRows(frame);  // GL's rows are bottom-up
}

void Renderer::Impl::applyBlend(Blend blend) {
  switch (blend) {
    case Blend::Opaque:
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
      break;
    case Blend::Alpha:
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      break;
    case Blend::Additive:
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE);
      glDepthMask(GL_FALSE);
      break;
  }
}

void Renderer::Impl::setLighting(ShaderProgram& program, const Material& material) {
  program.set("viewProjection", viewProjection);
  program.set("color", material.color);
  program.set("lit", material.lit ? 1 : 0);
  program.set("doubleSided", material.doubleSided ? 1 : 0);
  program.set("lightDirection", Vec3f(light.direction.normalized()));
  program.set("lightColor", light.color);
  program.set("ambient", light.ambient);
  program.set("specular", material.specular);
  program.set("shininess", material.shininess);
  program.set("eyePosition", camera.eye);
  program.set("gridSpacing", 0.0f);
  program.set("gridRadius", 0.0f);
  const Texture* tex = material.texture;
  program.set("useTexture", tex ? 1 : 0);
  program.set("tex", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, tex ? tex->glName() : 0);
}

}  // namespace opensim::render
