// Chunked renders as the issue asks: `render fireworks --frames 0:150` + `--frames 150:300` +
// `concat` decodes to the frames of `render fireworks`, the state at every chunk boundary is
// the uninterrupted run's, and a render killed with SIGKILL and --resumed is the same video.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <thread>

#include "app/run_record.h"
#include "demos/demo.h"
#include "sim/simulation.h"
#include "tests/distributed/distributed_support.h"
#include "tests/render/video_decode.h"

namespace fs = std::filesystem;
namespace od = opensim::demos;
using opensim::testing::run;

namespace {

// Small frames: the 300 frames of fireworks in seconds.
const std::string kSize = " --width 96 --height 64 ";

// "fireworks: state hash at frame N: H" in a run's output.
std::string printedHash(const std::string& output, int frame) {
  std::smatch m;
  const std::regex line("state hash at frame " + std::to_string(frame) + ": ([0-9a-f]{16})");
  return std::regex_search(output, m, line) ? m[1].str() : "(not printed)";
}

// The uninterrupted run's state hash at `frame`, stepped here.
std::string hashAt(int frame) {
  auto demo = od::findDemo("fireworks").make({}, od::Assets::locate());
  for (int f = 0; f < frame; ++f) demo->step(1.0 / 30);
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(demo->simulation().stateHash()));
  return buf;
}

class Chunks : public ::testing::Test {
 protected:
  static fs::path root;
  static fs::path single;  // `opensim render fireworks`: the reference video
  static opensim::testing::ProgramRun reference;
  static void SetUpTestSuite() {
    root = opensim::testing::freshFolder("chunks");
    reference = run("-q render fireworks --out " + (root / "single").string() + kSize);
    single = root / "single" / "fireworks" / "fireworks.mp4";
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
  // A failure here fails each test (in SetUpTestSuite it would only skip them).
  void SetUp() override { ASSERT_EQ(reference.exitCode, 0) << reference.output; }
};
opensim::testing::ProgramRun Chunks::reference{-1, ""};
fs::path Chunks::root, Chunks::single;

TEST_F(Chunks, TwoChunksJoinedAreTheSingleRenderFrameForFrame) {
  const fs::path out = root / "two";
  const auto a = run("-q render fireworks --frames 0:150 --out " + out.string() + kSize);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  const auto b = run("-q render fireworks --frames 150:300 --out " + out.string() + kSize);
  ASSERT_EQ(b.exitCode, 0) << b.output;
  const auto c = run("concat " + (out / "joined.mp4").string() + " " +
                     (out / "fireworks-frames-000000-000150.mp4").string() + " " +
                     (out / "fireworks-frames-000150-000300.mp4").string());
  ASSERT_EQ(c.exitCode, 0) << c.output;
  EXPECT_NE(c.output.find("300 frames from 2 videos"), std::string::npos) << c.output;
  opensim::testing::expectSameFrames(out / "joined.mp4", single, 300);

  // The state at each boundary is the uninterrupted run's: frame 150 where the first chunk
  // ends and the second starts (it replayed: no checkpoint here) and frame 300 where it ends,
  // against a run stepped here, which is the single render's (its run.json records the
  // state it drew last, frame 299's).
  EXPECT_EQ(printedHash(a.output, 150), hashAt(150));
  EXPECT_EQ(printedHash(b.output, 150), hashAt(150));
  EXPECT_EQ(printedHash(b.output, 300), hashAt(300));
  const auto record = od::readRunRecord(fs::canonical(single.parent_path()));
  char last[20];
  std::snprintf(last, sizeof last, "%016llx", static_cast<unsigned long long>(record.stateHash));
  EXPECT_EQ(last, hashAt(299));
}

// A chunk is a piece of the same run at every quality: draft's samples, sprites and encoder
// preset too (chunks used to render draft at final's settings).
TEST(ChunkQuality, DraftChunksJoinedAreTheDraftRender) {
  const fs::path root = opensim::testing::freshFolder("chunk_draft");
  const std::string draft = " --quality draft --seconds 2" + kSize + "--out " + root.string();
  ASSERT_EQ(run("-q render fireworks" + draft).exitCode, 0);
  for (const char* range : {"0:30", "30:60"}) {
    const auto r = run("-q render fireworks --frames " + std::string(range) + draft);
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  const auto c = run("concat " + (root / "joined.mp4").string() + " " +
                     (root / "fireworks-frames-000000-000030.mp4").string() + " " +
                     (root / "fireworks-frames-000030-000060.mp4").string());
  ASSERT_EQ(c.exitCode, 0) << c.output;
  opensim::testing::expectSameFrames(root / "joined.mp4", root / "fireworks" / "fireworks.mp4", 60);
}

TEST_F(Chunks, ASecondChunkStartsFromTheFirstsCheckpointWithoutReplaying) {
  const fs::path out = root / "checkpointed";
  const auto a =
      run("-q render fireworks --frames 0:150 --checkpoint-every 30 --out " + out.string() + kSize);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  EXPECT_TRUE(fs::is_regular_file(out / "fireworks.checkpoints" / "frame-000150.ckpt"));
  const auto b = run("render fireworks --frames 150:300 --out " + out.string() + kSize);
  ASSERT_EQ(b.exitCode, 0) << b.output;
  EXPECT_NE(b.output.find("starting from the checkpoint at frame 150 (no replay)"),
            std::string::npos)
      << b.output;
  EXPECT_EQ(printedHash(b.output, 150), hashAt(150));
  const auto c = run("concat " + (out / "joined.mp4").string() + " " +
                     (out / "fireworks-frames-000000-000150.mp4").string() + " " +
                     (out / "fireworks-frames-000150-000300.mp4").string());
  ASSERT_EQ(c.exitCode, 0) << c.output;
  opensim::testing::expectSameFrames(out / "joined.mp4", single, 300);
}

TEST_F(Chunks, ARenderKilledWithSigkillResumesToTheSameVideo) {
  const fs::path out = root / "killed";
  const fs::path third = out / "fireworks.checkpoints" / "frame-000090.ckpt";
  const std::string command = std::string(OPENSIM_PROGRAM) +
                              " -q render fireworks --frames 0:300 --checkpoint-every 30 --out " +
                              out.string() + kSize;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command + " >/dev/null 2>&1").c_str(), nullptr);
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(third) && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) FAIL() << "the render ended before frame 90";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the render finished before it could be killed";
  ASSERT_FALSE(fs::exists(out / "fireworks-frames-000000-000300.mp4"));

  const auto resumed =
      run("render fireworks --frames 0:300 --checkpoint-every 30 --resume "
          "--out " +
          out.string() + kSize);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(resumed.output, m, std::regex("--resume: (\\d+) of 10 pieces")))
      << resumed.output;
  EXPECT_GE(std::stoi(m[1].str()), 3) << resumed.output;
  EXPECT_LT(std::stoi(m[1].str()), 10) << resumed.output;
  opensim::testing::expectSameFrames(out / "fireworks-frames-000000-000300.mp4", single, 300);
  EXPECT_EQ(printedHash(resumed.output, 300), hashAt(300));
}

TEST(ChunkErrors, BadRangesAndMismatchedVideosExitTwoNamingTheProblem) {
  const fs::path out = opensim::testing::freshFolder("chunk_errors");
  auto r = run("render fireworks --frames 0:145 --out " + out.string() + kSize);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("GOP boundary (a multiple of 30 frames"), std::string::npos) << r.output;
  r = run("render fireworks --frames 200:100 --out " + out.string() + kSize);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("expected 0 <= A < B <= 300"), std::string::npos) << r.output;
  r = run("render rope --sweep integrator=euler,rk4 --frames 0:30 --out " + out.string() + kSize);
  EXPECT_EQ(r.exitCode, 2);  // it used to render rope unswept and exit 0
  EXPECT_NE(r.output.find("a --sweep is rendered in one go"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "rope-frames-000000-000030.mp4"));
  r = run("render fireworks --frames 0:30 --checkpoint-every 45 --out " + out.string() + kSize);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("multiple of the GOP"), std::string::npos) << r.output;

  ASSERT_EQ(run("-q render fireworks --frames 0:30 --out " + out.string() + kSize).exitCode, 0);
  ASSERT_EQ(
      run("-q render fireworks --frames 30:60 --out " + out.string() + " --width 64 --height 64")
          .exitCode,
      0);
  r = run("concat " + (out / "x.mp4").string() + " " +
          (out / "fireworks-frames-000000-000030.mp4").string() + " " +
          (out / "fireworks-frames-000030-000060.mp4").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(
      r.output.find("fireworks-frames-000030-000060.mp4: is h264 64x64, the first is h264 96x64"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "x.mp4"));
}

}  // namespace
