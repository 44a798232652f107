#include "app/chunks.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "app/progress.h"
#include "app/run_record.h"
#include "demos/checkpoint.h"
#include "demos/frame_source.h"
#include "render/context.h"
#include "render/interrupt.h"
#include "render/mp4_concat.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

std::string sixDigits(int n) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", n);
  return buf;
}

fs::path checkpointFile(const fs::path& dir, int frame) {
  return dir / ("frame-" + sixDigits(frame) + ".ckpt");
}

fs::path partFile(const fs::path& dir, int first, int end) {
  return dir / ("part-" + sixDigits(first) + "-" + sixDigits(end) + ".mp4");
}

// What a chunk starts from, unless --quiet.
template <class... Args>
void say(const char* format, Args... args) {
  if (verbosity() != Verbosity::Quiet) std::fprintf(stderr, format, args...);
}

std::string hex(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

int parseFrame(const std::string& text, const std::string& whole) {
  try {
    size_t used = 0;
    const long value = std::stol(text, &used);
    if (used == text.size() && value >= 0 && value <= 100'000'000) return int(value);
  } catch (const std::exception&) {
  }
  throw ParamError("--frames " + whole + ": '" + text + "' is not a frame number >= 0");
}

// A demo stepped frame by frame (frame i shows t = i / fps), as FrameSource steps it.
struct Run {
  const DemoInfo& info;
  std::unique_ptr<Demo> demo;
  int fps, frame = 0;
  void advanceTo(int target) {
    for (; frame < target; ++frame) demo->step(1.0 / fps);
  }
};

// The identity of a simulation: the demo's resolved parameters and the frame rate (what a
// checkpoint's state depends on; not the picture size or overlays).
std::string runIdentity(const RunRecord& record) {
  std::string text = record.scene + "\n";
  for (const auto& [key, value] : record.parameters) text += key + "=" + value + "\n";
  return text + "fps=" + std::to_string(record.fps) + "\n";
}

// The demo showing `frame`: restored from the latest usable checkpoint at or before it in
// `dir`, then stepped on; with none, stepped from frame 0. Says which on stderr.
Run startAt(const DemoInfo& info, const std::vector<std::string>& settings, const Assets& assets,
            int fps, int frame, const fs::path& dir, const std::string& identity) {
  Run run{info, info.make(settings, assets), fps};
  std::map<int, fs::path, std::greater<>> found;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() == 17 && name.rfind("frame-", 0) == 0 && it->path().extension() == ".ckpt") {
      const int at = std::atoi(name.substr(6, 6).c_str());
      if (at <= frame) found.emplace(at, it->path());
    }
  }
  for (const auto& [at, file] : found) {
    try {
      const Checkpoint c = readCheckpoint(file);
      if (c.demo != info.name || c.run != identity || c.frame != at) {
        say("opensim: %s: a checkpoint of another run; not used\n", file.c_str());
        continue;
      }
      auto demo = info.make(settings, assets);
      StateReader in(c.state, file.string());
      demo->restoreState(in);
      in.finish();
      run.demo = std::move(demo);
      run.frame = at;
      say("opensim: %s: starting from the checkpoint at frame %d%s\n", info.name.c_str(), at,
          at == frame ? " (no replay)" : (", replaying to frame " + std::to_string(frame)).c_str());
      break;
    } catch (const CheckpointError& e) {
      say("opensim: %s; not used\n", e.what());
    }
  }
  if (run.frame == 0 && frame > 0)
    say("opensim: %s: no checkpoint at or before frame %d; replaying from frame 0\n",
        info.name.c_str(), frame);
  run.advanceTo(frame);
  return run;
}

void saveCheckpoint(const Run& run, const fs::path& dir, const std::string& identity) {
  StateWriter out;
  if (!run.demo->saveState(out)) return;  // this demo has none: its chunks replay
  writeCheckpoint(checkpointFile(dir, run.frame),
                  Checkpoint{run.info.name, identity, run.frame, out.bytes()});
}

}  // namespace

std::pair<int, int> parseFrameRange(const std::string& text, int frames, int fps) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw ParamError("--frames " + text + ": expected A:B (frames A to B - 1), e.g. 0:150");
  const int first = parseFrame(text.substr(0, colon), text);
  const std::string endText = text.substr(colon + 1);
  const int end = endText.empty() ? frames : parseFrame(endText, text);
  if (first >= end || end > frames) {
    throw ParamError("--frames " + text + ": expected 0 <= A < B <= " + std::to_string(frames) +
                     " (the run's frames)");
  }
  const int gop = gopFrames(fps);
  if (first % gop != 0 || (end % gop != 0 && end != frames)) {
    throw ParamError("--frames " + text + ": a chunk starts on a GOP boundary (a multiple of " +
                     std::to_string(gop) + " frames, 1 s at --fps " + std::to_string(fps) +
                     ") and ends on one or at the run's end (" + std::to_string(frames) + ")");
  }
  return {first, end};
}

std::string chunkFileName(const std::string& demo, int first, int end) {
  return demo + "-frames-" + sixDigits(first) + "-" + sixDigits(end) + ".mp4";
}

std::vector<std::pair<int, int>> splitFrames(int frames, int fps, int chunks) {
  const int gop = gopFrames(fps), gops = (frames + gop - 1) / gop;
  if (chunks < 1 || chunks > gops) {
    throw ParamError("--chunks " + std::to_string(chunks) + ": the run has " +
                     std::to_string(gops) + " GOPs of " + std::to_string(gop) +
                     " frames; expected 1.." + std::to_string(gops) + " chunks");
  }
  std::vector<std::pair<int, int>> out;
  for (int k = 0; k < chunks; ++k) {
    const int first = gop * int(std::int64_t(k) * gops / chunks);
    const int end = std::min(frames, gop * int(std::int64_t(k + 1) * gops / chunks));
    out.emplace_back(first, end);
  }
  return out;
}

void addChunkOptions(CLI::App& render, ChunkOptions& chunks) {
  render.add_option("--frames", chunks.frames,
                    "Render frames A to B - 1 only (A:B, or A: to the end), into "
                    "OUT/DEMO-frames-A-B.mp4; join chunks with opensim concat");
  render
      .add_option("--checkpoint-every", chunks.checkpointEvery,
                  "Save the simulation state every N frames (a multiple of fps) into "
                  "OUT/DEMO.checkpoints, where chunks start from and --resume continues")
      ->check(CLI::Range(1, 100'000'000));
  render.add_flag("--resume", chunks.resume,
                  "Continue an interrupted chunked render from its last checkpoint");
  render.add_option("--checkpoints", chunks.checkpoints,
                    "Checkpoint folder (default OUT/DEMO.checkpoints)");
}

int renderChunk(const std::vector<std::string>& names, const RenderOptions& asked,
                const std::string& show, const ChunkOptions& chunks) {
  const RenderOptions opt = withQualitySamples(asked);  // a chunk is a piece of the same run
  if (names.size() != 1 || names[0] == "all")
    throw ParamError("--frames/--checkpoint-every/--resume: render one demo at a time");
  if (!opt.video) throw ParamError("--frames: a chunk is a video; drop --no-video");
  if (opt.everyFrame || opt.stillTimes || !opt.exportFormat.empty() || !opt.plots.empty())
    throw ParamError("--frames: stills, --export and --plot are not written by chunked renders");
  // A sweep's tiles each have a state of their own: a chunk of one is not a chunk of the
  // single demo (render its tiles as separate chunked renders with --set instead).
  if (!opt.sweeps.empty())
    throw ParamError(
        "--frames/--checkpoint-every/--resume: a --sweep is rendered in one go; split it by "
        "tile instead (one render each with --set KEY=VALUE)");
  const DemoInfo& info = findDemo(names[0]);
  checkSettings({&info}, opt.settings);
  const auto settings = settingsOf(info, opt);
  const RunRecord record = describeRun(info, settings, opt);
  const int frames = record.frames, gop = gopFrames(opt.fps);
  const auto [first, end] =
      parseFrameRange(chunks.frames.empty() ? "0:" : chunks.frames, frames, opt.fps);
  const int every = chunks.checkpointEvery;
  if (every % gop != 0) {
    throw ParamError("--checkpoint-every " + std::to_string(every) +
                     ": expected a multiple of the GOP (" + std::to_string(gop) + " frames)");
  }
  const fs::path dir =
      chunks.checkpoints.empty() ? opt.out / (info.name + ".checkpoints") : chunks.checkpoints;
  const fs::path output = opt.out / chunkFileName(info.name, first, end);
  const std::string identity = runIdentity(record);
  fs::create_directories(opt.out);
  if (every > 0 || chunks.resume) fs::create_directories(dir);

  // The pieces: [first, end) cut at every multiple of `every`; with --resume, the leading
  // pieces whose video and end checkpoint are both there are done.
  std::vector<std::pair<int, int>> pieces;
  for (int a = first; a < end;) {
    const int b = every > 0 ? std::min(end, (a / every + 1) * every) : end;
    pieces.emplace_back(a, b);
    a = b;
  }
  size_t done = 0;
  std::error_code ec;
  if (chunks.resume && every > 0) {
    while (done < pieces.size() &&
           fs::is_regular_file(partFile(dir, pieces[done].first, pieces[done].second), ec) &&
           fs::is_regular_file(checkpointFile(dir, pieces[done].second), ec))
      ++done;
    say("opensim: %s: --resume: %zu of %zu pieces already rendered\n", info.name.c_str(), done,
        pieces.size());
  }

  const auto started = std::chrono::steady_clock::now();
  const Assets assets = Assets::locate();
  render::ContextOptions size{opt.width, opt.height, opt.samples};
  size.backend = opt.gl;
  GlSession gl(size, opt.shaders, assets, opt.quality);
  render::Renderer& renderer = gl.renderer();
  const Overlays overlays = show.empty()
                                ? opt.overlays.value_or(Overlays::parse(info.defaultOverlays))
                                : Overlays::parse(show);
  DrawContext draw{renderer, overlays, assets, opt.width, opt.height};

  const int resumeAt = done < pieces.size() ? pieces[done].first : end;
  Run run = startAt(info, settings, assets, opt.fps, resumeAt, dir, identity);
  if (resumeAt == first)
    std::printf("%s: state hash at frame %d: %s\n", info.name.c_str(), first,
                hex(run.demo->simulation().stateHash()).c_str());
  const render::VideoOptions videoOptions =
      videoOptionsFor(opt.quality, opt.fps, record.parameterText());
  Progress progress;
  progress.start(info.name, end - resumeAt);
  for (size_t p = done; p < pieces.size(); ++p) {
    const auto [a, b] = pieces[p];
    render::Mp4Writer video(every > 0 ? partFile(dir, a, b) : output, opt.width, opt.height,
                            videoOptions);
    for (int frame = a; frame < b; ++frame) {
      render::throwIfInterrupted();
      run.advanceTo(frame);
      video.addFrame(drawFrame(info, *run.demo, draw));
      progress.update(frame + 1 - resumeAt);
    }
    video.finish();
    run.advanceTo(b);
    if (every > 0) saveCheckpoint(run, dir, identity);
  }
  progress.finish();
  run.advanceTo(end);
  if (every > 0) {
    std::vector<fs::path> parts;
    for (const auto& [a, b] : pieces) parts.push_back(partFile(dir, a, b));
    render::concatMp4(output, parts, record.parameterText());
    for (const auto& part : parts) fs::remove(part, ec);
  }
  std::printf("%s: state hash at frame %d: %s\n", info.name.c_str(), end,
              hex(run.demo->simulation().stateHash()).c_str());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("%s: frames %d:%d in %.2f s: %s\n", info.name.c_str(), first, end, seconds,
              output.c_str());
  return 0;
}

void addConcatCommand(CLI::App& app, std::function<void(int)> setExit) {
  auto* concat = app.add_subcommand(
      "concat", "Join chunk videos (opensim render --frames) into one MP4, without re-encoding");
  static fs::path out;
  static std::vector<fs::path> inputs;
  concat->add_option("output", out, "The joined MP4")->required();
  concat->add_option("chunks", inputs, "The chunk MP4s, in frame order")->required();
  concat->callback([setExit] {
    const int frames = render::concatMp4(out, inputs);
    std::printf("%s: %d frames from %zu videos\n", out.c_str(), frames, inputs.size());
    setExit(0);
  });
}

}  // namespace opensim::demos
