#include "tests/golden/golden_stills.h"

#include "tests/golden/golden_env.h"

namespace opensim::golden {

std::vector<RenderedStill> renderStills(const demos::DemoInfo& info,
                                        const std::vector<StillSpec>& stills) {
  Stage& s = stage();
  return demos::renderGoldenStills(info, stills, s.renderer, s.assets);
}

std::filesystem::path demoGoldenDir(const std::string& demo) {
  return goldenDir() / demo;
}

}  // namespace opensim::golden
