#include "render/context.h"

#include <gtest/gtest.h>

#include "render/renderer.h"

namespace opensim::render {
namespace {

TEST(ContextTest, MakesTheSizeAskedWithOddDimensions) {
  OffscreenContext context({37, 21, 4});
  EXPECT_EQ(context.width(), 37);
  EXPECT_EQ(context.height(), 21);
  EXPECT_EQ(context.samples(), 4);
  EXPECT_NE(context.drawFramebuffer(), context.resolveFramebuffer());
  Renderer renderer(context, OPENSIM_SHADER_DIR);
  renderer.beginFrame(Camera{});
  const image::Image frame = renderer.finishFrame();
  EXPECT_EQ(frame.width, 37);
  EXPECT_EQ(frame.height, 21);
}

TEST(ContextTest, BackgroundGradientRunsFromTopToBottom) {
  OffscreenContext context({16, 64, 1});
  Renderer renderer(context, OPENSIM_SHADER_DIR);
  const Background sky{{0, 0, 1, 1}, {1, 0, 0, 1}};  // blue at the top, red at the bottom
  renderer.beginFrame(Camera{}, sky);
  const image::Image frame = renderer.finishFrame();
  EXPECT_GE(frame.pixel(8, 0)[2], 250);
  EXPECT_LE(frame.pixel(8, 0)[0], 40);
  EXPECT_GE(frame.pixel(8, 63)[0], 250);
  EXPECT_LE(frame.pixel(8, 63)[2], 40);
  // Mixed in linear light: the middle row is about sRGB(0.5) = 188 in both channels.
  EXPECT_NEAR(frame.pixel(8, 32)[0], 188, 8);
  EXPECT_NEAR(frame.pixel(8, 32)[2], 188, 8);
}

TEST(ContextTest, ShadersRunOnTheMinimumCoreVersion) {
  ContextOptions gl33{32, 32, 4, 3, 3};  // the shaders are GLSL 3.30: 3.3 core suffices
  OffscreenContext context(gl33);
  Renderer renderer(context, OPENSIM_SHADER_DIR);
  renderer.beginFrame(Camera{}, {{1, 1, 1, 1}, {1, 1, 1, 1}});
  EXPECT_EQ(renderer.finishFrame().pixel(16, 16)[0], 255);
}

TEST(ContextTest, TwoContextsOneAfterAnother) {
  for (int i = 0; i < 2; ++i) {
    OffscreenContext context({8, 8, 4});
    Renderer renderer(context, OPENSIM_SHADER_DIR);
    renderer.beginFrame(Camera{});
    EXPECT_EQ(renderer.finishFrame().width, 8);
  }
}

TEST(CameraTest, OrbitPutsTheEyeAtTheDistanceAndAngles) {
  const Camera c = Camera::orbit({1, 2, 3}, 10, 90, 0);  // azimuth 90: from +z towards +x
  EXPECT_NEAR(c.eye.x(), 11, 1e-5);
  EXPECT_NEAR(c.eye.y(), 2, 1e-5);
  EXPECT_NEAR(c.eye.z(), 3, 1e-5);
  const Camera top = Camera::orbit({0, 0, 0}, 5, 0, 90);
  EXPECT_NEAR(top.eye.y(), 5, 1e-5);
  EXPECT_TRUE(top.view().allFinite()) << "looking straight down along up still works";
}

TEST(CameraTest, ViewAndProjectionMapTheTargetToTheScreenCentre) {
  Camera c;
  c.eye = {3, 4, 5};
  c.target = {-1, 0, 2};
  const Eigen::Vector4f clip = c.projection(16.f / 9) * c.view() * Eigen::Vector4f(-1, 0, 2, 1);
  EXPECT_NEAR(clip.x() / clip.w(), 0, 1e-5);
  EXPECT_NEAR(clip.y() / clip.w(), 0, 1e-5);
  // A point at the near plane maps to depth -1, one at the far plane to +1.
  Camera front;
  const Eigen::Matrix4f vp = front.projection(1) * front.view();
  const Eigen::Vector4f nearPoint = vp * Eigen::Vector4f(0, 0, 100 - front.nearPlane, 1);
  const Eigen::Vector4f farPoint = vp * Eigen::Vector4f(0, 0, 100 - front.farPlane, 1);
  EXPECT_NEAR(nearPoint.z() / nearPoint.w(), -1, 1e-4);
  EXPECT_NEAR(farPoint.z() / farPoint.w(), 1, 1e-4);
}

}  // namespace
}  // namespace opensim::render
