#include "render/async_readback.h"

#include <string>

#include "render/error.h"
#include "render/gl.h"

namespace opensim::render {

bool AsyncReadback::supported() {
  return (GLEW_VERSION_4_4 || GLEW_ARB_buffer_storage) && (GLEW_VERSION_3_2 || GLEW_ARB_sync);
}

AsyncReadback::AsyncReadback(int width, int height, int slots)
    : width_(width),
      height_(height),
      bytes_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4),
      buffers_(static_cast<std::size_t>(slots), 0),
      fences_(static_cast<std::size_t>(slots), nullptr),
      mapped_(static_cast<std::size_t>(slots), nullptr) {
  if (!supported()) throw RenderError("asynchronous read-back needs GL 4.4 buffer storage");
  glGenBuffers(slots, buffers_.data());
  const GLbitfield flags = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
  for (std::size_t i = 0; i < buffers_.size(); ++i) {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[i]);
    glBufferStorage(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(bytes_), nullptr, flags);
    mapped_[i] = static_cast<const std::uint8_t*>(
        glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes_), flags));
    if (!mapped_[i]) {
      glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
      throw RenderError("asynchronous read-back: cannot map a " + std::to_string(bytes_) +
                        "-byte pixel buffer (GL error " + std::to_string(glGetError()) + ")");
    }
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

AsyncReadback::~AsyncReadback() {
  for (void* fence : fences_)
    if (fence) glDeleteSync(static_cast<GLsync>(fence));
  for (std::size_t i = 0; i < buffers_.size(); ++i) {
    if (!mapped_[i]) continue;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[i]);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glDeleteBuffers(static_cast<GLsizei>(buffers_.size()), buffers_.data());
}

void AsyncReadback::start(int slot) {
  const auto i = static_cast<std::size_t>(slot);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[i]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  if (fences_[i]) glDeleteSync(static_cast<GLsync>(fences_[i]));
  fences_[i] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();  // the rasterizers start now, not at the next wait
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw RenderError("OpenGL reported error " + std::to_string(error) + " reading the frame back");
  }
}

const std::uint8_t* AsyncReadback::wait(int slot) {
  const auto i = static_cast<std::size_t>(slot);
  if (auto fence = static_cast<GLsync>(fences_[i])) {
    for (;;) {
      const GLenum status = glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000);
      if (status == GL_ALREADY_SIGNALED || status == GL_CONDITION_SATISFIED) break;
      if (status == GL_WAIT_FAILED)
        throw RenderError("asynchronous read-back: waiting for the frame failed");
    }
    glDeleteSync(fence);
    fences_[i] = nullptr;
  }
  return mapped_[i];
}

}  // namespace opensim::render
