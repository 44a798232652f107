// The record of one `opensim render` run: what was simulated with which parameters, by which
// program, how long it took, the final state's hash and the files written. Written as run.json
// beside the video; the same parameters go into the PNGs (tEXt) and the MP4 (comment), and the
// catalogue (app/catalogue.h) stores it. Also the run's folder, which never collides.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/render_job.h"

namespace opensim::demos {

struct OutputFile {
  std::string name;  // relative to the run's folder
  std::uintmax_t bytes = 0;
};

struct RunRecord {
  std::string scene;      // demo name, e.g. "rope"
  std::string sceneFile;  // the scene file, when the scene came from one
  std::string title, section;
  std::vector<std::pair<std::string, std::string>> parameters;  // every one, resolved
  std::vector<std::string> settings;                            // the --set values given
  int width = 0, height = 0, fps = 0, samples = 0, frames = 0;
  double seconds = 0;
  std::string overlays;            // e.g. "velocities,springs"
  std::string integrator, solver;  // the integrator parameter; the overlay's solver line
  std::optional<long long> seed;
  std::string started;  // UTC, ISO 8601
  double wallSeconds = 0, simulateSeconds = 0, drawSeconds = 0, encodeSeconds = 0;
  std::uint64_t stateHash = 0;  // sim::Simulation::stateHash of the last frame
  std::vector<OutputFile> outputs;
  std::vector<std::pair<int, double>> stills;  // frame, time (s)

  // 8 hex digits identifying the resolved parameters and render settings: runs that differ
  // in anything that changes the pictures get different folders.
  std::string key() const;
  std::string folderName() const { return scene + "-" + key(); }
  // The command that makes this run again.
  std::string command() const;
  // "key=value" lines: the parameters and render settings, for PNG tEXt and the MP4 comment.
  std::string parameterText() const;
  std::string toJson() const;
  static RunRecord fromJson(const std::string& json);  // throws std::runtime_error
};

// The record of a run about to start: the demo's resolved parameters and the render options
// (frames, stills, overlays as the render job uses them).
RunRecord describeRun(const DemoInfo& info, const std::vector<std::string>& settings,
                      const RenderOptions& options);
// After the last frame: the state hash, timings and the files in `folder` with their sizes.
void finishRecord(RunRecord& record, const Demo& demo, const std::filesystem::path& folder,
                  double wallSeconds, double encodeSeconds);

// The program's version and the source commit it was built from.
std::string programVersion();
std::string sourceCommit();

// Reads <folder>/run.json; throws std::runtime_error naming the file.
RunRecord readRunRecord(const std::filesystem::path& folder);
// Writes <folder>/run.json atomically.
void writeRunRecord(const std::filesystem::path& folder, const RunRecord& record);

// A run's output folder: filled under a hidden working name, moved to <root>/<name> by
// commit() only when complete (an older run with the same name is replaced in one step),
// removed if never committed. <root>/<scene> becomes a link to the newest run of the scene.
class RunFolder {
 public:
  RunFolder(std::filesystem::path root, std::string name, std::string scene);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& working() const { return working_; }
  std::filesystem::path final() const { return root_ / name_; }
  void commit();
  // An interrupted run keeps what it wrote in <root>/<name>-interrupted.
  void keepInterrupted();

 private:
  void moveTo(const std::filesystem::path& target);
  std::filesystem::path root_, working_;
  std::string name_, scene_;
  bool done_ = false;
};

}  // namespace opensim::demos
