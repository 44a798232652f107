// Chunked renders: `opensim render DEMO --frames A:B` renders frames [A, B) of the demo's run
// into <out>/<demo>-frames-<A>-<B>.mp4, whole closed GOPs of the one encoder settings, which
// `opensim concat` joins into the video a render in one go makes (render/mp4_concat.h).
// --checkpoint-every N writes the simulation state (demos/checkpoint.h) every N frames into
// <out>/<demo>.checkpoints/, with the video of the frames before it; a chunk starts from the
// nearest checkpoint at or before A there (or replays from frame 0, as exactly), and
// --resume continues a render that was killed from its last checkpoint.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/render_job.h"

namespace opensim::demos {

struct ChunkOptions {
  std::string frames;                 // --frames A:B ("A:" = to the end)
  int checkpointEvery = 0;            // --checkpoint-every N (frames; a multiple of the GOP)
  bool resume = false;                // --resume
  std::filesystem::path checkpoints;  // --checkpoints DIR (default <out>/<demo>.checkpoints)
  bool active() const { return !frames.empty() || checkpointEvery > 0 || resume; }
};

// Frames per GOP of a render at `fps` (render::VideoOptions::gopFrames's default: 1 s). A
// chunk starts on a GOP boundary, and ends on one or at the end of the run.
inline int gopFrames(int fps) {
  return fps;
}
// "A:B" (or "A:" for the end) as [A, B) within a run of `frames`; throws ParamError naming
// --frames and what was expected.
std::pair<int, int> parseFrameRange(const std::string& text, int frames, int fps);
// "<demo>-frames-<A, 6 digits>-<B, 6 digits>.mp4"
std::string chunkFileName(const std::string& demo, int first, int end);
// The frame range of each of `chunks` chunks of a run of `frames` at `fps`: whole GOPs, as
// equal as they can be. Throws ParamError when there are fewer GOPs than chunks.
std::vector<std::pair<int, int>> splitFrames(int frames, int fps, int chunks);

void addChunkOptions(CLI::App& render, ChunkOptions& chunks);
// The chunked render of one demo; returns the exit code. Prints the state hash at the
// chunk's first and last frames (sim::Simulation::stateHash).
int renderChunk(const std::vector<std::string>& names, const RenderOptions& options,
                const std::string& show, const ChunkOptions& chunks);

// `opensim concat OUT.mp4 CHUNK...`
void addConcatCommand(CLI::App& app, std::function<void(int)> setExit);

}  // namespace opensim::demos
