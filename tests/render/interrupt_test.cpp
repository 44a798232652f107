// SIGINT / SIGTERM during a render leave a playable MP4 of the frames so far, or nothing.
#include "render/interrupt.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/render/video_decode.h"

namespace opensim::render {
namespace {

namespace fs = std::filesystem;

struct ProbeResult {
  int exitCode = -1;
  bool timedOut = false;  // the probe did not end within a minute and was killed
  std::string output;
};

// Starts the probe, waits for its "ready" line, sends `signal` (and again on "stalled"),
// collects the rest.
ProbeResult interruptProbe(const fs::path& out, int readyAfter, const char* mode, int signal) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipeFds[1], STDOUT_FILENO);
    close(pipeFds[0]);
    close(pipeFds[1]);
    const std::string ready = std::to_string(readyAfter);
    execl(OPENSIM_INTERRUPT_PROBE, OPENSIM_INTERRUPT_PROBE, out.c_str(), ready.c_str(), mode,
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipeFds[1]);
  ProbeResult result;
  std::string pending;
  bool signalled = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    pollfd fd{pipeFds[0], POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || poll(&fd, 1, static_cast<int>(left.count())) <= 0) {
      kill(pid, SIGKILL);  // a hung probe must fail the test, not hang it
      result.timedOut = true;
      break;
    }
    char buffer[256];
    const ssize_t n = read(pipeFds[0], buffer, sizeof buffer);
    if (n <= 0) break;  // the probe closed its output: it ended
    pending.append(buffer, static_cast<size_t>(n));
    for (size_t end; (end = pending.find('\n')) != std::string::npos;) {
      const std::string line = pending.substr(0, end);
      pending.erase(0, end + 1);
      result.output += line + "\n";
      if (!signalled && line == "ready") {
        kill(pid, signal);
        signalled = true;
      }
      if (line == "stalled") kill(pid, signal);
    }
  }
  close(pipeFds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  return result;
}

int reportedFrames(const std::string& output) {
  const auto at = output.find("frames ");
  return at == std::string::npos ? -1 : std::stoi(output.substr(at + 7));
}

class InterruptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("opensim_render_interrupt_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(InterruptTest, SigintLeavesAPlayableFileOfTheFramesSoFar) {
  const fs::path out = dir / "cut.mp4";
  const ProbeResult r = interruptProbe(out, 5, "go", SIGINT);
  ASSERT_FALSE(r.timedOut) << r.output;
  EXPECT_EQ(r.exitCode, 128 + SIGINT) << r.output;
  const int frames = reportedFrames(r.output);
  EXPECT_GE(frames, 5) << r.output;
  ASSERT_TRUE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir))  // the writer's temporary is gone
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  const testing::DecodedVideo video = testing::decodeVideo(out);
  EXPECT_EQ(static_cast<int>(video.frames.size()), frames);
  EXPECT_EQ(video.width, 64);
}

TEST_F(InterruptTest, SigtermBehavesLikeSigint) {
  const fs::path out = dir / "term.mp4";
  const ProbeResult r = interruptProbe(out, 3, "go", SIGTERM);
  ASSERT_FALSE(r.timedOut) << r.output;
  EXPECT_EQ(r.exitCode, 128 + SIGTERM) << r.output;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_EQ(static_cast<int>(testing::decodeVideo(out).frames.size()), reportedFrames(r.output));
}

TEST_F(InterruptTest, InterruptBeforeAnyFrameLeavesNothing) {
  const fs::path out = dir / "none.mp4";
  const ProbeResult r = interruptProbe(out, 0, "wait", SIGINT);
  ASSERT_FALSE(r.timedOut) << r.output;
  EXPECT_EQ(r.exitCode, 128 + SIGINT) << r.output;
  EXPECT_EQ(reportedFrames(r.output), 0);
  EXPECT_TRUE(fs::is_empty(dir)) << "neither the MP4 nor its partial file";
}

TEST_F(InterruptTest, SecondSignalEndsAStuckRenderWithoutAFinalFile) {
  const fs::path out = dir / "stuck.mp4";
  const ProbeResult r = interruptProbe(out, 2, "stall", SIGINT);
  ASSERT_FALSE(r.timedOut) << "the second signal did not end it; output: " << r.output;
  EXPECT_EQ(r.exitCode, -SIGINT) << "killed by the second SIGINT; output: " << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing half-written under the final name";
}

TEST(InterruptFlagTest, RaisedSignalSetsTheFlag) {
  installInterruptHandlers();
  clearInterrupt();
  EXPECT_FALSE(interrupted());
  std::raise(SIGINT);  // handled: sets the flag instead of ending the test program
  EXPECT_TRUE(interrupted());
  EXPECT_EQ(interruptSignal(), SIGINT);
  clearInterrupt();
  EXPECT_FALSE(interrupted());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace opensim::render
