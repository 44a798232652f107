// Joins MP4 videos cut from one render (`opensim render --frames A:B`, each whole closed GOPs
// from the same encoder settings, mp4_writer.h) into one, without re-encoding: the packets are
// copied, each video's timestamps moved on by the length of those before it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace opensim::render {

// Writes `out` through base::OutputFile (a temporary renamed over it when complete). Throws
// RenderError naming the input that does not fit: no video stream, another codec, size,
// frame rate or encoder headers than the first, or a video that does not open on a keyframe.
// Returns the number of frames written.
int concatMp4(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs,
              const std::string& comment = "");

}  // namespace opensim::render
