#include "render/context.h"

#include <algorithm>
#include <string>
#include <vector>

#include "render/gl.h"

// Debian's GLEW is built for GLX and fetches every entry point through glXGetProcAddressARB.
// Defining that symbol here (it lands in the executable, which the dynamic linker searches
// first) routes GLEW to OSMesa's loader, so no X display is ever needed.
extern "C" void (*glXGetProcAddressARB(const GLubyte* name))() {
  return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}

namespace opensim::render {
namespace {

std::string sizeText(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

GLuint makeRenderbuffer(GLenum format, int samples, int w, int h) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  }
  return rb;
}

}  // namespace

struct OffscreenContext::State {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> dummyBuffer = std::vector<unsigned char>(4 * 4 * 4);
  int width = 0, height = 0, samples = 1;
  GLuint msaaFbo = 0, msaaColor = 0, msaaDepth = 0;
  GLuint resolveFbo = 0, resolveColor = 0, resolveDepth = 0;

  void makeCurrent() {
    // OSMesa needs a buffer to bind; frames go to our framebuffer objects, so a tiny one.
    if (!OSMesaMakeCurrent(osmesa, dummyBuffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      throw RenderError("OSMesaMakeCurrent failed: cannot make the off-screen context current");
    }
  }

  ~State() {
    if (!osmesa) return;
    if (OSMesaGetCurrentContext() != osmesa) {
      OSMesaMakeCurrent(osmesa, dummyBuffer.data(), GL_UNSIGNED_BYTE, 4, 4);
    }
    if (resolveFbo) {  // GL objects exist only once GLEW succeeded
      const GLuint fbos[] = {msaaFbo, resolveFbo};
      const GLuint rbs[] = {msaaColor, msaaDepth, resolveColor, resolveDepth};
      glDeleteFramebuffers(2, fbos);
      glDeleteRenderbuffers(4, rbs);
    }
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(osmesa);
  }
};

OffscreenContext::OffscreenContext(const ContextOptions& options)
    : state_(std::make_unique<State>()) {
  const std::string size = sizeText(options.width, options.height);
  if (options.width <= 0 || options.height <= 0) {
    throw RenderError("off-screen context size " + size +
                      ": width and height must be at least 1 pixel");
  }
  if (options.samples < 1) {
    throw RenderError("off-screen context: samples = " + std::to_string(options.samples) +
                      ", expected 1 (no MSAA) or more");
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         options.glMajor,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         options.glMinor,
                         0};
  state_->osmesa = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!state_->osmesa) {
    throw RenderError("OSMesa could not create an OpenGL " + std::to_string(options.glMajor) + "." +
                      std::to_string(options.glMinor) +
                      " core-profile context (is Mesa's llvmpipe installed and the version "
                      "supported?)");
  }
  state_->makeCurrent();
  glewExperimental = GL_TRUE;
  const GLenum glewStatus = glewInit();
  // GLEW also probes GLX, which has no display here; the GL part is what counts.
  if (glewStatus != GLEW_OK && glewStatus != GLEW_ERROR_GLX_VERSION_11_ONLY) {
    throw RenderError(std::string("GLEW could not load GL entry points through OSMesa: ") +
                      reinterpret_cast<const char*>(glewGetErrorString(glewStatus)));
  }
  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (!renderer || !GLEW_VERSION_3_3) {
    throw RenderError(
        "the OSMesa context does not offer OpenGL 3.3 core (check that libOSMesa is linked "
        "before libGL)");
  }
  glGetError();  // GLEW's probing may leave GL_INVALID_ENUM behind in core profiles

  GLint maxRenderbuffer = 0, maxViewport[2] = {0, 0}, maxSamples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  const int maxW = std::min<int>(maxRenderbuffer, maxViewport[0]);
  const int maxH = std::min<int>(maxRenderbuffer, maxViewport[1]);
  if (options.width > maxW || options.height > maxH) {
    throw RenderError("off-screen context size " + size + " exceeds this GL's limit of " +
                      sizeText(maxW, maxH) + " (GL_MAX_RENDERBUFFER_SIZE / GL_MAX_VIEWPORT_DIMS)");
  }
  if (options.samples > maxSamples) {
    throw RenderError("off-screen context: " + std::to_string(options.samples) +
                      " MSAA samples asked, this GL allows at most " + std::to_string(maxSamples) +
                      " (GL_MAX_SAMPLES)");
  }
  state_->width = options.width;
  state_->height = options.height;
  state_->samples = options.samples;

  auto buildFbo = [&](GLuint& fbo, GLuint& color, GLuint& depth, int samples) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    color = makeRenderbuffer(GL_RGBA8, samples, options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    depth = makeRenderbuffer(GL_DEPTH_COMPONENT24, samples, options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("off-screen framebuffer " + size + " with " + std::to_string(samples) +
                        " samples is incomplete (GL status " + std::to_string(status) +
                        "); out of memory?");
    }
  };
  buildFbo(state_->resolveFbo, state_->resolveColor, state_->resolveDepth, 1);
  if (options.samples > 1) {
    buildFbo(state_->msaaFbo, state_->msaaColor, state_->msaaDepth, options.samples);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer());
  glViewport(0, 0, options.width, options.height);
}

OffscreenContext::~OffscreenContext() = default;

int OffscreenContext::width() const {
  return state_->width;
}
int OffscreenContext::height() const {
  return state_->height;
}
int OffscreenContext::samples() const {
  return state_->samples;
}
void OffscreenContext::makeCurrent() {
  state_->makeCurrent();
}
unsigned OffscreenContext::drawFramebuffer() const {
  return state_->samples > 1 ? state_->msaaFbo : state_->resolveFbo;
}
unsigned OffscreenContext::resolveFramebuffer() const {
  return state_->resolveFbo;
}

}  // namespace opensim::render
