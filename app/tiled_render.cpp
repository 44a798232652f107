#include "app/tiled_render.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <future>
#include <set>

#include "app/catalogue.h"
#include "app/export.h"
#include "app/plots.h"
#include "app/progress.h"
#include "app/run_record.h"
#include "demos/canvas.h"
#include "demos/frame_source.h"
#include "demos/plot_strip.h"
#include "demos/sweep.h"
#include "image/png_text.h"
#include "render/interrupt.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Tile {
  Tile(SweepTile s, const std::string& plotList) : spec(std::move(s)), plots(plotList) {}
  SweepTile spec;
  render::Color colour;
  std::unique_ptr<FrameSource> source;
  PlotRecorder plots;
  double stepSeconds = 0;  // the stepping thread's time
  std::future<void> next;  // last: destroyed first, so it waits for a step in flight
};

// One demo's tiled run, built (every tile's first frame drawn) before anything is written.
struct TiledRun {
  const DemoInfo* info = nullptr;
  std::vector<std::string> settings;
  std::vector<std::unique_ptr<Tile>> tiles;
  size_t cameraTile = 0;  // whose camera every tile shows: the one farthest out at t = 0
  std::string sweptKeys;  // "integrator, dt": what the strip's legend gives the values of
};

void waitForSteps(TiledRun& run) {
  for (auto& t : run.tiles) {
    if (!t->next.valid()) continue;
    try {
      t->next.get();
    } catch (...) {  // the error that stopped the run is the one reported
    }
  }
}

// The live strip's panels: one per plot. One tile: every series of the plot; a sweep: the
// plot's headline series of each tile, in the tile's colour.
std::vector<PlotPanel> panelsOf(const TiledRun& run, double seconds) {
  std::vector<PlotPanel> panels;
  const auto& plots = run.tiles.front()->plots.plots();
  for (size_t p = 0; p < plots.size(); ++p) {
    const PlotInfo& info = PlotRecorder::info(plots[p]);
    PlotPanel panel{info.title, seconds, {}};
    if (run.tiles.size() == 1) {
      const auto series = run.tiles.front()->plots.seriesOf(p);
      for (size_t k = 0; k < series.size(); ++k)
        panel.curves.push_back({info.series[k], curveColour(k), &series[k].values});
    } else {
      const std::string& headline = info.series[info.headline];
      panel.title += (headline.empty() ? "" : ", " + headline) + " by " + run.sweptKeys;
      for (const auto& t : run.tiles)
        panel.curves.push_back(
            {t->spec.values, t->colour, &t->plots.seriesOf(p)[info.headline].values});
    }
    panels.push_back(std::move(panel));
  }
  return panels;
}

void blit(image::Image& to, const image::Image& from, int x, int y) {
  for (int row = 0; row < from.height && y + row < to.height; ++row) {
    const int width = std::min(from.width, to.width - x);
    std::memcpy(to.pixel(x, y + row), from.pixel(0, row), size_t(width) * 4);
  }
}

void clear(image::Image& frame) {
  const std::uint8_t background[4] = {10, 11, 14, 255};
  for (size_t i = 0; i < frame.rgba.size(); i += 4) std::memcpy(&frame.rgba[i], background, 4);
}

// The tile's values, bottom right in its colour, over a dark box; a bar of the colour along
// the tile's bottom ties it to its curves in the strip.
void drawLabel(Canvas& canvas, const TileGrid& grid, int x, int y, const Tile& tile) {
  const float size = titleSizes(grid.tileHeight).line * 1.15f;
  const int pad = std::max(3, int(size / 4)), w = Canvas::textWidth(tile.spec.label, size);
  const int right = x + grid.tileWidth - pad, bottom = y + grid.tileHeight - pad - 3;
  canvas.fill(right - w - 2 * pad, bottom - int(size) - 2 * pad, w + 2 * pad, int(size) + 2 * pad,
              {0, 0, 0, 0.6f});
  canvas.text(right - w - pad, bottom - int(size) - pad, tile.spec.label, size, tile.colour);
  canvas.fill(x, y + grid.tileHeight - 3, grid.tileWidth, 3, tile.colour);
}

// The record of the run: the demo's, with the sweep's values and every tile's.
RunRecord describeTiledRun(const TiledRun& run, const std::vector<SweepAxis>& axes,
                           const RenderOptions& opt) {
  RunRecord record = describeRun(*run.info, run.settings, opt);
  record.plots = opt.plots;
  for (const auto& axis : axes) {
    record.sweep.push_back(axis.text());
    std::string values;
    for (const auto& v : axis.values) values += (values.empty() ? "" : ",") + v;
    for (auto& [key, value] : record.parameters)
      if (key == axis.key) value = values;
    if (axis.key == "integrator") record.integrator = values;
  }
  return record;
}

void finishTiledRecord(RunRecord& record, const TiledRun& run) {
  if (run.tiles.size() == 1 && run.tiles.front()->spec.label.empty()) return;
  record.solver.clear();
  std::vector<std::uint64_t> hashes;
  for (const auto& t : run.tiles) {
    const auto& demo = t->source->demo();
    record.tiles.push_back(
        {t->spec.label, t->spec.settings, demo.solverLabel(), demo.simulation().stateHash()});
    record.solver += (record.solver.empty() ? "" : " | ") + demo.solverLabel();
    hashes.push_back(record.tiles.back().stateHash);
  }
  record.stateHash = sim::fnv1a(hashes.data(), hashes.size() * sizeof hashes[0]);
}

void writePlots(const TiledRun& run, const std::filesystem::path& dir, const RunRecord& record,
                const std::vector<image::TextChunk>& pngText) {
  const std::string& scene = run.info->name;
  const Tile& first = *run.tiles.front();
  if (run.tiles.size() == 1) {
    first.plots.writeCsv(dir, scene);
  } else {
    for (size_t p = 0; p < first.plots.plots().size(); ++p) {
      std::vector<Series> named;
      for (const auto& t : run.tiles)
        for (const auto& s : t->plots.seriesOf(p))
          named.push_back({t->spec.tag + "/" + s.name, s.values});
      std::vector<const Series*> columns;
      for (const auto& s : named) columns.push_back(&s);
      writeSeriesCsv(dir / (scene + "_" + first.plots.plots()[p] + ".csv"), columns);
    }
  }
  const auto panels = panelsOf(run, record.seconds);
  for (size_t p = 0; p < panels.size(); ++p)
    image::writePngWithText(dir / (scene + "_" + first.plots.plots()[p] + ".png"),
                            plotImage(panels[p], 1200, 500), pngText);
}

DemoResult renderTiled(TiledRun& run, const std::vector<SweepAxis>& axes, const TileGrid& grid,
                       render::Renderer& renderer, const Assets& assets, const RenderOptions& opt,
                       Progress& progress) {
  const DemoInfo& info = *run.info;
  DemoResult result;
  result.name = info.name;
  const auto started = Clock::now();
  RunRecord record = describeTiledRun(run, axes, opt);
  const int frames = record.frames;
  std::set<int> stillFrames;
  for (const auto& still : record.stills) stillFrames.insert(still.first);
  RunFolder folder(opt.out, record.folderName(), info.name);
  const fs::path dir = folder.working();
  const std::vector<image::TextChunk> pngText = {{"Comment", record.parameterText()},
                                                 {"Software", "OpenSIM " + programVersion()}};
  const ExportFormat exportFormat = parseExportFormat(opt.exportFormat);
  const bool sweep = run.tiles.size() > 1 || !run.tiles.front()->spec.label.empty();
  const bool plots = !run.tiles.front()->plots.empty();
  std::optional<render::Mp4Writer> video;
  if (opt.video) {
    result.video = dir / (info.name + ".mp4");
    video.emplace(result.video, opt.width, opt.height,
                  videoOptionsFor(opt.quality, opt.fps, record.parameterText()));
  }
  const Overlays overlays = opt.overlays.value_or(Overlays::parse(info.defaultOverlays));
  DrawContext context{renderer, overlays, assets, grid.tileWidth, grid.tileHeight};
  const double frameSeconds = 1.0 / opt.fps;
  const int n = int(run.tiles.size());
  // The camera tile first, so the others can be drawn with its camera.
  std::vector<size_t> order = {run.cameraTile};
  for (size_t k = 0; k < run.tiles.size(); ++k)
    if (k != run.cameraTile) order.push_back(k);
  progress.start(info.name, frames);
  try {
    for (int frame = 0; frame < frames; ++frame) {
      render::throwIfInterrupted();
      const auto frameStart = Clock::now();
      image::Image composed = video ? video->recycledFrame() : image::Image();
      if (composed.width != opt.width || composed.height != opt.height)
        composed = image::Image(opt.width, opt.height);
      clear(composed);
      Canvas canvas(composed);
      for (const size_t k : order) {
        Tile& t = *run.tiles[k];
        if (t.next.valid()) t.next.get();  // stepped to this frame while others were drawn
        if (plots) t.plots.record(t.source->demo());
        const std::string name = sweep ? info.name + "_" + t.spec.tag : info.name;
        if (exportFormat != ExportFormat::None)
          exportFrame(exportFormat, dir, name, frame, t.source->demo().particles());
        const image::Image picture = t.source->render(frame, context);
        if (k == run.cameraTile && n > 1) renderer.overrideCamera(renderer.camera());
        const int x = grid.x(int(k), n), y = grid.y(int(k));
        blit(composed, picture, x, y);
        if (sweep) drawLabel(canvas, grid, x, y, t);
        if (sweep && (opt.everyFrame || stillFrames.count(frame)))
          image::writePngWithText(dir / stillName(name, frame), picture, pngText);
        if (frame + 1 < frames) {
          t.next = std::async(std::launch::async, [&t, frame, frameSeconds] {
            const auto stepStart = Clock::now();
            t.source->advanceTo(frame + 1);
            t.plots.stepReference(frameSeconds);
            t.stepSeconds += since(stepStart);
          });
        }
      }
      renderer.overrideCamera(std::nullopt);
      if (plots) {
        drawStrip(canvas, 0, opt.height - grid.stripHeight, opt.width, grid.stripHeight,
                  panelsOf(run, record.seconds));
      }
      if (opt.everyFrame || stillFrames.count(frame)) {
        result.stills.push_back(dir / stillName(info.name, frame));
        image::writePngWithText(result.stills.back(), composed, pngText);
      }
      record.drawSeconds += since(frameStart);
      if (video) video->addFrame(std::move(composed));
      result.frames = frame + 1;
      progress.update(result.frames);
    }
  } catch (const render::Interrupted&) {
    renderer.overrideCamera(std::nullopt);
    waitForSteps(run);
    video.reset();
    folder.keepInterrupted();
    throw;
  } catch (...) {
    renderer.overrideCamera(std::nullopt);
    waitForSteps(run);
    throw;
  }
  if (video) video->finish();
  if (plots) writePlots(run, dir, record, pngText);
  progress.finish();
  result.wallSeconds = since(started);
  for (const auto& t : run.tiles) record.simulateSeconds += t->stepSeconds;
  finishRecord(record, run.tiles.front()->source->demo(), dir, result.wallSeconds,
               video ? video->encodeSeconds() : 0);
  finishTiledRecord(record, run);
  writeRunRecord(dir, record);
  folder.commit();
  Catalogue catalogue(opt.out);
  const auto runId = catalogue.add(record, folder.final().filename().string());
  for (const auto& t : run.tiles)
    for (const auto& series : t->plots.series())
      catalogue.addSeries(runId, sweep ? t->spec.tag + "/" + series.name : series.name,
                          series.values);
  if (!result.video.empty()) result.video = folder.final() / result.video.filename();
  for (auto& still : result.stills) still = folder.final() / still.filename();
  result.folder = folder.final();
  return result;
}

}  // namespace

bool wantsTiles(const RenderOptions& options) {
  return !options.sweeps.empty() || !PlotRecorder(options.plots).empty();
}

std::vector<DemoResult> renderTiledDemos(const std::vector<const DemoInfo*>& demos,
                                         const RenderOptions& asked) {
  const RenderOptions options = withQualitySamples(asked);
  const auto axes = parseSweeps(options.sweeps);
  if (!axes.empty() && demos.size() != 1)
    throw ParamError("--sweep: give one scene to sweep (got " + std::to_string(demos.size()) + ")");
  std::vector<TiledRun> runs;
  for (const DemoInfo* info : demos) {
    TiledRun run{info, settingsOf(*info, options), {}, 0, {}};
    for (const auto& axis : axes) run.sweptKeys += (run.sweptKeys.empty() ? "" : ", ") + axis.key;
    for (auto& spec : sweepTiles(*info, axes, run.settings)) {
      run.tiles.push_back(std::make_unique<Tile>(std::move(spec), options.plots));
      run.tiles.back()->colour = curveColour(run.tiles.size() - 1);
    }
    runs.push_back(std::move(run));
  }
  const int tiles = int(runs.front().tiles.size());
  const TileGrid grid =
      tileGrid(tiles, options.width, options.height, !runs.front().tiles.front()->plots.empty());
  if (grid.tileWidth < 32 || grid.tileHeight < 32)
    throw ParamError("--width " + std::to_string(options.width) + " --height " +
                     std::to_string(options.height) + ": too small for " + std::to_string(tiles) +
                     " tile(s)" + (grid.stripHeight ? " and the plots" : "") +
                     " (each needs at least 32 x 32 pixels)");
  const Assets assets = Assets::locate();
  render::ContextOptions size{grid.tileWidth, grid.tileHeight, options.samples};
  size.backend = options.gl;
  GlSession gl(size, options.shaders, assets, options.quality);
  render::Renderer& renderer = gl.renderer();
  // Before any file is written: every tile built, its first frame drawn, its plots checked.
  for (auto& run : runs) {
    const DemoInfo& info = *run.info;
    const Overlays overlays = options.overlays.value_or(Overlays::parse(info.defaultOverlays));
    DrawContext probe{renderer, overlays, assets, grid.tileWidth, grid.tileHeight};
    float farthest = -1;
    for (size_t k = 0; k < run.tiles.size(); ++k) {
      Tile& t = *run.tiles[k];
      try {
        t.source =
            std::make_unique<FrameSource>(info, info.make(t.spec.settings, assets), options.fps);
        t.source->render(0, probe);
        t.plots.checkApplies(info, t.source->demo());
        t.plots.startReference(info, t.spec.settings, assets, options.fps);
      } catch (const render::Interrupted&) {
        throw;
      } catch (const ParamError&) {
        throw;
      } catch (const std::exception& e) {
        throw ParamError(info.name + (t.spec.label.empty() ? "" : " (" + t.spec.label + ")") +
                         ": " + e.what());
      }
      const auto& camera = renderer.camera();
      if (const float d = (camera.eye - camera.target).norm(); d > farthest) {
        farthest = d;
        run.cameraTile = k;
      }
    }
  }
  fs::create_directories(options.out);
  Progress progress;
  std::vector<DemoResult> results;
  for (auto& run : runs) {
    if (render::interrupted()) break;
    try {
      results.push_back(renderTiled(run, axes, grid, renderer, assets, options, progress));
    } catch (const render::Interrupted& e) {
      std::fprintf(stderr, "\nopensim: render: %s: %s; the previous files are kept\n",
                   run.info->name.c_str(), e.what());
    } catch (const std::exception& e) {
      results.push_back(DemoResult{run.info->name, 0, 0, {}, {}, e.what(), {}, {}});
      std::fprintf(stderr, "\nopensim: render: %s: %s\n", run.info->name.c_str(), e.what());
    }
  }
  return results;
}

}  // namespace opensim::demos
