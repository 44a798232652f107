// Asynchronous read-back of finished frames through pixel-pack buffers (PBOs): start() queues
// the copy of the bound read framebuffer into a buffer and returns while the GL (llvmpipe's
// rasterizer threads) is still drawing; wait() blocks until that copy is done. The buffers
// stay mapped (ARB_buffer_storage, persistent and coherent), so once wait() returned, any
// thread may read a slot's bytes until the slot is started again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace opensim::render {

class AsyncReadback {
 public:
  // `slots` buffers of width x height RGBA8. Must be made with the context current, on the
  // thread that calls start() and wait(). Throws RenderError if GL cannot map them.
  AsyncReadback(int width, int height, int slots);
  ~AsyncReadback();
  AsyncReadback(const AsyncReadback&) = delete;
  AsyncReadback& operator=(const AsyncReadback&) = delete;

  // Whether this GL has what persistent read-back needs (GL 4.4 or ARB_buffer_storage, and
  // fences); without it the caller reads synchronously.
  static bool supported();

  int slots() const { return static_cast<int>(buffers_.size()); }
  // Queues the copy of GL_READ_FRAMEBUFFER into `slot` and flushes, so drawing proceeds.
  void start(int slot);
  // Blocks until slot's copy is complete; then its rows (bottom-up, as GL stores them).
  const std::uint8_t* wait(int slot);
  std::size_t bytes() const { return bytes_; }

 private:
  int width_, height_;
  std::size_t bytes_;
  std::vector<unsigned> buffers_;
  std::vector<void*> fences_;  // GLsync of the pending copy per slot, or null
  std::vector<const std::uint8_t*> mapped_;
};

}  // namespace opensim::render
