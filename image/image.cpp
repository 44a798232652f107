#include "image/image.h"

#include <algorithm>
#include <system_error>

#include "base/output_file.h"

#define STB_IMAGE_IMPLEMENTATION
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

Image loadImage(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ImageError(path.string() + ": no such image file");
  }
  int w = 0, h = 0, channels = 0;
  if (!stbi_info(path.c_str(), &w, &h, &channels)) {
    throw ImageError(path.string() + ": not a readable image (" + stbi_failure_reason() + ")");
  }
  if (w > kMaxImageSide || h > kMaxImageSide || static_cast<long long>(w) * h > kMaxImagePixels) {
    throw ImageError(path.string() + ": " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels is over the limit (" + std::to_string(kMaxImageSide) +
                     " a side, 8192x8192 in all)");
  }
  if (stbi_is_16_bit(path.c_str())) {
    throw ImageError(path.string() +
                     ": 16 bits per channel; only 8-bit images are read "
                     "(convert it, e.g. with convert -depth 8)");
  }
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) {
    throw ImageError(path.string() + ": not a readable image (" + stbi_failure_reason() + ")");
  }
  Image img(w, h);
  std::copy(data, data + static_cast<size_t>(w) * h * 4, img.rgba.begin());
  stbi_image_free(data);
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
