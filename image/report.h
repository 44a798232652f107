// A self-contained HTML page of image comparisons: expected | actual | difference side by
// side, with the figures. The PNGs are written beside the page and embedded in it as
// base64 data URIs, so the page can be mailed or archived on its own.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"

namespace opensim::image {

struct ReportItem {
  std::string name;                 // shown as the heading; also names the PNG files
  const Image* expected = nullptr;  // either may be null (missing side, unreadable file)
  const Image* actual = nullptr;
  std::optional<CompareResult> result;
  std::string note;  // e.g. which alternate matched, or why there is no result
};

struct ReportOptions {
  std::string title = "Image comparison";
  double amplify = 10;  // for the difference image (see diffImage)
  // Also show the per-pixel perceptual map (FLIP or DSSIM) of items that have one.
  bool perceptualPanel = true;
  double flipPixelsPerDegree = kFlipDefaultPixelsPerDegree;
};

// Writes <dir>/index.html and, for each item with both images that are not identical,
// <name>.expected.png, <name>.actual.png, <name>.diff.png (and <name>.flip.png or
// <name>.ssim.png), '/' in names becoming '__'. Identical items are listed without pictures.
// Creates dir if needed; every file goes through base::OutputFile.
// Returns the page's path. Throws ImageError naming the file that could not be written.
std::filesystem::path writeReport(const std::filesystem::path& dir,
                                  const std::vector<ReportItem>& items,
                                  const ReportOptions& options = {});

// Text safe inside HTML elements and in attribute values with either quote.
std::string escapeHtml(const std::string& s);

// RFC 4648 base64 of bytes (exposed for the tests).
std::string base64(const std::string& bytes);

}  // namespace opensim::image
