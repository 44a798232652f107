// Test helper: decodes an MP4 back with libavformat/libavcodec into RGBA frames.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "image/image.h"

namespace opensim::render::testing {

struct DecodedVideo {
  std::string codecName, pixelFormat;
  int width = 0, height = 0;
  double frameRate = 0;        // the stream's average frame rate
  double durationSeconds = 0;  // the container's duration
  std::vector<image::Image> frames;
};

DecodedVideo decodeVideo(const std::filesystem::path& file);

// Peak signal-to-noise ratio over the RGB channels, in dB (infinity for identical images).
double psnr(const image::Image& a, const image::Image& b);

// Names of the top-level MP4 boxes in file order ("ftyp", "moov", "mdat", ...).
std::vector<std::string> topLevelBoxes(const std::filesystem::path& file);

}  // namespace opensim::render::testing
