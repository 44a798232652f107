// A consumer of the installed render layer: its static library and the GL libraries it needs
// link in the exported order, and a context comes up through every built backend.
#include <opensim/render/context.h>

#include <cstdio>
#include <string>

int main() {
  using namespace opensim::render;
  int failures = 0;
  for (GlBackend backend : glBackends()) {
    ContextOptions options{16, 16, 1};
    options.backend = backend;
    OffscreenContext context(options);
    const std::string renderer = context.glRenderer();
    std::printf("%s: %s\n", std::string(glBackendName(backend)).c_str(), renderer.c_str());
    if (context.backend() != backend || renderer.empty()) ++failures;
  }
  return failures == 0 && !glBackends().empty() ? 0 : 1;
}
