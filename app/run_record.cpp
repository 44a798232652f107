#include "app/run_record.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "base/output_file.h"
#include "demos/frame_source.h"
#include "demos/particle_demo.h"
#include "opensim/version.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// What makes the pictures: the fields key() hashes and parameterText() lists.
std::vector<std::pair<std::string, std::string>> identity(const RunRecord& r) {
  std::vector<std::pair<std::string, std::string>> id = {{"scene", r.scene}};
  if (!r.sceneFile.empty()) id.emplace_back("scene_file", r.sceneFile);
  id.insert(id.end(), r.parameters.begin(), r.parameters.end());
  id.insert(id.end(), {{"width", std::to_string(r.width)},
                       {"height", std::to_string(r.height)},
                       {"fps", std::to_string(r.fps)},
                       {"samples", std::to_string(r.samples)},
                       {"seconds", number(r.seconds)},
                       {"overlays", r.overlays}});
  std::string stills;
  for (const auto& [frame, t] : r.stills)
    stills += (stills.empty() ? "" : ",") + std::to_string(frame);
  id.emplace_back("still_frames", stills);
  return id;
}

}  // namespace

namespace {
std::string overlayNames(const Overlays& o) {
  std::string names;
  const std::pair<bool, const char*> all[] = {{o.velocities, "velocities"},
                                              {o.forces, "forces"},
                                              {o.springs, "springs"},
                                              {o.field, "field"}};
  for (const auto& [on, name] : all) {
    if (on) names += (names.empty() ? "" : ",") + std::string(name);
  }
  return names;
}
}  // namespace

RunRecord describeRun(const DemoInfo& info, const std::vector<std::string>& settings,
                      const RenderOptions& opt) {
  RunRecord r;
  r.scene = info.name;
  r.title = info.title;
  r.section = info.section;
  std::istringstream lines(Params::resolve(info.name, info.params, settings).describe());
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    r.parameters.emplace_back(line.substr(0, eq), line.substr(eq + 1));
    if (line.substr(0, eq) == "integrator") r.integrator = line.substr(eq + 1);
    if (line.substr(0, eq) == "seed") r.seed = std::stoll(line.substr(eq + 1));
  }
  r.settings = settings;
  r.width = opt.width;
  r.height = opt.height;
  r.fps = opt.fps;
  r.samples = opt.samples;
  r.seconds = opt.seconds.value_or(info.defaultSeconds);
  r.frames = frameCount(r.seconds, r.fps);
  r.overlays = overlayNames(opt.overlays.value_or(Overlays::parse(info.defaultOverlays)));
  std::set<int> stills;
  for (double t : opt.stillTimes.value_or(info.stillTimes))
    stills.insert(frameAt(t, r.fps, r.frames));
  if (opt.everyFrame) {
    for (int f = 0; f < r.frames; ++f) stills.insert(f);
  }
  for (int f : stills) r.stills.emplace_back(f, double(f) / r.fps);
  const std::time_t now = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  r.started = when;
  return r;
}

void finishRecord(RunRecord& r, const Demo& demo, const fs::path& folder, double wallSeconds,
                  double encodeSeconds) {
  r.solver = demo.solverLabel();
  r.stateHash = static_cast<const ParticleDemo&>(demo).simulation().stateHash();
  r.wallSeconds = wallSeconds;
  r.encodeSeconds = encodeSeconds;
  r.outputs.clear();
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) r.outputs.push_back({f.filename().string(), fs::file_size(f)});
}

std::string programVersion() {
  return OPENSIM_VERSION;
}
std::string sourceCommit() {
  return OPENSIM_COMMIT;
}

std::string RunRecord::parameterText() const {
  std::string text;
  for (const auto& [k, v] : identity(*this)) text += k + "=" + v + "\n";
  return text;
}

std::string RunRecord::key() const {
  const std::string text = parameterText();
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(sim::fnv1a(text.data(), text.size())));
  return std::string(buf, 8);
}

std::string RunRecord::command() const {
  std::string c = "opensim render " + scene;
  c += " --width " + std::to_string(width) + " --height " + std::to_string(height);
  c += " --fps " + std::to_string(fps) + " --samples " + std::to_string(samples);
  char secs[32];
  std::snprintf(secs, sizeof secs, "%g", seconds);
  c += std::string(" --seconds ") + secs;
  for (const auto& s : settings) c += " --set " + s;
  c += " --show " + (overlays.empty() ? std::string("none") : overlays);
  std::string times;
  for (const auto& [frame, t] : stills) {
    std::snprintf(secs, sizeof secs, "%g", t);
    times += (times.empty() ? "" : ",") + std::string(secs);
  }
  if (!times.empty()) c += " --stills " + times;
  return c;
}

std::string RunRecord::toJson() const {
  json params = json::object();
  for (const auto& [k, v] : parameters) params[k] = v;
  json outs = json::array();
  for (const auto& o : outputs) outs.push_back({{"name", o.name}, {"bytes", o.bytes}});
  json st = json::array();
  for (const auto& [frame, t] : stills) st.push_back({{"frame", frame}, {"seconds", t}});
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(stateHash));
  json j = {
      {"scene", {{"name", scene}, {"file", sceneFile}, {"title", title}, {"section", section}}},
      {"parameters", params},
      {"settings", settings},
      {"program", {{"version", programVersion()}, {"commit", sourceCommit()}}},
      {"solver", {{"integrator", integrator}, {"description", solver}, {"frames", frames}}},
      {"seed", seed ? json(*seed) : json(nullptr)},
      {"video",
       {{"width", width},
        {"height", height},
        {"fps", fps},
        {"samples", samples},
        {"seconds", seconds},
        {"overlays", overlays}}},
      {"started", started},
      {"timings",
       {{"wall_seconds", wallSeconds},
        {"simulate_seconds", simulateSeconds},
        {"draw_seconds", drawSeconds},
        {"encode_seconds", encodeSeconds}}},
      {"state_hash", hash},
      {"key", key()},
      {"command", command()},
      {"stills", st},
      {"outputs", outs},
  };
  return j.dump(2) + "\n";
}

RunRecord RunRecord::fromJson(const std::string& text) {
  try {
    const json j = json::parse(text);
    RunRecord r;
    r.scene = j.at("scene").at("name");
    r.sceneFile = j.at("scene").value("file", "");
    r.title = j.at("scene").value("title", "");
    r.section = j.at("scene").value("section", "");
    for (const auto& [k, v] : j.at("parameters").items()) r.parameters.emplace_back(k, v);
    r.settings = j.at("settings").get<std::vector<std::string>>();
    r.integrator = j.at("solver").at("integrator");
    r.solver = j.at("solver").at("description");
    r.frames = j.at("solver").at("frames");
    if (!j.at("seed").is_null()) r.seed = j.at("seed").get<long long>();
    const auto& v = j.at("video");
    r.width = v.at("width");
    r.height = v.at("height");
    r.fps = v.at("fps");
    r.samples = v.at("samples");
    r.seconds = v.at("seconds");
    r.overlays = v.at("overlays");
    r.started = j.at("started");
    const auto& t = j.at("timings");
    r.wallSeconds = t.at("wall_seconds");
    r.simulateSeconds = t.at("simulate_seconds");
    r.drawSeconds = t.at("draw_seconds");
    r.encodeSeconds = t.at("encode_seconds");
    r.stateHash = std::stoull(j.at("state_hash").get<std::string>(), nullptr, 16);
    for (const auto& s : j.at("stills")) r.stills.emplace_back(s.at("frame"), s.at("seconds"));
    for (const auto& o : j.at("outputs")) r.outputs.push_back({o.at("name"), o.at("bytes")});
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("run record: ") + e.what());
  }
}

RunRecord readRunRecord(const fs::path& folder) {
  std::ifstream in(folder / "run.json");
  if (!in) throw std::runtime_error((folder / "run.json").string() + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return RunRecord::fromJson(text.str());
  } catch (const std::exception& e) {
    throw std::runtime_error((folder / "run.json").string() + ": " + e.what());
  }
}

void writeRunRecord(const fs::path& folder, const RunRecord& record) {
  base::writeFileAtomic(folder / "run.json", record.toJson());
}

RunFolder::RunFolder(fs::path root, std::string name, std::string scene)
    : root_(std::move(root)), name_(std::move(name)), scene_(std::move(scene)) {
  working_ = root_ / ("." + name_ + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(working_);
  fs::create_directories(working_);
}

RunFolder::~RunFolder() {
  if (done_) return;
  std::error_code ec;
  fs::remove_all(working_, ec);
}

void RunFolder::moveTo(const fs::path& target) {
  // RENAME_EXCHANGE swaps a finished older run out in one step: a reader sees the old run or
  // the new one, never neither.
  if (::renameat2(AT_FDCWD, working_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(working_);  // now holds the older run
  } else {
    fs::rename(working_, target);
  }
  done_ = true;
}

void RunFolder::commit() {
  moveTo(final());
  // <root>/<scene> -> the newest run, replaced atomically (a symlink renamed over the old one).
  const fs::path link = root_ / scene_,
                 tmp = root_ / ("." + scene_ + ".link-" + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::exists(link, ec) && !fs::is_symlink(link, ec)) return;  // a folder from an older layout
  fs::remove(tmp, ec);
  fs::create_directory_symlink(name_, tmp, ec);
  if (!ec) fs::rename(tmp, link, ec);
}

void RunFolder::keepInterrupted() {
  const fs::path target = root_ / (name_ + "-interrupted");
  std::error_code ec;
  fs::remove_all(target, ec);
  moveTo(target);
}

}  // namespace opensim::demos
