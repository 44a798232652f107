// RGBA8 images in memory and their PNG files. No GL here: the compare command,
// the golden tests and the renderer's read-back all share this one type.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace opensim::image {

// Rows top to bottom, 4 bytes a pixel (R, G, B, A).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<size_t>(y) * width + x) * 4];
  }
  bool empty() const { return width == 0 || height == 0; }
};

// Raised for unreadable, corrupt or unwritable image files; what() names the file.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The largest image loadImage decodes, the one limit for compare, textures and goldens:
// 16384 on a side and 8192 x 8192 pixels in all (256 MiB of RGBA), checked from the header
// before any pixel is decoded; and a file at most twice that image's RGBA bytes (room for any
// encoding of it), checked before the file is read.
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 8192LL * 8192;
inline constexpr long long kMaxImageFileBytes = 2 * kMaxImagePixels * 4;

// Reads PNG, JPEG, BMP and TGA as RGBA8. Throws ImageError naming the file for a missing or
// corrupt file (for a PNG: any chunk that declares more bytes than the file holds; for a JPEG:
// the segments image/jpeg_check.h refuses), one over
// the limits above, or 16 bits a channel (everything here is 8-bit, and comparing at 8 bits
// would call different files "same").
Image loadImage(const std::filesystem::path& path);

// The PNG file's bytes (8-bit RGBA), in memory. Throws ImageError for an empty or malformed
// image; `label` names it.
std::string encodePng(const Image& image, const std::string& label = "image");

// Writes PNG bytes (from encodePng, perhaps with chunks added) through base::OutputFile:
// a unique temporary beside `path`, checked writes, fsync, rename. A full disk or a special
// file at `path` is an ImageError naming the path; the previous file stays.
void writePngBytes(const std::filesystem::path& path, std::string_view png);

// writePngBytes(path, encodePng(image)).
void writePngAtomic(const std::filesystem::path& path, const Image& image);

// Flips rows in place (GL reads bottom-up; PNG and Image are top-down).
void flipRows(Image& image);

}  // namespace opensim::image
