// The GL context through EGL's surfaceless platform (EGL_MESA_platform_surfaceless): no
// window system and no default framebuffer; frames go to the context's framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>

#include "render/context_platform.h"
#include "render/error.h"

namespace opensim::render {
namespace {

std::string eglErrorText() {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("EGL error ") + hex;
}

class EglPlatform final : public GlPlatform {
 public:
  EglPlatform(int glMajor, int glMinor) {
    const std::string version = std::to_string(glMajor) + "." + std::to_string(glMinor);
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!clientExtensions ||
        std::string(clientExtensions).find("EGL_MESA_platform_surfaceless") == std::string::npos) {
      throw RenderError(
          "EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is not "
          "offered; is Mesa's libEGL (libegl-mesa0) installed?");
    }
    auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getDisplay)
      display_ = getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
      throw RenderError("EGL could not open the surfaceless display (" + eglErrorText() + ")");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      throw RenderError("EGL does not offer desktop OpenGL (" + eglErrorText() + ")");
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              glMajor,
                              EGL_CONTEXT_MINOR_VERSION,
                              glMinor,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    // No config: EGL_KHR_no_config_context, as there is no surface to match.
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) {
      throw RenderError("EGL could not create an OpenGL " + version + " core-profile context (" +
                        eglErrorText() + "; is the version supported?)");
    }
  }

  ~EglPlatform() override {
    if (display_ == EGL_NO_DISPLAY) return;
    if (context_ != EGL_NO_CONTEXT) {
      if (isCurrent()) release();
      eglDestroyContext(display_, context_);
    }
    // Not eglTerminate: the display is shared by every context of the process.
  }

  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw RenderError("eglMakeCurrent failed (" + eglErrorText() + ")");
    }
  }
  bool isCurrent() const override { return eglGetCurrentContext() == context_; }
  void release() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  GlProc procAddress(const char* name) const override {
    return reinterpret_cast<GlProc>(eglGetProcAddress(name));
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlPlatform> makeEglPlatform(int glMajor, int glMinor) {
  return std::make_unique<EglPlatform>(glMajor, glMinor);
}

}  // namespace opensim::render
