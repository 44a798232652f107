// Internal: one way of making a GL context current (EGL surfaceless, OSMesa). The context
// itself (framebuffers, limits, GLEW) is the same for every platform: render/context.cpp.
#pragma once

#include <memory>

namespace opensim::render {

using GlProc = void (*)();

class GlPlatform {
 public:
  virtual ~GlPlatform() = default;
  virtual void makeCurrent() = 0;  // throws RenderError
  virtual bool isCurrent() const = 0;
  virtual void release() = 0;  // makes no context current
  // GL entry points for GLEW (core functions included).
  virtual GlProc procAddress(const char* name) const = 0;
};

// Each creates a core-profile context of that version, or throws RenderError saying why.
std::unique_ptr<GlPlatform> makeEglPlatform(int glMajor, int glMinor);
std::unique_ptr<GlPlatform> makeOsmesaPlatform(int glMajor, int glMinor);

}  // namespace opensim::render
