// The GL backends (render/context.h): each makes a working context and says which it is,
// and every thesis demo's golden stills come out byte-identical through EGL and OSMesa
// (both reach Mesa's llvmpipe, so any difference is the context code's).
#include <gtest/gtest.h>

#include <set>

#include "app/render_job.h"
#include "demos/frame_source.h"
#include "render/context.h"
#include "render/renderer.h"
#include "tests/golden/golden_env.h"
#include "tests/golden/golden_stills.h"

namespace opensim {
namespace {

using render::GlBackend;

TEST(GlBackends, NamesRoundTripAndABadNameSaysTheValidOnes) {
  for (GlBackend b : {GlBackend::Auto, GlBackend::Egl, GlBackend::OSMesa})
    EXPECT_EQ(render::parseGlBackend(render::glBackendName(b)), b);
  try {
    render::parseGlBackend("glx");
    FAIL() << "no error for --gl glx";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'glx'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("auto, egl, osmesa"), std::string::npos) << e.what();
  }
}

TEST(GlBackends, EachBuiltBackendMakesAnLlvmpipeContextAndSaysWhichItIs) {
  ASSERT_FALSE(render::glBackends().empty());
  EXPECT_EQ(render::glBackends().front(), GlBackend::Egl);  // auto tries EGL first
  for (GlBackend b : render::glBackends()) {
    render::ContextOptions options{32, 32, 4};
    options.backend = b;
    render::OffscreenContext context(options);
    EXPECT_EQ(context.backend(), b);
    EXPECT_NE(context.glRenderer().find("llvmpipe"), std::string::npos) << context.glRenderer();
  }
  render::OffscreenContext automatic({32, 32, 4});
  EXPECT_EQ(automatic.backend(), render::glBackends().front());
}

#ifdef OPENSIM_TEST_OSMESA  // the build has both backends to compare
// One run of the demo through `backend`, drawing the stills its golden test draws.
std::vector<image::Image> goldenStills(const demos::DemoInfo& info, GlBackend backend) {
  render::ContextOptions options{golden::kWidth, golden::kHeight, golden::kSamples};
  options.backend = backend;
  render::OffscreenContext context(options);
  render::Renderer renderer(context, demos::locateShaders());
  const demos::Assets assets = demos::Assets::locate();
  demos::FrameSource source(info, info.make({}, assets), golden::kFps);
  std::vector<image::Image> images;
  for (const auto& spec : golden::planStills(info, golden::thresholds().settingsFor(info.name))) {
    const demos::Overlays overlays = demos::Overlays::parse(spec.overlays);
    demos::DrawContext draw{renderer, overlays, assets, golden::kWidth, golden::kHeight};
    images.push_back(source.render(spec.frame, draw));
  }
  return images;
}

class EglMatchesOsmesa : public testing::TestWithParam<std::string> {};

TEST_P(EglMatchesOsmesa, GoldenStillsAreByteIdentical) {
  const demos::DemoInfo& info = demos::findDemo(GetParam());
  const auto egl = goldenStills(info, GlBackend::Egl);
  const auto osmesa = goldenStills(info, GlBackend::OSMesa);
  ASSERT_FALSE(egl.empty());
  ASSERT_EQ(egl.size(), osmesa.size());
  for (size_t i = 0; i < egl.size(); ++i) {
    // A drawn frame, not an empty one: many colours.
    std::set<std::uint32_t> colours;
    for (size_t p = 0; p + 3 < egl[i].rgba.size() && colours.size() < 100; p += 4)
      colours.insert(std::uint32_t{egl[i].rgba[p]} | std::uint32_t{egl[i].rgba[p + 1]} << 8 |
                     std::uint32_t{egl[i].rgba[p + 2]} << 16);
    EXPECT_GE(colours.size(), 100u) << "still " << i << " looks empty";
    EXPECT_EQ(egl[i].width, osmesa[i].width);
    EXPECT_EQ(egl[i].height, osmesa[i].height);
    EXPECT_TRUE(egl[i].rgba == osmesa[i].rgba) << info.name << " still " << i << " differs";
  }
}

std::vector<std::string> demoNames() {
  std::vector<std::string> names;
  for (const auto& d : demos::registry()) names.push_back(d.name);
  return names;
}
INSTANTIATE_TEST_SUITE_P(EveryDemo, EglMatchesOsmesa, testing::ValuesIn(demoNames()),
                         [](const auto& param) { return param.param; });
#endif

}  // namespace
}  // namespace opensim
