// `opensim plan` run for real: the GNU parallel script over two local workers, the Slurm job
// array and its afterok join on a one-node cluster started here, and the Kubernetes Indexed
// Job parsed (python3-yaml) and checked for its index variable. Each joined video decodes
// to the frames of a render in one go.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "tests/distributed/distributed_support.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace {

// Two seconds at 10 fps: 20 frames, two GOPs of 10: two chunks.
const std::string kRun = " --width 64 --height 48 --fps 10 --seconds 2 ";

struct Shell {
  int exitCode;
  std::string output;
};

Shell shell(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

fs::path singleRender(const fs::path& root) {
  const auto r = run("-q render fireworks --out " + (root / "single").string() + kRun);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return root / "single" / "fireworks" / "fireworks.mp4";
}

TEST(Plan, GnuParallelOverTwoLocalWorkersJoinsToTheSingleRender) {
  const fs::path root = opensim::testing::freshFolder("plan_parallel");
  const auto plan =
      run("plan fireworks --chunks 2 --engine parallel --jobs 2 --out " + (root / "jobs").string() +
          " --render-out " + (root / "renders").string() + kRun);
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  std::ifstream script(root / "jobs" / "run.sh");
  const std::string text{std::istreambuf_iterator<char>(script), {}};
  EXPECT_NE(text.find("--frames 0:10"), std::string::npos) << text;
  EXPECT_NE(text.find("--frames 10:20"), std::string::npos) << text;
  const Shell ran = shell("sh " + (root / "jobs" / "run.sh").string());
  ASSERT_EQ(ran.exitCode, 0) << ran.output;
  opensim::testing::expectSameFrames(root / "renders" / "fireworks.mp4", singleRender(root), 20);
}

// A sweep across machines: a video per tile, each in chunks, each the render of that tile's
// settings made in one go.
TEST(Plan, ASweepIsSplitIntoAVideoPerTileEachInChunks) {
  const fs::path root = opensim::testing::freshFolder("plan_sweep");
  const auto plan =
      run("plan rope --sweep integrator=euler,rk4 --chunks 2 --engine parallel --out " +
          (root / "jobs").string() + " --render-out " + (root / "renders").string() + kRun);
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  const Shell ran = shell("sh " + (root / "jobs" / "run.sh").string());
  ASSERT_EQ(ran.exitCode, 0) << ran.output;
  for (const std::string method : {"euler", "rk4"}) {
    const fs::path single = root / ("single-" + method);
    const auto r =
        run("-q render rope --set integrator=" + method + " --out " + single.string() + kRun);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    opensim::testing::expectSameFrames(root / "renders" / ("integrator-" + method) / "rope.mp4",
                                       single / "rope" / "rope.mp4", 20);
  }
  // A bad sweep is the render command's error, before any file is written.
  const auto bad = run("plan rope --sweep integrator --out " + (root / "bad").string() + kRun);
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_FALSE(fs::exists(root / "bad"));
}

TEST(Plan, TheParallelScriptNamesSeveralHostsWithSshlogin) {
  const auto plan =
      run("plan fireworks --chunks 2 --engine parallel --hosts 2/node1,2/node2" + kRun);
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  EXPECT_NE(plan.output.find("--sshlogin 2/node1,2/node2"), std::string::npos) << plan.output;
}

TEST(Plan, MoreChunksThanGopsIsAnErrorNamingTheLimit) {
  const auto plan = run("plan fireworks --chunks 3 --engine slurm" + kRun);
  EXPECT_EQ(plan.exitCode, 2);
  EXPECT_NE(plan.output.find("the run has 2 GOPs of 10 frames; expected 1..2 chunks"),
            std::string::npos)
      << plan.output;
}

TEST(Plan, KubernetesIndexedJobParsesAndRunsAChunkPerIndex) {
  const fs::path root = opensim::testing::freshFolder("plan_k8s");
  const auto plan = run("plan fireworks --chunks 4 --engine k8s --out " + root.string() +
                        " --width 64 --height 48 --fps 10 --seconds 4");
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  // Parsed by a YAML parser; the structure an Indexed Job needs, and the case statement's
  // chunk for each index.
  const std::string check = R"PY(
import sys, yaml
job = yaml.safe_load(open(sys.argv[1]))
join = yaml.safe_load(open(sys.argv[2]))
assert job["apiVersion"] == "batch/v1" and job["kind"] == "Job", job
spec = job["spec"]
assert spec["completionMode"] == "Indexed" and spec["completions"] == 4, spec
pod = spec["template"]["spec"]
assert pod["restartPolicy"] == "Never"
script = pod["containers"][0]["args"][0]
assert '"$JOB_COMPLETION_INDEX"' in script, script
for k, frames in enumerate(["0:10", "10:20", "20:30", "30:40"]):
    assert "%d) exec opensim -q render fireworks" % k in script and "--frames " + frames in script, script
claim = pod["volumes"][0]["persistentVolumeClaim"]["claimName"]
assert pod["containers"][0]["volumeMounts"][0]["name"] == pod["volumes"][0]["name"]
assert "opensim concat /renders/fireworks.mp4" in join["spec"]["template"]["spec"]["containers"][0]["args"][0]
print("k8s ok", claim)
)PY";
  std::ofstream(root / "check.py") << check;
  const Shell parsed = shell("python3 " + (root / "check.py").string() + " " +
                             (root / "chunks.yaml").string() + " " + (root / "join.yaml").string());
  EXPECT_EQ(parsed.exitCode, 0) << parsed.output;
  EXPECT_NE(parsed.output.find("k8s ok opensim-renders"), std::string::npos) << parsed.output;
}

// A one-node cluster in a temporary folder, stopped (by PID) however the test ends.
class SlurmCluster : public ::testing::Test {
 protected:
  fs::path folder = opensim::testing::freshFolder("plan_slurm");
  std::string conf, why;
  void SetUp() override {
    const Shell started = shell(std::string(OPENSIM_DISTRIBUTED_DIR "/one_node_slurm.sh start ") +
                                (folder / "cluster").string());
    if (started.exitCode == 0) {
      conf = started.output.substr(0, started.output.find('\n'));
    } else {
      why = started.output;
    }
  }
  void TearDown() override {
    shell(std::string(OPENSIM_DISTRIBUTED_DIR "/one_node_slurm.sh stop ") +
          (folder / "cluster").string());
  }
};

TEST_F(SlurmCluster, JobArrayAndAfterokJoinGiveTheSingleRender) {
  if (!why.empty()) GTEST_SKIP() << "Slurm daemons cannot run here: " << why;
  const auto plan =
      run("plan fireworks --chunks 2 --engine slurm --out " + (folder / "jobs").string() +
          " --render-out " + (folder / "renders").string() + kRun);
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  const std::string env = "SLURM_CONF=" + conf + " ";
  const Shell submitted = shell(env + "sh " + (folder / "jobs" / "submit.sh").string());
  ASSERT_EQ(submitted.exitCode, 0) << submitted.output;
  std::smatch id;
  ASSERT_TRUE(std::regex_search(submitted.output, id, std::regex("(\\d+)\\s*$")))
      << submitted.output;
  // The join runs only after both array tasks succeeded (afterok); wait for it to end.
  std::string state;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  while (std::chrono::steady_clock::now() < deadline) {
    const Shell job = shell(env + "scontrol show job " + id[1].str());
    std::smatch m;
    if (std::regex_search(job.output, m, std::regex("JobState=(\\w+)"))) state = m[1].str();
    if (state == "COMPLETED" || state == "FAILED" || state == "CANCELLED" || state == "TIMEOUT")
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  ASSERT_EQ(state, "COMPLETED") << shell("cat " + (folder / "jobs").string() + "/*.out").output;
  opensim::testing::expectSameFrames(folder / "renders" / "fireworks.mp4", singleRender(folder),
                                     20);
}

}  // namespace
