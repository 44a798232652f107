#include "image/image.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <system_error>

#include "base/output_file.h"
#include "image/jpeg_check.h"

#define STB_IMAGE_IMPLEMENTATION
// The formats loadImage documents (and compare_folders.cpp lists), and no others.
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#endif
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace opensim::image {

namespace {

std::uint32_t bigEndian32(std::string_view b, size_t at) {
  return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}

// What a PNG's chunks say about its pixels: bytes of image data (IDAT), and bits a pixel
// (IHDR's depth times its colour type's samples).
struct PngLayout {
  bool isPng = false;
  std::uint64_t dataBytes = 0, bitsPerPixel = 0;
};

// Samples a pixel has, by IHDR colour type (grey, -, RGB, palette index, grey + alpha, -,
// RGBA; 0: not a PNG colour type).
int samplesPerPixel(std::uint8_t colorType) {
  static constexpr int kSamples[] = {1, 0, 3, 1, 2, 0, 4};
  return colorType < std::size(kSamples) ? kSamples[colorType] : 0;
}

// stb_image sizes its buffer for a PNG's pixel data from what each IDAT chunk declares, before
// reading it: after a small IDAT, one claiming 1 GiB makes it allocate 2 GiB for a 62-byte
// file (fuzz/corpus/png_reader/stb_2gib_from_idat_length). So every chunk up to IEND must fit
// in the file before stb_image sees it. Empty IDATs (legal, and carrying nothing) are dropped:
// stb_image copies their 0 bytes to a null buffer, UB by the letter
// (fuzz/corpus/png_reader/stb_memcpy_null_zero_length).
void checkImageSize(long long w, long long h, const std::string& name) {
  if (w <= kMaxImageSide && h <= kMaxImageSide && w * h <= kMaxImagePixels) return;
  throw ImageError(name + ": " + std::to_string(w) + "x" + std::to_string(h) +
                   " pixels is over the limit (" + std::to_string(kMaxImageSide) +
                   " a side, 8192x8192 in all)");
}

// The declared size is checked first (in IHDR, before the rest of the file): an image too
// large is said to be so, whatever else is wrong with the file.
PngLayout checkPngChunks(std::string& bytes, const std::string& name) {
  static constexpr std::string_view kSignature{"\x89PNG\r\n\x1a\n", 8};
  PngLayout layout;
  if (!std::string_view(bytes).starts_with(kSignature)) return layout;
  layout.isPng = true;
  for (size_t at = kSignature.size(); at < bytes.size();) {
    const size_t left = bytes.size() - at;
    if (left < 12) {
      throw ImageError(name + ": corrupt PNG: the file ends inside the chunk at byte " +
                       std::to_string(at));
    }
    const std::uint32_t length = bigEndian32(bytes, at);
    const std::string_view type = std::string_view(bytes).substr(at + 4, 4);
    if (length > left - 12) {
      throw ImageError(name + ": corrupt PNG: the " + std::string(type) + " chunk at byte " +
                       std::to_string(at) + " needs " + std::to_string(12ULL + length) +
                       " bytes (12 + its declared " + std::to_string(length) + "), the file has " +
                       std::to_string(left) + " from there");
    }
    if (type == "IHDR" && length == 13) {
      checkImageSize(bigEndian32(bytes, at + 8), bigEndian32(bytes, at + 12), name);
      layout.bitsPerPixel = std::uint64_t(std::uint8_t(bytes[at + 16])) *
                            samplesPerPixel(std::uint8_t(bytes[at + 17]));
    } else if (type == "IDAT" && length == 0) {
      bytes.erase(at, 12);
      continue;
    } else if (type == "IDAT") {
      layout.dataBytes += length;
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  return layout;
}

// Deflate (a PNG's compression) turns one byte into at most 1032 (a 258-byte match in two
// bits): image data shorter than its pixels over that cannot decode. Refusing it before
// stb_image allocates for the declared size keeps a 100-byte file from costing 256 MiB.
void checkPngHoldsItsPixels(const PngLayout& png, int w, int h, const std::string& name) {
  constexpr std::uint64_t kDeflateMostBytesPerByte = 1032;
  // w and h are within kMaxImageSide here: no overflow.
  const std::uint64_t pixelBytes = png.bitsPerPixel * std::uint64_t(w) * std::uint64_t(h) / 8;
  if (png.dataBytes * kDeflateMostBytesPerByte >= pixelBytes) return;
  throw ImageError(name + ": corrupt PNG: " + std::to_string(png.dataBytes) +
                   " bytes of image data cannot hold " + std::to_string(w) + "x" +
                   std::to_string(h) + " pixels (" + std::to_string(pixelBytes) +
                   " bytes; deflate expands a byte to at most " +
                   std::to_string(kDeflateMostBytesPerByte) + ")");
}

// JPEG, BMP and TGA: stb_image allocates the declared pixels and fills them even from a file
// far too short (a 121-byte TGA declaring 8192 x 8192 took 3.8 s under ASan). None of them
// stores more than 512 pixels a byte (the densest: a progressive grey JPEG, one bit for the
// DC of each 8 x 8 block; TGA's RLE 64, BMP 8), so a file is refused that would need more.
void checkFileHoldsItsPixels(size_t fileBytes, long long w, long long h, const std::string& name) {
  constexpr long long kMostPixelsPerByte = 1024;  // twice the densest, for headers' sake
  if (w * h <= kMostPixelsPerByte * static_cast<long long>(fileBytes)) return;
  throw ImageError(name + ": corrupt image: " + std::to_string(fileBytes) + " bytes cannot hold " +
                   std::to_string(w) + "x" + std::to_string(h) +
                   " pixels (JPEG, BMP and TGA store at most 512 pixels a byte)");
}

std::string readImageFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ImageError(path.string() + ": no such image file");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw ImageError(path.string() + ": cannot read it (" + ec.message() + ")");
  if (size > kMaxImageFileBytes) {
    throw ImageError(path.string() + ": " + std::to_string(size) +
                     " bytes is over the limit for an image file (" +
                     std::to_string(kMaxImageFileBytes) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) {
    throw ImageError(path.string() + ": cannot read it");
  }
  return bytes;
}

}  // namespace

Image loadImage(const std::filesystem::path& path) {
  std::string bytes = readImageFile(path);
  const PngLayout png = checkPngChunks(bytes, path.string());
  if (!png.isPng) {  // before stbi_info reads a JPEG's Huffman tables
    checkJpegSegments(bytes, path.string(), [&](int w, int h) {
      checkImageSize(w, h, path.string());
      checkFileHoldsItsPixels(bytes.size(), w, h, path.string());
    });
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int size = static_cast<int>(bytes.size());  // kMaxImageFileBytes fits an int
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(data, size, &w, &h, &channels)) {
    throw ImageError(path.string() + ": not a readable image (" + stbi_failure_reason() + ")");
  }
  // stb_image reports a top-down BMP's height as negative, and its loader reads that many rows:
  // the limits apply to the magnitude (fuzz/corpus/png_reader/stb_slow_bmp_negative_height: a
  // 60-byte BMP of 514 x -262140 pixels passed them as a negative count, then took stb_image
  // over 25 s).
  const long long width = std::llabs(w), height = std::llabs(h);
  checkImageSize(width, height, path.string());
  if (stbi_is_16_bit_from_memory(data, size)) {
    throw ImageError(path.string() +
                     ": 16 bits per channel; only 8-bit images are read "
                     "(convert it, e.g. with convert -depth 8)");
  }
  if (png.isPng) {
    checkPngHoldsItsPixels(png, w, h, path.string());
  } else {
    checkFileHoldsItsPixels(bytes.size(), width, height, path.string());
  }
  stbi_uc* pixels = stbi_load_from_memory(data, size, &w, &h, &channels, 4);
  if (!pixels) {
    throw ImageError(path.string() + ": not a readable image (" + stbi_failure_reason() + ")");
  }
  Image img(w, h);
  std::copy(pixels, pixels + static_cast<size_t>(w) * h * 4, img.rgba.begin());
  stbi_image_free(pixels);
  return img;
}

std::string encodePng(const Image& image, const std::string& label) {
  if (image.empty() || image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw ImageError(label + ": refusing to write an empty or malformed image");
  }
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    throw ImageError(label + ": cannot encode the PNG (out of memory?)");
  }
  return png;
}

void writePngBytes(const std::filesystem::path& path, std::string_view png) {
  try {
    base::writeFileAtomic(path, png);
  } catch (const base::OutputError& e) {
    throw ImageError(e.what());
  }
}

void writePngAtomic(const std::filesystem::path& path, const Image& image) {
  writePngBytes(path, encodePng(image, path.string()));
}

void flipRows(Image& image) {
  const size_t stride = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height / 2; ++y) {
    std::swap_ranges(image.rgba.begin() + static_cast<long>(y * stride),
                     image.rgba.begin() + static_cast<long>((y + 1) * stride),
                     image.rgba.begin() + static_cast<long>((image.height - 1 - y) * stride));
  }
}

}  // namespace opensim::image
