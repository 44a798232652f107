#include "demos/render_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <unistd.h>

#include "demos/frame_source.h"
#include "demos/progress.h"
#include "render/context.h"
#include "render/interrupt.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"
#include "render/image/image.h"

#ifndef OPENSIM_SOURCE_SHADERS
#define OPENSIM_SOURCE_SHADERS ""
#endif

namespace opensim::demos {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

DemoResult renderOne(const DemoInfo& info, const RenderOptions& opt, render::Renderer& renderer,
                     const Assets& assets, Progress& progress) {
  DemoResult result{info.name, 0, 0, {}, {}, {}};
  const auto started = Clock::now();
  auto settings = settingsFor(info, opt.settings);
  if (const auto chosen = opt.demoSettings.find(info.name); chosen != opt.demoSettings.end())
    settings.insert(settings.end(), chosen->second.begin(), chosen->second.end());
  auto demo = info.make(settings, assets);

  const double seconds = opt.seconds.value_or(info.defaultSeconds);
  const int frames = frameCount(seconds, opt.fps);
  std::set<int> stillFrames;
  for (double t : opt.stillTimes.value_or(info.stillTimes)) {
    stillFrames.insert(frameAt(t, opt.fps, frames));
  }
  const fs::path dir = opt.out / info.name;
  fs::create_directories(dir);

  std::optional<render::Mp4Writer> video;
  if (opt.video) {
    result.video = dir / (info.name + ".mp4");
    video.emplace(result.video, opt.width, opt.height, render::VideoOptions{opt.fps});
  }
  const Overlays overlays = opt.overlays.value_or(Overlays::parse(info.defaultOverlays));
  DrawContext context{renderer, overlays, assets, opt.width, opt.height};
  FrameSource source(info, std::move(demo), opt.fps);
  progress.start(info.name, frames);
  for (int frame = 0; frame < frames; ++frame) {
    if (render::interrupted()) {
      if (video) video->finish();  // keep a playable video of the frames done so far
      throw std::runtime_error("interrupted after " + std::to_string(frame) + " frames");
    }
    image::Image img = source.render(frame, context);  // frame i shows t = i / fps
    if (opt.everyFrame || stillFrames.count(frame)) {
      result.stills.push_back(dir / stillName(info.name, frame));
      image::writePngAtomic(result.stills.back(), img);
    }
    if (video) video->addFrame(std::move(img));
    result.frames = frame + 1;
    progress.update(result.frames);
  }
  if (video) video->finish();
  progress.finish();
  result.wallSeconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

std::string keyOf(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

bool declares(const DemoInfo& demo, const std::string& key) {
  return std::any_of(demo.params.begin(), demo.params.end(), [&](auto& p) { return p.key == key; });
}

}  // namespace

std::vector<std::string> settingsFor(const DemoInfo& demo, const std::vector<std::string>& settings) {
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

fs::path locateShaders() {
  if (const char* env = std::getenv("OPENSIM_SHADERS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (fs::path dir = exe.parent_path(); !ec && !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    if (fs::is_directory(dir / "shaders", ec) && fs::exists(dir / "shaders" / "mesh.vert", ec))
      return dir / "shaders";
  }
  return OPENSIM_SOURCE_SHADERS;
}

std::vector<DemoResult> renderDemos(const std::vector<const DemoInfo*>& demos,
                                    const RenderOptions& options) {
  fs::create_directories(options.out);
  const Assets assets = Assets::locate();
  render::installInterruptHandlers();
  render::OffscreenContext context({options.width, options.height, options.samples});
  render::Renderer renderer(context,
                            options.shaders.empty() ? locateShaders() : options.shaders);
  Progress progress;
  std::vector<DemoResult> results;
  for (const DemoInfo* info : demos) {
    try {
      results.push_back(renderOne(*info, options, renderer, assets, progress));
    } catch (const std::exception& e) {
      results.push_back(DemoResult{info->name, 0, 0, {}, {}, e.what()});
      std::fprintf(stderr, "\nopensim render: %s: %s\n", info->name.c_str(), e.what());
      if (render::interrupted()) break;
    }
  }
  return results;
}

void writeIndexPage(const fs::path& out, const std::vector<DemoResult>& results) {
  std::string html =
      "<!doctype html><html><head><meta charset='utf-8'><title>OpenSIM demos</title>"
      "<style>body{font-family:sans-serif;background:#111;color:#ddd;margin:2em}"
      "section{margin-bottom:2em}video,img{max-width:32%;margin:2px;border:1px solid #333}"
      "a{color:#8cf}.err{color:#f88}</style></head><body><h1>OpenSIM demos</h1>\n";
  for (const auto& r : results) {
    const DemoInfo& info = findDemo(r.name);
    html += "<section><h2>" + info.title +
            (info.section.empty() ? "" : " <small>(thesis " + info.section + ")</small>") + "</h2>";
    html += "<p>" + info.description + " &mdash; <a href='../docs/demos/" + r.name +
            ".md'>notes</a></p>";
    if (!r.error.empty()) html += "<p class='err'>failed: " + r.error + "</p>";
    if (!r.video.empty() && r.error.empty()) {
      html += "<video controls loop muted src='" + fs::relative(r.video, out).string() +
              "'></video>";
    }
    for (const auto& s : r.stills) {
      html += "<img src='" + fs::relative(s, out).string() + "' alt='" + s.filename().string() +
              "'>";
    }
    html += "</section>\n";
  }
  html += "</body></html>\n";
  const fs::path path = out / "index.html";
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream file(tmp);
    file << html;
    if (!file) throw std::runtime_error(path.string() + ": cannot write the index page");
  }
  fs::rename(tmp, path);
}

}  // namespace opensim::demos
