// Write an MP4, decode it back, check what a player would see.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/mp4_writer.h"
#include "render/renderer.h"
#include "tests/render/test_scenes.h"
#include "tests/render/video_decode.h"

namespace opensim::render {
namespace {

namespace fs = std::filesystem;

class Mp4Test : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("opensim_render_mp4_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  // Renders `frames` frames of the showcase at time i / fps into `file`; returns them.
  std::vector<image::Image> render(const fs::path& file, int frames, VideoOptions options,
                                   std::string* encoder = nullptr) {
    OffscreenContext context({kWidth, kHeight, 4});
    Renderer renderer(context, OPENSIM_SHADER_DIR);
    testing::ShowcaseScene scene(renderer);
    Mp4Writer writer(file, kWidth, kHeight, options);
    std::vector<image::Image> rendered;
    int reused = 0;
    for (int i = 0; i < frames; ++i) {
      scene.draw(frameTime(i, options.fps));
      // The program's loop: fill a buffer the encoder is done with (its old pixels must
      // never leak into the video: the decode-back comparison would catch them).
      image::Image frame = writer.recycledFrame();
      reused += frame.empty() ? 0 : 1;
      renderer.finishFrame(frame);
      rendered.push_back(frame);
      writer.addFrame(std::move(frame));
    }
    if (frames > 10) {
      EXPECT_GT(reused, 0) << "encoded frames come back for reuse";
    }
    EXPECT_TRUE(fs::exists(writer.partialPath()));
    EXPECT_FALSE(fs::exists(file)) << "nothing under the final name before finish()";
    writer.finish();
    EXPECT_EQ(writer.framesWritten(), frames);
    if (encoder) *encoder = writer.encoderName();
    EXPECT_FALSE(fs::exists(writer.partialPath()));
    return rendered;
  }

  // yuv420p halves chroma resolution: on this scene's thin coloured lines even a lossless
  // encode stays under 39 dB at 320x180; at 640x360 the edges are a smaller share.
  static constexpr int kWidth = 640, kHeight = 360;
  fs::path dir;
};

TEST_F(Mp4Test, DecodesWithTheFramesSizeRateAndPictureWritten) {
  VideoOptions options;
  options.fps = 24;
  const int frames = 30;
  std::string encoder;
  const auto rendered = render(dir / "showcase.mp4", frames, options, &encoder);
  EXPECT_EQ(encoder, "libx264");

  const testing::DecodedVideo video = testing::decodeVideo(dir / "showcase.mp4");
  EXPECT_EQ(video.codecName, "h264");
  EXPECT_EQ(video.pixelFormat, "yuv420p");
  EXPECT_EQ(video.width, kWidth);
  EXPECT_EQ(video.height, kHeight);
  EXPECT_DOUBLE_EQ(video.frameRate, 24.0);
  ASSERT_EQ(video.frames.size(), static_cast<size_t>(frames));
  // 30 frames at 24 fps last 1.25 s; the container's clock allows a millisecond of rounding.
  EXPECT_NEAR(video.durationSeconds, 1.25, 0.002);
  // CRF 20 with 4:2:0 chroma: well over 35 dB on this scene; check first, middle, last.
  for (int i : {0, frames / 2, frames - 1}) {
    const double db = testing::psnr(video.frames[i], rendered[i]);
    EXPECT_GT(db, 35.0) << "frame " << i;
  }
  // The decoded frames are in order: frame 10 looks more like rendered 10 than rendered 25.
  EXPECT_GT(testing::psnr(video.frames[10], rendered[10]),
            testing::psnr(video.frames[10], rendered[25]) + 3);
}

TEST_F(Mp4Test, MoovAtomComesBeforeTheMediaData) {
  render(dir / "fast.mp4", 5, VideoOptions{});
  const auto boxes = testing::topLevelBoxes(dir / "fast.mp4");
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin()) << "faststart: moov first";
}

TEST_F(Mp4Test, FallsBackToAnotherEncoderWithAWarning) {
  VideoOptions options;
  options.encoder = "no-such-encoder";
  ::testing::internal::CaptureStderr();
  std::string encoder;
  const auto rendered = render(dir / "fallback.mp4", 6, options, &encoder);
  const std::string warnings = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(warnings.find("no-such-encoder"), std::string::npos) << warnings;
  EXPECT_NE(encoder, "no-such-encoder");
  const testing::DecodedVideo video = testing::decodeVideo(dir / "fallback.mp4");
  ASSERT_EQ(video.frames.size(), 6u);
  EXPECT_GT(testing::psnr(video.frames[3], rendered[3]), 30.0);
}

TEST_F(Mp4Test, FrameTimeComesFromTheFrameNumber) {
  EXPECT_DOUBLE_EQ(frameTime(0, 30), 0.0);
  EXPECT_DOUBLE_EQ(frameTime(45, 30), 1.5);
  EXPECT_DOUBLE_EQ(frameTime(7, 24), 7.0 / 24);
}

}  // namespace
}  // namespace opensim::render
