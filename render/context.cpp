#include "render/context.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "render/context_platform.h"
#include "render/gl.h"

namespace opensim::render {
namespace {

// The platform whose context was made current last: GLEW's loader (below) asks it.
thread_local const GlPlatform* loaderPlatform = nullptr;

}  // namespace
}  // namespace opensim::render

// Debian's GLEW fetches every entry point through glXGetProcAddressARB. Defining that symbol
// here (it lands in the executable, which the dynamic linker searches first) routes GLEW to
// the current platform's loader. There is no GLX: its functions are not found (EGL's loader
// would hand out stubs for any name, and GLEW would then call into libGLX without a display).
extern "C" void (*glXGetProcAddressARB(const GLubyte* name))() {
  const auto* platform = opensim::render::loaderPlatform;
  const char* text = reinterpret_cast<const char*>(name);
  if (!platform || std::string_view(text).starts_with("glX")) return nullptr;
  return platform->procAddress(text);
}

namespace opensim::render {
namespace {

// The names of --gl.
constexpr std::pair<GlBackend, std::string_view> kBackendNames[] = {
    {GlBackend::Auto, "auto"}, {GlBackend::Egl, "egl"}, {GlBackend::OSMesa, "osmesa"}};

// The backends built in and how each makes its context. Auto tries them in this order: EGL
// first, as Mesa 25.1 removed OSMesa.
struct BackendEntry {
  GlBackend backend;
  std::unique_ptr<GlPlatform> (*make)(int glMajor, int glMinor);
};
const std::vector<BackendEntry>& backendTable() {
  static const std::vector<BackendEntry> table = {
      {GlBackend::Egl, makeEglPlatform},
#ifdef OPENSIM_HAVE_OSMESA
      {GlBackend::OSMesa, makeOsmesaPlatform},
#endif
  };
  return table;
}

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

// The platform for `wanted` (Auto: $OPENSIM_GL, else the first that works).
std::pair<GlBackend, std::unique_ptr<GlPlatform>> makePlatform(GlBackend wanted, int major,
                                                               int minor) {
  if (wanted == GlBackend::Auto) {
    if (const char* env = std::getenv("OPENSIM_GL"); env && *env) wanted = parseGlBackend(env);
  }
  std::string reasons;
  for (const BackendEntry& entry : backendTable()) {
    if (wanted != GlBackend::Auto && wanted != entry.backend) continue;
    try {
      return {entry.backend, entry.make(major, minor)};
    } catch (const RenderError& e) {
      if (wanted != GlBackend::Auto) throw;
      reasons += "\n  " + std::string(glBackendName(entry.backend)) + ": " + e.what();
    }
  }
  if (wanted != GlBackend::Auto) {
    throw RenderError("--gl " + std::string(glBackendName(wanted)) +
                      ": this build has no such backend (OSMesa was not found when it was "
                      "configured); use --gl egl");
  }
  throw RenderError("no GL backend could make a context:" + reasons);
}

}  // namespace

std::string_view glBackendName(GlBackend backend) {
  for (const auto& [b, name] : kBackendNames)
    if (b == backend) return name;
  return "?";
}

GlBackend parseGlBackend(std::string_view name) {
  std::string valid;
  for (const auto& [b, n] : kBackendNames) {
    if (n == name) return b;
    valid += (valid.empty() ? "" : ", ") + std::string(n);
  }
  throw RenderError("--gl: unknown backend '" + std::string(name) + "'; valid: " + valid);
}

const std::vector<GlBackend>& glBackends() {
  static const std::vector<GlBackend> list = [] {
    std::vector<GlBackend> out;
    for (const BackendEntry& e : backendTable()) out.push_back(e.backend);
    return out;
  }();
  return list;
}

struct OffscreenContext::State {
  GlBackend backend = GlBackend::Auto;
  std::unique_ptr<GlPlatform> platform;
  int width = 0, height = 0, samples = 1;
  GLuint msaaFbo = 0, msaaColor = 0, msaaDepth = 0;
  GLuint resolveFbo = 0, resolveColor = 0, resolveDepth = 0;

  void makeCurrent() {
    platform->makeCurrent();
    loaderPlatform = platform.get();
  }

  ~State() {
    if (!platform) return;
    if (resolveFbo) {  // GL objects exist only once GLEW succeeded
      try {
        if (!platform->isCurrent()) platform->makeCurrent();
        const GLuint fbos[] = {msaaFbo, resolveFbo};
        const GLuint rbs[] = {msaaColor, msaaDepth, resolveColor, resolveDepth};
        glDeleteFramebuffers(2, fbos);
        glDeleteRenderbuffers(4, rbs);
      } catch (const RenderError&) {
        // Cannot be made current: the context's objects go with it.
      }
    }
    if (loaderPlatform == platform.get()) loaderPlatform = nullptr;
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
  std::tie(state_->backend, state_->platform) =
      makePlatform(options.backend, options.glMajor, options.glMinor);
  const std::string via(glBackendName(state_->backend));
  state_->makeCurrent();
  glewExperimental = GL_TRUE;
  const GLenum glewStatus = glewInit();
  // GLEW also probes GLX, which has no display here; the GL part is what counts.
  if (glewStatus != GLEW_OK && glewStatus != GLEW_ERROR_GLX_VERSION_11_ONLY &&
      glewStatus != GLEW_ERROR_NO_GLX_DISPLAY) {
    throw RenderError("GLEW could not load GL entry points through " + via + ": " +
                      reinterpret_cast<const char*>(glewGetErrorString(glewStatus)));
  }
  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (!renderer || !GLEW_VERSION_3_3) {
    throw RenderError("the " + via +
                      " context does not offer OpenGL 3.3 core (with OSMesa: check that "
                      "libOSMesa is linked before libGL)");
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
GlBackend OffscreenContext::backend() const {
  return state_->backend;
}
std::string OffscreenContext::glRenderer() const {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text ? text : "";
}
unsigned OffscreenContext::drawFramebuffer() const {
  return state_->samples > 1 ? state_->msaaFbo : state_->resolveFbo;
}
unsigned OffscreenContext::resolveFramebuffer() const {
  return state_->resolveFbo;
}

}  // namespace opensim::render
