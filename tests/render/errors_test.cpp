// Each failure names the thing at fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "render/mp4_writer.h"
#include "render/renderer.h"

namespace opensim::render {
namespace {

namespace fs = std::filesystem;

// Runs f, expects a RenderError whose message contains every one of `parts`.
template <class F>
void expectRenderError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no RenderError thrown";
  } catch (const RenderError& e) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "message \"" << e.what() << "\" lacks \"" << part << "\"";
    }
  }
}

class ErrorsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("opensim_render_errors_" +
           std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path copyOfShaders() {
    fs::copy(OPENSIM_SHADER_DIR, dir / "shaders", fs::copy_options::recursive);
    return dir / "shaders";
  }
  fs::path dir;
};

TEST_F(ErrorsTest, ZeroSizeIsRefused) {
  expectRenderError([] { OffscreenContext({0, 10, 4}); }, {"0x10", "at least 1"});
  expectRenderError([] { OffscreenContext({10, -1, 4}); }, {"10x-1"});
}

TEST_F(ErrorsTest, SizeBeyondTheLimitIsRefused) {
  expectRenderError([] { OffscreenContext({1 << 20, 16, 1}); }, {"1048576x16", "limit"});
}

TEST_F(ErrorsTest, TooManySamplesIsRefused) {
  expectRenderError([] { OffscreenContext({16, 16, 1024}); }, {"1024", "GL_MAX_SAMPLES"});
}

TEST_F(ErrorsTest, ContextNoBackendCanMakeItSaysEachOnesReason) {
  ContextOptions impossible;
  impossible.glMajor = 9;
  impossible.glMinor = 9;
  expectRenderError([&] { OffscreenContext{impossible}; }, {"EGL could not create", "9.9"});
  const auto& built = glBackends();
  if (std::find(built.begin(), built.end(), GlBackend::OSMesa) != built.end()) {
    expectRenderError([&] { OffscreenContext{impossible}; }, {"OSMesa could not create"});
  }
}

TEST_F(ErrorsTest, MissingShaderFolderAndFile) {
  OffscreenContext context({16, 16, 1});
  expectRenderError([&] { Renderer(context, dir / "nowhere"); }, {"nowhere", "does not exist"});
  const fs::path shaders = copyOfShaders();
  fs::remove(shaders / "sprite.frag");
  expectRenderError([&] { Renderer(context, shaders); }, {"sprite.frag", "cannot be opened"});
}

TEST_F(ErrorsTest, ShaderThatDoesNotCompileGivesFileAndGlslLog) {
  OffscreenContext context({16, 16, 1});
  const fs::path shaders = copyOfShaders();
  std::ofstream(shaders / "lit.frag") << "#version 330 core\nout vec4 c;\n"
                                         "void main() { c = undeclaredThing; }\n";
  expectRenderError([&] { Renderer(context, shaders); },
                    {"lit.frag", "does not compile", "undeclaredThing", "error"});
}

TEST_F(ErrorsTest, MissingAndCorruptTextures) {
  OffscreenContext context({16, 16, 1});
  Renderer renderer(context, OPENSIM_SHADER_DIR);
  expectRenderError([&] { renderer.texture(dir / "absent.png"); }, {"absent.png"});
  std::ofstream(dir / "corrupt.png") << "this is not a PNG at all";
  expectRenderError([&] { renderer.texture(dir / "corrupt.png"); }, {"corrupt.png"});
  std::ofstream(dir / "truncated.jpg", std::ios::binary) << "\xff\xd8\xff\xe0";
  expectRenderError([&] { renderer.texture(dir / "truncated.jpg"); }, {"truncated.jpg"});
}

TEST_F(ErrorsTest, UnwritableOutputFolder) {
  expectRenderError([&] { Mp4Writer(dir / "missing" / "out.mp4", 16, 16); },
                    {"missing", "does not exist"});
  std::ofstream(dir / "plainfile") << "x";
  expectRenderError([&] { Mp4Writer(dir / "plainfile" / "out.mp4", 16, 16); }, {"plainfile"});
  EXPECT_THROW(image::writePngAtomic(dir / "missing" / "out.png", image::Image(4, 4)),
               image::ImageError);
}

TEST_F(ErrorsTest, VideoSizeMustBeEvenAndFramesMustMatch) {
  expectRenderError([&] { Mp4Writer(dir / "odd.mp4", 15, 16); }, {"15x16", "even"});
  Mp4Writer writer(dir / "v.mp4", 16, 16);
  expectRenderError([&] { writer.addFrame(image::Image(8, 8)); }, {"8x8", "expected 16x16"});
}

TEST_F(ErrorsTest, NoFramesLeavesNothingBehind) {
  {
    Mp4Writer writer(dir / "empty.mp4", 16, 16);
    EXPECT_TRUE(fs::exists(writer.partialPath()));
    expectRenderError([&] { writer.finish(); }, {"empty.mp4", "no frames"});
  }
  {
    Mp4Writer abandoned(dir / "abandoned.mp4", 16, 16);
    abandoned.addFrame(image::Image(16, 16));
  }  // destroyed without finish(): as if an exception unwound the render
  EXPECT_TRUE(fs::is_empty(dir)) << "no final file and no partial file";
}

TEST_F(ErrorsTest, DrawCallsRejectBadArguments) {
  OffscreenContext context({16, 16, 1});
  Renderer renderer(context, OPENSIM_SHADER_DIR);
  const std::vector<Vec3f> centres = {{0, 0, 0}, {1, NAN, 0}};
  const Color white(1, 1, 1, 1);
  expectRenderError([&] { renderer.drawSpheres(centres, 1, white); }, {"beginFrame"});
  renderer.beginFrame(Camera{});
  expectRenderError([&] { renderer.drawSpheres(centres, 1, white); },
                    {"drawSpheres", "centre 1", "not finite"});
  const std::vector<Vec3f> good = {{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
  const std::vector<Color> twoColours = {white, white};
  expectRenderError([&] { renderer.drawSprites(good, twoColours, 1, nullptr, Blend::Additive); },
                    {"2 colours for 3 sprites"});
  expectRenderError([&] { renderer.drawLines(good, white); }, {"3 endpoints", "pairs"});
  MeshData mesh;
  mesh.positions = good;
  mesh.indices = {0, 1, 5};
  expectRenderError([&] { renderer.drawMesh(mesh, Material{}); }, {"index 2 = 5"});
  renderer.finishFrame();
}

}  // namespace
}  // namespace opensim::render
