// `opensim plan DEMO --chunks N --engine parallel|slurm|k8s`: the job description that
// renders a demo in N chunks (`opensim render --frames A:B`, demos/chunks.h) on an existing
// engine and joins them with one `opensim concat`:
//   parallel  a shell script running GNU parallel over the chunk commands (--sshlogin for
//             several hosts), then the join;
//   slurm     a job array (chunks.sbatch, one task per chunk by $SLURM_ARRAY_TASK_ID), the
//             join (join.sbatch) and submit.sh, which queues the join afterok the array;
//   k8s       an Indexed Job (chunks.yaml, the chunk by $JOB_COMPLETION_INDEX), the join Job
//             (join.yaml) and submit.sh, which applies the join when the chunks complete.
// With --sweep, each tile is a video of its own in RENDER_OUT/<tile tag>/, in N chunks.
// Printed, or written into --out DIR. The chunk videos and the joined DEMO.mp4 go to
// --render-out, a folder every worker shares.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace opensim::demos {

struct PlanOptions {
  std::string demo, engine = "parallel";
  int chunks = 2;
  std::filesystem::path out;                    // empty: print
  std::filesystem::path renderOut = "renders";  // the workers' --out (shared)
  std::string program;                          // default: this executable (k8s: opensim)
  int jobs = 0;                                 // parallel: at once per host (0: chunks)
  std::string hosts;                            // parallel: --sshlogin list
  std::string image = "opensim:latest";         // k8s
  std::string claim = "opensim-renders";        // k8s: the shared volume's claim
  int width = 1280, height = 720, fps = 30, samples = 4, checkpointEvery = 0;
  double seconds = 0;  // 0: the demo's own
  std::vector<std::string> settings;
  std::vector<std::string> sweeps;  // --sweep KEY=V1,V2: a video per tile (demos/sweep.h)
};

// File name -> contents (one file for parallel, three for slurm and k8s). Throws ParamError
// for an unknown demo or engine, or more chunks than the run has GOPs.
std::map<std::string, std::string> planJobs(const PlanOptions& options);

void addPlanCommand(CLI::App& app, std::function<void(int)> setExit);

}  // namespace opensim::demos
