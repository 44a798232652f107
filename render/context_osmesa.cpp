// The GL context through OSMesa (removed from Mesa in 25.1; built only when found).
#include <string>
#include <vector>

#include "render/gl.h"  // GLEW before osmesa.h, which expects GLAPI (GLEW undefines it)
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

#include "render/context_platform.h"
#include "render/error.h"

namespace opensim::render {
namespace {

class OsmesaPlatform final : public GlPlatform {
 public:
  OsmesaPlatform(int glMajor, int glMinor) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           glMajor,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           glMinor,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) {
      throw RenderError("OSMesa could not create an OpenGL " + std::to_string(glMajor) + "." +
                        std::to_string(glMinor) +
                        " core-profile context (is Mesa's llvmpipe installed and the version "
                        "supported?)");
    }
  }
  ~OsmesaPlatform() override {
    if (isCurrent()) release();
    OSMesaDestroyContext(context_);
  }
  // OSMesa needs a buffer to bind; frames go to the framebuffer objects, so a tiny one.
  void makeCurrent() override {
    if (!OSMesaMakeCurrent(context_, dummyBuffer_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      throw RenderError("OSMesaMakeCurrent failed: cannot make the off-screen context current");
    }
  }
  bool isCurrent() const override { return OSMesaGetCurrentContext() == context_; }
  void release() override { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
  GlProc procAddress(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> dummyBuffer_ = std::vector<unsigned char>(4 * 4 * 4);
};

}  // namespace

std::unique_ptr<GlPlatform> makeOsmesaPlatform(int glMajor, int glMinor) {
  return std::make_unique<OsmesaPlatform>(glMajor, glMinor);
}

}  // namespace opensim::render
