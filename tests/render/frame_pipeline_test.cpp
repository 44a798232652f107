// The overlapped frame path gives exactly what the serial one gives: the same stills, and a
// video that decodes to the same frames, in order; a worker's error reaches the caller.
#include "render/frame_pipeline.h"

#include <gtest/gtest.h>

#include "image/png_text.h"
#include "tests/render/test_scenes.h"
#include "tests/render/video_decode.h"

namespace opensim::render {
namespace {

namespace fs = std::filesystem;
constexpr int kWidth = 320, kHeight = 180, kFrames = 9;

class FramePipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("opensim_frame_pipeline_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path still(int i) const { return dir / ("still_" + std::to_string(i) + ".png"); }

  // The serial path: each frame drawn, read back, encoded in turn.
  std::vector<image::Image> serial(const fs::path& video) {
    std::vector<image::Image> frames;
    Mp4Writer writer(video, kWidth, kHeight, {});
    for (int i = 0; i < kFrames; ++i) {
      scene.draw(frameTime(i, 30));
      frames.push_back(renderer.finishFrame());
      writer.addFrame(frames.back());
    }
    writer.finish();
    return frames;
  }

  fs::path dir;
  OffscreenContext context{{kWidth, kHeight, 4}};
  Renderer renderer{context, OPENSIM_SHADER_DIR};
  testing::ShowcaseScene scene{renderer};
};

TEST_F(FramePipelineTest, StillsAndVideoEqualTheSerialPath) {
  const std::vector<image::Image> expected = serial(dir / "serial.mp4");
  {
    Mp4Writer writer(dir / "pipelined.mp4", kWidth, kHeight, {});
    FramePipeline pipeline(renderer, &writer, {{"Comment", "test"}});
    for (int i = 0; i < kFrames; ++i) {
      scene.draw(frameTime(i, 30));
      pipeline.submit(i % 2 ? fs::path() : still(i));  // stills of the even frames
    }
    pipeline.finish();
    writer.finish();
    EXPECT_EQ(writer.framesWritten(), kFrames);
    EXPECT_EQ(pipeline.takeWritten().size(), size_t(kFrames + 1) / 2);
  }
  for (int i = 0; i < kFrames; i += 2)
    EXPECT_EQ(image::loadImage(still(i)).rgba, expected[size_t(i)].rgba) << "still " << i;
  const auto a = testing::decodeVideo(dir / "serial.mp4");
  const auto b = testing::decodeVideo(dir / "pipelined.mp4");
  ASSERT_EQ(b.frames.size(), size_t(kFrames));
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i)
    EXPECT_EQ(a.frames[i].rgba, b.frames[i].rgba) << "decoded frame " << i;
}

TEST_F(FramePipelineTest, AStillThatCannotBeWrittenIsReportedAndNamed) {
  FramePipeline pipeline(renderer, nullptr, {});
  const fs::path bad = dir / "no_such_folder" / "still.png";
  try {
    for (int i = 0; i < kFrames; ++i) {
      scene.draw(frameTime(i, 30));
      pipeline.submit(i == 1 ? bad : fs::path());
    }
    pipeline.finish();
    FAIL() << "no error for an unwritable still";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

TEST_F(FramePipelineTest, UnwindingWritesTheStillsOfFramesAlreadyDrawn) {
  {
    FramePipeline pipeline(renderer, nullptr, {});
    for (int i = 0; i < 3; ++i) {
      scene.draw(frameTime(i, 30));
      pipeline.submit(still(i));
    }
  }  // no finish(): as when an interrupt unwinds the frame loop
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(still(i))) << still(i);
}

}  // namespace
}  // namespace opensim::render
