// Text metadata inside PNG files (tEXt chunks, PNG spec section 11.3.4.3): the parameters a
// still was made with travel with the picture. Works on encoded PNG bytes, so it composes
// with any encoder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "image/image.h"

namespace opensim::image {

struct TextChunk {
  std::string keyword;  // 1-79 printable Latin-1 characters, e.g. "Comment", "opensim:run"
  std::string text;     // no NUL byte
};

// The same PNG with `chunks` inserted right after IHDR. Throws ImageError if `png` is not a
// PNG starting with IHDR, or a keyword or text is not allowed in a tEXt chunk.
std::vector<std::uint8_t> withTextChunks(std::span<const std::uint8_t> png,
                                         const std::vector<TextChunk>& chunks);
// Every tEXt chunk of a PNG, in file order. Throws ImageError on a truncated file.
std::vector<TextChunk> readTextChunks(std::span<const std::uint8_t> png);

// Encodes `image`, adds `chunks` and writes it like writePngAtomic (temporary name, rename).
void writePngWithText(const std::filesystem::path& path, const Image& image,
                      const std::vector<TextChunk>& chunks);

}  // namespace opensim::image
