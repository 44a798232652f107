#include "app/plan_command.h"

#include <cstdio>
#include <sstream>

#include "app/chunks.h"
#include "app/cli_numbers.h"
#include "base/output_file.h"
#include "demos/demo.h"
#include "demos/frame_source.h"
#include "demos/sweep.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

// A word for sh: as it is when it is plain, else in single quotes.
std::string quoted(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+=.,:/@%") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string commandLine(const std::vector<std::string>& words) {
  std::string line;
  for (const auto& w : words) line += (line.empty() ? "" : " ") + quoted(w);
  return line;
}

struct Commands {
  std::vector<std::string> chunks;  // one command line per job: a chunk (of a tile)
  std::vector<std::string> joins;   // one concat per video
  std::string joined;               // the joined video's path, or the tiles' folder
  int tiles = 1;
};

// The chunks of one video and their join: the demo with `settings`, into `out`.
void addVideo(Commands& c, const PlanOptions& o, const DemoInfo& info, const std::string& program,
              const fs::path& out, const std::vector<std::string>& settings) {
  const double seconds = o.seconds > 0 ? o.seconds : info.defaultSeconds;
  std::vector<std::string> render = {program,     "-q",
                                     "render",    info.name,
                                     "--out",     out.string(),
                                     "--width",   std::to_string(o.width),
                                     "--height",  std::to_string(o.height),
                                     "--fps",     std::to_string(o.fps),
                                     "--samples", std::to_string(o.samples)};
  if (o.seconds > 0) render.insert(render.end(), {"--seconds", shortNumber(o.seconds)});
  for (const auto& s : settings) render.insert(render.end(), {"--set", s});
  if (o.checkpointEvery > 0)
    render.insert(render.end(), {"--checkpoint-every", std::to_string(o.checkpointEvery)});
  std::vector<std::string> join = {program, "concat", (out / (info.name + ".mp4")).string()};
  for (const auto& [a, b] : splitFrames(frameCount(seconds, o.fps), o.fps, o.chunks)) {
    auto words = render;
    words.insert(words.end(), {"--frames", std::to_string(a) + ":" + std::to_string(b)});
    c.chunks.push_back(commandLine(words));
    join.push_back((out / chunkFileName(info.name, a, b)).string());
  }
  c.joins.push_back(commandLine(join));
}

// A sweep's tiles each need their own state, so across machines a sweep is split by tile:
// each tile is a video of its own (in OUT/<tile tag>/), cut into chunks like any render.
Commands commandsFor(const PlanOptions& o, const std::string& program, const fs::path& out) {
  const DemoInfo& info = findDemo(o.demo);
  Commands c;
  if (o.sweeps.empty()) {
    addVideo(c, o, info, program, out, o.settings);
    c.joined = (out / (info.name + ".mp4")).string();
    return c;
  }
  const auto tiles = sweepTiles(info, parseSweeps(o.sweeps), o.settings);
  for (const auto& tile : tiles) addVideo(c, o, info, program, out / tile.tag, tile.settings);
  c.tiles = int(tiles.size());
  c.joined = (out / ("<tile>/" + info.name + ".mp4")).string();
  return c;
}

// The joins as script lines (a single one replaces the shell).
std::string joinLines(const Commands& c) {
  if (c.joins.size() == 1) return "exec " + c.joins.front() + "\n";
  std::string lines = "set -e\n";
  for (const auto& j : c.joins) lines += j + "\n";
  return lines;
}

std::string header(const PlanOptions& o, const Commands& c, const std::string& how) {
  std::ostringstream s;
  s << "# opensim plan: " << o.demo;
  if (c.tiles > 1) s << ", a sweep of " << c.tiles << " tiles (a video each),";
  s << " in " << c.chunks.size() << " chunks " << how << ";\n"
    << "# the chunks and the joined " << c.joined << " are written to a folder every worker "
    << "shares.\n";
  return s.str();
}

// A shell `case` running the chunk whose number is in $variable.
std::string chunkCase(const Commands& c, const std::string& variable, const std::string& indent) {
  std::ostringstream s;
  s << indent << "case \"$" << variable << "\" in\n";
  for (size_t k = 0; k < c.chunks.size(); ++k)
    s << indent << "  " << k << ") exec " << c.chunks[k] << " ;;\n";
  s << indent << "esac\n"
    << indent << "echo \"opensim plan: no chunk $" << variable << " (0.." << c.chunks.size() - 1
    << ")\" >&2\n"
    << indent << "exit 2\n";
  return s.str();
}

std::map<std::string, std::string> parallelJobs(const PlanOptions& o, const Commands& c) {
  const int jobs = o.jobs > 0 ? o.jobs : int(c.chunks.size());
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << header(o, c, "with GNU parallel" + (o.hosts.empty() ? "" : " on " + o.hosts)) << "set -e\n"
    << "parallel --will-cite --halt now,fail=1 --jobs " << jobs;
  if (!o.hosts.empty()) s << " --sshlogin " << quoted(o.hosts);
  s << " <<'CHUNKS'\n";
  for (const auto& line : c.chunks) s << line << "\n";
  s << "CHUNKS\n";
  for (const auto& j : c.joins) s << j << "\n";
  return {{"run.sh", s.str()}};
}

std::map<std::string, std::string> slurmJobs(const PlanOptions& o, const Commands& c) {
  const std::string name = "opensim-" + o.demo;
  std::ostringstream array, join, submit;
  array << "#!/bin/sh\n"
        << "#SBATCH --job-name=" << name << "\n"
        << "#SBATCH --array=0-" << c.chunks.size() - 1 << "\n"
        << "#SBATCH --output=" << name << "-%A_%a.out\n"
        << header(o, c, "as a Slurm job array") << chunkCase(c, "SLURM_ARRAY_TASK_ID", "");
  join << "#!/bin/sh\n"
       << "#SBATCH --job-name=" << name << "-join\n"
       << "#SBATCH --output=" << name << "-join-%j.out\n"
       << joinLines(c);
  submit << "#!/bin/sh\n"
         << "# Queues the chunks, then the join once every chunk has succeeded (afterok).\n"
         << "# Prints the join's job id.\n"
         << "set -e\n"
         << "cd \"$(dirname \"$0\")\"\n"
         << "chunks=$(sbatch --parsable chunks.sbatch)\n"
         << "sbatch --parsable --dependency=afterok:\"${chunks%%;*}\" join.sbatch\n";
  return {{"chunks.sbatch", array.str()}, {"join.sbatch", join.str()}, {"submit.sh", submit.str()}};
}

std::string k8sJob(const std::string& name, const PlanOptions& o, const std::string& mount,
                   int completions, const std::string& script) {
  std::ostringstream s;
  s << "apiVersion: batch/v1\n"
    << "kind: Job\n"
    << "metadata:\n"
    << "  name: " << name << "\n"
    << "spec:\n";
  if (completions > 1) {
    s << "  completionMode: Indexed\n"
      << "  completions: " << completions << "\n"
      << "  parallelism: " << completions << "\n";
  }
  s << "  backoffLimit: " << completions << "\n"
    << "  template:\n"
    << "    spec:\n"
    << "      restartPolicy: Never\n"
    << "      containers:\n"
    << "        - name: opensim\n"
    << "          image: " << quoted(o.image) << "\n"
    << "          command: [\"sh\", \"-c\"]\n"
    << "          args:\n"
    << "            - |\n";
  std::istringstream lines(script);
  for (std::string line; std::getline(lines, line);) s << "              " << line << "\n";
  s << "          volumeMounts:\n"
    << "            - name: renders\n"
    << "              mountPath: " << mount << "\n"
    << "      volumes:\n"
    << "        - name: renders\n"
    << "          persistentVolumeClaim:\n"
    << "            claimName: " << quoted(o.claim) << "\n";
  return s.str();
}

std::map<std::string, std::string> k8sJobs(const PlanOptions& o, const Commands& c,
                                           const std::string& mount) {
  const std::string name = "opensim-" + o.demo;
  std::ostringstream submit;
  submit << "#!/bin/sh\n"
         << "# Runs the chunks, then the join once every index has completed.\n"
         << "set -e\n"
         << "cd \"$(dirname \"$0\")\"\n"
         << "kubectl apply -f chunks.yaml\n"
         << "kubectl wait --for=condition=complete --timeout=24h job/" << name << "\n"
         << "kubectl apply -f join.yaml\n";
  return {{"chunks.yaml", header(o, c, "as a Kubernetes Indexed Job") +
                              k8sJob(name, o, mount, int(c.chunks.size()),
                                     chunkCase(c, "JOB_COMPLETION_INDEX", ""))},
          {"join.yaml", k8sJob(name + "-join", o, mount, 1, joinLines(c))},
          {"submit.sh", submit.str()}};
}

}  // namespace

std::map<std::string, std::string> planJobs(const PlanOptions& o) {
  if (o.engine == "k8s") {
    // In the container: the image's opensim, the shared volume at an absolute path.
    const fs::path mount = o.renderOut.is_absolute() ? o.renderOut : "/" / o.renderOut;
    const Commands c = commandsFor(o, o.program.empty() ? "opensim" : o.program, mount);
    return k8sJobs(o, c, mount.string());
  }
  std::error_code ec;
  std::string program = o.program;
  if (program.empty()) program = fs::read_symlink("/proc/self/exe", ec).string();
  if (program.empty()) program = "opensim";
  const Commands c = commandsFor(o, program, fs::absolute(o.renderOut));
  if (o.engine == "parallel") return parallelJobs(o, c);
  if (o.engine == "slurm") return slurmJobs(o, c);
  throw ParamError("--engine " + o.engine + ": expected parallel, slurm or k8s");
}

void addPlanCommand(CLI::App& app, std::function<void(int)> setExit) {
  auto* plan = app.add_subcommand(
      "plan",
      "Print (or write) the jobs that render a demo in chunks on GNU parallel, Slurm "
      "or Kubernetes, and join them");
  static PlanOptions o;
  plan->add_option("demo", o.demo, "Demo name or scene file")->required();
  plan->add_option("--chunks", o.chunks, "Number of chunks")->check(CLI::Range(1, 100000));
  plan->add_option("--engine", o.engine, "parallel, slurm or k8s")
      ->capture_default_str()
      ->check(CLI::IsMember({"parallel", "slurm", "k8s"}));
  plan->add_option("--out", o.out, "Write the job files into this folder instead of printing");
  plan->add_option("--render-out", o.renderOut, "The workers' shared output folder")
      ->capture_default_str();
  plan->add_option("--program", o.program, "The opensim the workers run (default: this one)");
  plan->add_option("--jobs", o.jobs, "parallel: chunks at once per host (default: all)")
      ->check(CLI::Range(1, 10000));
  plan->add_option("--hosts", o.hosts, "parallel: --sshlogin hosts, e.g. 2/node1,2/node2");
  plan->add_option("--image", o.image, "k8s: the container image")->capture_default_str();
  plan->add_option("--claim", o.claim, "k8s: the shared volume's PersistentVolumeClaim")
      ->capture_default_str();
  plan->add_option("--width", o.width, "Frame width")->check(numberIn(16, 8192, true));
  plan->add_option("--height", o.height, "Frame height")->check(numberIn(16, 8192, true));
  plan->add_option("--fps", o.fps, "Frames per second")->check(numberIn(1, 240, true));
  plan->add_option("--samples", o.samples, "MSAA samples")->check(numberIn(1, 16, true));
  plan->add_option("--seconds", o.seconds, "Length (default: the demo's own)")
      ->check(numberIn(0.001, 3600.0));
  plan->add_option("--set", o.settings, "Demo parameter, key=value (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  plan->add_option("--sweep", o.sweeps,
                   "KEY=V1,V2,...: one video per tile, each in chunks (repeatable: every "
                   "combination)")
      ->allow_extra_args(false)
      ->take_all();
  plan->add_option("--checkpoint-every", o.checkpointEvery,
                   "Chunks save checkpoints every N frames")
      ->check(CLI::Range(1, 100'000'000));
  plan->callback([setExit] {
    const auto files = planJobs(o);
    if (o.out.empty()) {
      for (const auto& [name, text] : files) {
        if (files.size() > 1) std::printf("# ==> %s <==\n", name.c_str());
        std::printf("%s", text.c_str());
      }
    } else {
      fs::create_directories(o.out);
      for (const auto& [name, text] : files) {
        base::writeFileAtomic(o.out / name, text);
        if (name.ends_with(".sh") || name.ends_with(".sbatch"))
          fs::permissions(o.out / name, fs::perms::owner_exec | fs::perms::group_exec,
                          fs::perm_options::add);
        std::printf("wrote %s\n", (o.out / name).c_str());
      }
    }
    setExit(0);
  });
}

}  // namespace opensim::demos
