#include "render/texture.h"

#include <atomic>
#include <utility>

#include "render/gl.h"

namespace opensim::render {
namespace {
std::atomic<std::uint64_t> nextSerial{1};
}  // namespace

Texture::Texture(const image::Image& pixels, bool srgb)
    : width_(pixels.width), height_(pixels.height), serial_(nextSerial++) {
  if (pixels.empty() ||
      pixels.rgba.size() != static_cast<size_t>(pixels.width) * pixels.height * 4) {
    throw RenderError("texture: image of " + std::to_string(pixels.width) + "x" +
                      std::to_string(pixels.height) + " pixels is empty or malformed");
  }
  glGenTextures(1, &name_);
  glBindTexture(GL_TEXTURE_2D, name_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Image rows are top-down, so t = 0 is the picture's top row here; the shaders sample at
  // t = 1 - v so that uv (0, 0) is the bottom-left as in mesh files (see MeshData).
  glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, pixels.width, pixels.height, 0,
               GL_RGBA, GL_UNSIGNED_BYTE, pixels.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
}

Texture Texture::fromFile(const std::filesystem::path& file, bool srgb) {
  image::Image pixels;
  try {
    pixels = image::loadImage(file);
  } catch (const image::ImageError& e) {
    throw RenderError(std::string("texture ") + e.what());
  }
  GLint largest = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
  if (largest > 0 && (pixels.width > largest || pixels.height > largest)) {
    throw RenderError("texture " + file.string() + ": " + std::to_string(pixels.width) + "x" +
                      std::to_string(pixels.height) +
                      " pixels is larger than this OpenGL allows (" + std::to_string(largest) +
                      " a side)");
  }
  try {
    return Texture(pixels, srgb);
  } catch (const RenderError& e) {
    throw RenderError("texture " + file.string() + ": " + e.what());
  }
}

Texture::~Texture() {
  if (name_) glDeleteTextures(1, &name_);
}

Texture::Texture(Texture&& other) noexcept
    : name_(std::exchange(other.name_, 0)),
      width_(other.width_),
      height_(other.height_),
      serial_(std::exchange(other.serial_, 0)) {}

Texture& Texture::operator=(Texture&& other) noexcept {
  if (this != &other) {
    if (name_) glDeleteTextures(1, &name_);
    name_ = std::exchange(other.name_, 0);
    width_ = other.width_;
    height_ = other.height_;
    serial_ = std::exchange(other.serial_, 0);
  }
  return *this;
}

}  // namespace opensim::render
