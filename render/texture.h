// A 2D GL texture with mipmaps (trilinear filtering, repeat wrap). Needs a current context.
#pragma once

#include <cstdint>
#include <filesystem>

#include "image/image.h"
#include "render/error.h"

namespace opensim::render {

class Texture {
 public:
  // srgb = true for colour pictures (decoded to linear when sampled, so lighting and
  // filtering happen in linear light); false for data such as masks.
  explicit Texture(const image::Image& pixels, bool srgb = true);
  // Loads a PNG or JPEG; throws RenderError naming the file if it is missing or corrupt.
  static Texture fromFile(const std::filesystem::path& file, bool srgb = true);
  ~Texture();
  Texture(Texture&& other) noexcept;
  Texture& operator=(Texture&& other) noexcept;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  unsigned glName() const { return name_; }
  // Unique to this texture in the process (GL names are reused after a delete): the key of
  // what is cached about it, such as the splatter's copy of its mip levels.
  std::uint64_t serial() const { return serial_; }

 private:
  unsigned name_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::uint64_t serial_ = 0;
};

}  // namespace opensim::render
