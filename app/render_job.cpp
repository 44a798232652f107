#include "app/render_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "app/catalogue.h"
#include "app/export.h"
#include "app/progress.h"
#include "app/run_record.h"
#include "base/output_file.h"
#include "demos/frame_source.h"
#include "image/image.h"
#include "image/png_text.h"
#include "render/context.h"
#include "render/frame_pipeline.h"
#include "render/interrupt.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"
#include "sim/task_pool.h"

namespace opensim::demos {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// A demo not rendered in this run (interrupted, or not reached): the complete files an
// earlier render left, so the index page keeps showing them.
DemoResult previousResult(const DemoInfo& info, const RenderOptions& opt, std::string why) {
  DemoResult r{info.name, 0, 0, {}, {}, {}, {}};
  r.previous = std::move(why);
  const fs::path dir = opt.out / info.name;
  std::error_code ec;
  if (fs::is_regular_file(dir / (info.name + ".mp4"), ec)) r.video = dir / (info.name + ".mp4");
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    if (file.rfind(info.name + "_", 0) == 0 && it->path().extension() == ".png" &&
        it->is_regular_file(ec))
      r.stills.push_back(it->path());
  }
  std::sort(r.stills.begin(), r.stills.end());
  return r;
}

DemoResult renderOne(const DemoInfo& info, const RenderOptions& opt, render::Renderer& renderer,
                     const Assets& assets, Progress& progress) {
  DemoResult result;
  result.name = info.name;
  const auto started = Clock::now();
  const auto settings = settingsOf(info, opt);
  auto demo = info.make(settings, assets);
  RunRecord record = describeRun(info, settings, opt);
  const int frames = record.frames;
  std::set<int> stillFrames;
  for (const auto& still : record.stills) stillFrames.insert(still.first);
  RunFolder folder(opt.out, record.folderName(), info.name);
  const ExportFormat exportFormat = parseExportFormat(opt.exportFormat);
  const fs::path dir = folder.working();
  const std::vector<image::TextChunk> pngText = {{"Comment", record.parameterText()},
                                                 {"Software", "OpenSIM " + programVersion()}};

  std::optional<render::Mp4Writer> video;
  if (opt.video) {
    result.video = dir / (info.name + ".mp4");
    video.emplace(result.video, opt.width, opt.height,
                  videoOptionsFor(opt.quality, opt.fps, record.parameterText()));
  }
  // Read-back, stills and encoding overlap the next frames' simulation and drawing (declared
  // after the video: it feeds it, so it goes first).
  std::optional<render::FramePipeline> pipeline;
  pipeline.emplace(renderer, video ? &*video : nullptr, pngText);
  auto logWritten = [&] {
    for (const auto& still : pipeline->takeWritten())
      if (verbosity() == Verbosity::Verbose)
        std::fprintf(stderr, "opensim: wrote %s\n", still.c_str());
  };
  const Overlays overlays = opt.overlays.value_or(Overlays::parse(info.defaultOverlays));
  DrawContext context{renderer, overlays, assets, opt.width, opt.height};
  FrameSource source(info, std::move(demo), opt.fps);
  progress.start(info.name, frames);
  for (int frame = 0; frame < frames; ++frame) {
    const auto stepStart = Clock::now();
    try {
      // Interrupted (between frames or solver sub-steps): the unfinished video is discarded,
      // what was written goes to <run>-interrupted, and the previous complete run stays.
      render::throwIfInterrupted();
      source.advanceTo(frame);
    } catch (const render::Interrupted&) {
      pipeline.reset();
      video.reset();
      folder.keepInterrupted();
      throw;
    }
    const auto drawStart = Clock::now();
    source.draw(frame, context);  // frame i shows t = i / fps
    if (exportFormat != ExportFormat::None)
      exportFrame(exportFormat, dir, info.name, frame, source.demo().particles());
    record.simulateSeconds += std::chrono::duration<double>(drawStart - stepStart).count();
    fs::path still;
    if (opt.everyFrame || stillFrames.count(frame)) {
      still = dir / stillName(info.name, frame);
      result.stills.push_back(still);
    }
    pipeline->submit(still);
    record.drawSeconds += std::chrono::duration<double>(Clock::now() - drawStart).count();
    logWritten();
    result.frames = frame + 1;
    progress.update(result.frames);
  }
  pipeline->finish();
  logWritten();
  pipeline.reset();
  if (video) video->finish();
  progress.finish();
  result.wallSeconds = std::chrono::duration<double>(Clock::now() - started).count();
  finishRecord(record, source.demo(), dir, result.wallSeconds, video ? video->encodeSeconds() : 0);
  writeRunRecord(dir, record);
  folder.commit();
  Catalogue catalogue(opt.out);
  catalogue.add(record, folder.final().filename().string());
  if (!result.video.empty()) result.video = folder.final() / result.video.filename();
  for (auto& still : result.stills) still = folder.final() / still.filename();
  result.folder = folder.final();
  return result;
}

std::string keyOf(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

bool declares(const DemoInfo& demo, const std::string& key) {
  return std::any_of(demo.params.begin(), demo.params.end(), [&](auto& p) { return p.key == key; });
}

}  // namespace

std::vector<std::string> settingsFor(const DemoInfo& demo,
                                     const std::vector<std::string>& settings) {
  std::vector<std::string> mine;
  for (const auto& s : settings) {
    if (declares(demo, keyOf(s))) mine.push_back(s);
  }
  return mine;
}

void checkSettings(const std::vector<const DemoInfo*>& demos,
                   const std::vector<std::string>& settings) {
  for (const auto& s : settings) {
    const bool known = std::any_of(demos.begin(), demos.end(),
                                   [&](const DemoInfo* d) { return declares(*d, keyOf(s)); });
    if (!known && demos.size() == 1) {
      Params::resolve(demos[0]->name, demos[0]->params, {s});  // throws listing the valid keys
    }
    if (!known) {
      throw ParamError("--set " + s + ": no selected demo has a parameter '" + keyOf(s) +
                       "' (see opensim list --params NAME)");
    }
  }
  for (const DemoInfo* d : demos) Params::resolve(d->name, d->params, settingsFor(*d, settings));
}

std::vector<std::string> settingsOf(const DemoInfo& info, const RenderOptions& opt) {
  auto settings = settingsFor(info, opt.settings);
  if (const auto chosen = opt.demoSettings.find(info.name); chosen != opt.demoSettings.end())
    settings.insert(settings.end(), chosen->second.begin(), chosen->second.end());
  return settings;
}

namespace {

int prepareSamples(int samples, render::Quality quality) {
  return quality == render::Quality::Final ? samples : render::qualityFacts(quality).samples;
}

// The interrupt handlers go in before GL starts, so an interrupt then is still a clean exit.
render::ContextOptions prepareContext(render::ContextOptions size, render::Quality quality) {
  render::installInterruptHandlers();
  size.samples = prepareSamples(size.samples, quality);
  return size;
}

void preloadTextures(render::Renderer& renderer, const Assets& assets) {
  std::error_code ec;
  for (fs::directory_iterator it(assets.root() / "textures", ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->path().extension() != ".png") continue;
    try {
      renderer.texture(it->path());
    } catch (const std::exception& e) {
      throw ParamError(e.what());
    }
  }
}

}  // namespace

GlSession::GlSession(render::ContextOptions size, const fs::path& shaders, const Assets& assets,
                     render::Quality quality)
    : context_(prepareContext(size, quality)),
      renderer_(context_, shaders.empty() ? locateShaders() : shaders) {
  renderer_.setPointSprites(render::qualityFacts(quality).pointSprites);
  renderer_.setSplatThreads(sim::threadCount());  // OPENSIM_THREADS, as the simulation's
  preloadTextures(renderer_, assets);
}

RenderOptions withQualitySamples(RenderOptions options) {
  options.samples = prepareSamples(options.samples, options.quality);
  return options;
}

render::VideoOptions videoOptionsFor(render::Quality quality, int fps, const std::string& comment) {
  render::VideoOptions video;
  video.fps = fps;
  video.comment = comment;
  video.preset = std::string(render::qualityFacts(quality).preset);
  return video;
}

std::vector<DemoResult> renderDemos(const std::vector<const DemoInfo*>& demos,
                                    const RenderOptions& asked) {
  // --quality draft: its own MSAA samples (recorded in run.json as used).
  const render::QualityFacts& quality = render::qualityFacts(asked.quality);
  const RenderOptions options = withQualitySamples(asked);
  const std::string msaa =
      options.samples > 1 ? std::to_string(options.samples) + "x MSAA" : "no MSAA";
  if (verbosity() != Verbosity::Quiet)
    std::fprintf(stderr, "opensim: render: quality %s (%s, %s sprites, x264 %s)\n",
                 std::string(quality.name).c_str(), msaa.c_str(),
                 quality.pointSprites ? "point" : "quad", std::string(quality.preset).c_str());
  const Assets assets = Assets::locate();
  render::ContextOptions size{options.width, options.height, options.samples};
  size.backend = options.gl;
  GlSession gl(size, options.shaders, assets, options.quality);
  render::Renderer& renderer = gl.renderer();
  const Overlays none;
  // Before any file is written (and after every texture was loaded): build every demo and
  // draw its first frame, so a bad parameter or asset fails the run with nothing changed.
  for (const DemoInfo* info : demos) {
    try {
      DrawContext probe{renderer, options.overlays ? *options.overlays : none, assets,
                        options.width, options.height};
      FrameSource source(*info, info->make(settingsOf(*info, options), assets), options.fps);
      source.render(0, probe);
    } catch (const render::Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      throw ParamError(info->name + ": " + e.what());
    }
  }
  fs::create_directories(options.out);
  Progress progress;
  std::vector<DemoResult> results;
  for (const DemoInfo* info : demos) {
    if (render::interrupted()) {  // not reached: keep showing the earlier render's files
      results.push_back(previousResult(*info, options, "not rendered (interrupted)"));
      continue;
    }
    try {
      results.push_back(renderOne(*info, options, renderer, assets, progress));
    } catch (const render::Interrupted& e) {
      std::fprintf(stderr, "\nopensim: render: %s: %s; the previous files are kept\n",
                   info->name.c_str(), e.what());
      results.push_back(
          previousResult(*info, options, std::string(e.what()) + ": showing the previous render"));
    } catch (const std::exception& e) {
      results.push_back(DemoResult{info->name, 0, 0, {}, {}, e.what(), {}});
      std::fprintf(stderr, "\nopensim: render: %s: %s\n", info->name.c_str(), e.what());
    }
  }
  return results;
}

}  // namespace opensim::demos
