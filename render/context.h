// An off-screen OpenGL core-profile context, through EGL's surfaceless platform or OSMesa
// (both reach Mesa's llvmpipe here: no display, no GPU), with a multisampled framebuffer
// and a single-sampled one it is resolved into before read-back.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "render/error.h"

namespace opensim::render {

// How the context is made: `--gl auto|egl|osmesa`. Auto takes the first that works, in the
// order of glBackends(); $OPENSIM_GL (egl or osmesa) makes Auto mean that one.
enum class GlBackend { Auto, Egl, OSMesa };
std::string_view glBackendName(GlBackend backend);
// "auto", "egl" or "osmesa"; throws RenderError naming the text and the valid names.
GlBackend parseGlBackend(std::string_view name);
// The backends built in, in the order Auto tries them (OSMesa only when it was found).
const std::vector<GlBackend>& glBackends();

struct ContextOptions {
  int width = 1280;
  int height = 720;
  int samples = 4;  // MSAA samples; 1 disables multisampling
  // Core-profile version asked of OSMesa (4.5 is available with Mesa 22; 3.3 is the minimum).
  int glMajor = 4;
  int glMinor = 5;
  GlBackend backend = GlBackend::Auto;
};

// Creates the context and makes it current on the calling thread; GL calls made through the
// Renderer must come from that thread. Throws RenderError naming the problem: a size of 0 or
// beyond GL_MAX_RENDERBUFFER_SIZE / GL_MAX_VIEWPORT_DIMS, more samples than GL_MAX_SAMPLES,
// a context the backend cannot make (for Auto: every backend's reason), GLEW failing, or an
// incomplete framebuffer.
class OffscreenContext {
 public:
  explicit OffscreenContext(const ContextOptions& options = {});
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const;
  int height() const;
  int samples() const;
  void makeCurrent();
  GlBackend backend() const;       // the one in use (never Auto)
  std::string glRenderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  // GL names of the framebuffer drawn into (multisampled, or the resolve one when
  // samples == 1) and of the single-sampled one read back: for the Renderer and for
  // benchmarks that drive GL directly.
  unsigned drawFramebuffer() const;
  unsigned resolveFramebuffer() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace opensim::render
