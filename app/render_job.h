// Renders demos to an MP4 each, PNG stills and an index page: the `opensim render` command.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "demos/demo.h"
#include "render/context.h"
#include "render/mp4_writer.h"
#include "render/quality.h"
#include "render/renderer.h"

namespace opensim::demos {

struct RenderOptions {
  std::filesystem::path out = "renders";
  int width = 1280, height = 720, fps = 30, samples = 4;
  std::optional<double> seconds;      // default: the demo's own
  std::vector<std::string> settings;  // --set key=value
  // Per demo, appended to its --set values: the solver --tolerance chose.
  std::map<std::string, std::vector<std::string>> demoSettings;
  std::optional<Overlays> overlays;               // default: the demo's own
  std::optional<std::vector<double>> stillTimes;  // default: the demo's own
  bool everyFrame = false;                        // a PNG for every frame
  bool video = true;
  std::string exportFormat;                          // --export: "", csv or ply (app/export.h)
  std::string plots;                                 // --plot: e.g. "energy" (app/plots.h)
  std::vector<std::string> sweeps;                   // --sweep KEY=V1,V2 (demos/sweep.h)
  std::filesystem::path shaders;                     // default: located like the assets
  render::GlBackend gl = render::GlBackend::Auto;    // --gl
  render::Quality quality = render::Quality::Final;  // --quality (render/quality.h)
};

struct DemoResult {
  std::string name;
  int frames = 0;
  double wallSeconds = 0;
  std::filesystem::path video;
  std::vector<std::filesystem::path> stills;
  std::string error;             // empty on success
  std::string previous;          // not rendered in this run (why): files of an earlier render
  std::filesystem::path folder;  // the run's folder, with run.json
};

// The --set assignments that apply to `demo`: those whose key it declares. Throws ParamError
// for a key no demo in `demos` declares, or a value out of its range, before anything runs.
std::vector<std::string> settingsFor(const DemoInfo& demo,
                                     const std::vector<std::string>& settings);
void checkSettings(const std::vector<const DemoInfo*>& demos,
                   const std::vector<std::string>& settings);
// settingsFor, then the solver --tolerance chose for the demo (options.demoSettings).
std::vector<std::string> settingsOf(const DemoInfo& info, const RenderOptions& options);
// What every render command opens first: SIGINT/SIGTERM handlers, a GL context of `size`
// (its samples replaced by the quality's unless final), the renderer with its shaders (the
// project's when `shaders` is empty) and the quality's sprites, and every texture of the
// assets loaded, so a bad or oversized one fails (ParamError) before any file is written (a
// demo may draw one only late in its timeline).
class GlSession {
 public:
  GlSession(render::ContextOptions size, const std::filesystem::path& shaders, const Assets& assets,
            render::Quality quality = render::Quality::Final);
  render::Renderer& renderer() { return renderer_; }

 private:
  render::OffscreenContext context_;
  render::Renderer renderer_;
};
// `options` with the samples its quality uses (what run.json records as used).
RenderOptions withQualitySamples(RenderOptions options);
// The encoder's options for a run at `quality`: its x264 preset, the run's fps and comment.
render::VideoOptions videoOptionsFor(render::Quality quality, int fps, const std::string& comment);

// Renders each named demo in turn, after building each one and drawing its first frame
// (a bad setting or asset throws ParamError before any file is written). A demo that fails
// is reported and the next one still runs; what was written before stays. On SIGINT or
// SIGTERM the current demo's unfinished video is discarded and the remaining demos are
// skipped; their results (`previous`) list the files an earlier render left, so the index
// keeps them. Returns one result per demo; render::interruptSignal() tells the caller.
std::vector<DemoResult> renderDemos(const std::vector<const DemoInfo*>& demos,
                                    const RenderOptions& options);

}  // namespace opensim::demos
