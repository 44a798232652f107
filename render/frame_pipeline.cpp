#include "render/frame_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "render/async_readback.h"
#include "render/gl.h"

namespace opensim::render {
namespace {

// One thread running jobs in order from a bounded queue. The first error stops it; post()
// and drain() rethrow it on the caller's thread.
class Worker {
 public:
  explicit Worker(std::size_t capacity) : capacity_(capacity), thread_([this] { run(); }) {}
  ~Worker() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  void post(std::function<void()> job) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || jobs_.size() < capacity_; });
    if (error_) std::rethrow_exception(error_);
    jobs_.push_back(std::move(job));
    changed_.notify_all();
  }
  void drain() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || (jobs_.empty() && !busy_); });
    if (error_) std::rethrow_exception(error_);
  }
  void rethrow() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return closing_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // closing and drained
      std::function<void()> job = std::move(jobs_.front());
      jobs_.pop_front();
      busy_ = true;
      changed_.notify_all();
      lock.unlock();
      std::exception_ptr error;
      try {
        job();
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      busy_ = false;
      if (error && !error_) {
        error_ = error;
        jobs_.clear();
      }
      changed_.notify_all();
    }
  }

  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool busy_ = false, closing_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once the rest is built
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void copyFlipped(const std::uint8_t* bottomUp, image::Image& out, int w, int h) {
  out.width = w;
  out.height = h;
  const std::size_t stride = static_cast<std::size_t>(w) * 4;
  out.rgba.resize(stride * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    std::memcpy(out.rgba.data() + stride * static_cast<std::size_t>(h - 1 - y),
                bottomUp + stride * static_cast<std::size_t>(y), stride);
}

}  // namespace

struct FramePipeline::Impl {
  Renderer& renderer;
  Mp4Writer* video;
  std::vector<image::TextChunk> pngText;
  int width, height;
  std::optional<AsyncReadback> readback;  // null: this GL reads synchronously

  // A frame between submit() and the converter: its slot and where its still goes.
  struct Pending {
    int slot;
    std::filesystem::path still;
  };
  std::deque<Pending> reading;  // started, not yet waited for (main thread only)
  int nextSlot = 0;
  std::mutex slotMutex;
  std::condition_variable slotFreed;
  std::vector<bool> slotBusy;             // being copied by the converter
  std::atomic<bool> discardVideo{false};  // unwinding: the video is being thrown away

  Waits waits;  // main thread only
  // With MSAA the frame is resolved into its own framebuffer, which the next frame's drawing
  // does not touch: it is read at the next submit, so its rasterizing (llvmpipe reads
  // synchronously) overlaps the next frame's simulation and drawing.
  int deferRead = -1;  // unknown until the first frame; then 0 or 1
  bool resolvedUnread = false;
  std::filesystem::path resolvedStill;
  GLint resolveFbo = 0;
  std::mutex writtenMutex;
  std::vector<std::filesystem::path> written;

  Worker stills{8};     // PNG encoding and writing
  Worker converter{2};  // rows flipped into an image, handed on (declared last: joined first)

  Impl(Renderer& r, Mp4Writer* v, std::vector<image::TextChunk> text, int inFlight)
      : renderer(r), video(v), pngText(std::move(text)), width(r.width()), height(r.height()) {
    if (AsyncReadback::supported()) {
      readback.emplace(width, height, std::max(2, inFlight));
      slotBusy.assign(static_cast<std::size_t>(readback->slots()), false);
    }
  }

  image::Image freshImage() { return video ? video->recycledFrame() : image::Image{}; }

  // On the converter: the frame in `img` goes to the still writer and the video.
  void deliver(image::Image img, const std::filesystem::path& still) {
    if (!still.empty()) {
      auto copy = std::make_shared<image::Image>(img);
      stills.post([this, copy, still] {
        image::writePngWithText(still, *copy, pngText);
        std::lock_guard lock(writtenMutex);
        written.push_back(still);
      });
    }
    if (video && !discardVideo) video->addFrame(std::move(img));
  }

  // Main thread: waits for the oldest read and hands its bytes to the converter.
  void handOnOldest() {
    Pending p = reading.front();
    reading.pop_front();
    const auto started = std::chrono::steady_clock::now();
    const std::uint8_t* bytes = readback->wait(p.slot);
    waits.read += secondsSince(started);
    {
      std::lock_guard lock(slotMutex);
      slotBusy[static_cast<std::size_t>(p.slot)] = true;
    }
    converter.post([this, bytes, p] {
      image::Image img = freshImage();
      copyFlipped(bytes, img, width, height);
      {
        std::lock_guard lock(slotMutex);
        slotBusy[static_cast<std::size_t>(p.slot)] = false;
      }
      slotFreed.notify_all();
      deliver(std::move(img), p.still);
    });
  }

  // Starts the read of the bound read framebuffer (or of the resolved frame left unread) into
  // the next slot, once the converter has freed it.
  void startRead(const std::filesystem::path& still) {
    const int slot = nextSlot;
    nextSlot = (nextSlot + 1) % readback->slots();
    const auto started = std::chrono::steady_clock::now();
    waitForSlot(slot);
    const auto freed = std::chrono::steady_clock::now();
    GLint current = 0;
    if (resolvedUnread) {
      glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &current);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(resolveFbo));
    }
    readback->start(slot);
    if (resolvedUnread) glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(current));
    resolvedUnread = false;
    waits.worker += std::chrono::duration<double>(freed - started).count();
    waits.start += secondsSince(freed);
    // The previous reads are complete or nearly: hand them on, keeping this one in flight.
    while (!reading.empty()) handOnOldest();
    reading.push_back({slot, still});
  }

  void readResolved() {
    if (resolvedUnread) startRead(resolvedStill);
  }

  void waitForSlot(int slot) {
    std::unique_lock lock(slotMutex);
    while (slotBusy[static_cast<std::size_t>(slot)]) {
      // The converter may have stopped on an error: it never frees the slot then.
      lock.unlock();
      converter.rethrow();
      lock.lock();
      slotFreed.wait_for(lock, std::chrono::milliseconds(50),
                         [&] { return !slotBusy[static_cast<std::size_t>(slot)]; });
    }
  }
};

FramePipeline::FramePipeline(Renderer& renderer, Mp4Writer* video,
                             std::vector<image::TextChunk> pngText, int inFlight)
    : impl_(std::make_unique<Impl>(renderer, video, std::move(pngText), inFlight)) {}

FramePipeline::~FramePipeline() {
  Impl& s = *impl_;
  // The video is being discarded; stills of frames already drawn are written as before.
  s.discardVideo = true;
  try {
    s.readResolved();
    while (!s.reading.empty()) {
      Impl::Pending p = s.reading.front();
      if (p.still.empty()) {
        s.reading.pop_front();
        continue;
      }
      const std::uint8_t* bytes = s.readback->wait(p.slot);
      s.reading.pop_front();
      image::Image img;
      copyFlipped(bytes, img, s.width, s.height);
      image::writePngWithText(p.still, img, s.pngText);
    }
    s.converter.drain();
    s.stills.drain();
  } catch (...) {
    // Unwinding already: the first error is the one reported.
  }
}

bool FramePipeline::asynchronous() const {
  return impl_->readback.has_value();
}

void FramePipeline::submit(const std::filesystem::path& still) {
  Impl& s = *impl_;
  s.converter.rethrow();
  s.stills.rethrow();
  if (!s.readback) {  // synchronous read-back; conversion and files still off this thread
    image::Image img = s.freshImage();
    s.renderer.finishFrame(img);
    s.converter.post([&s, img = std::make_shared<image::Image>(std::move(img)), still] {
      s.deliver(std::move(*img), still);
    });
    return;
  }
  if (s.deferRead < 0) {  // the frame's draw framebuffer is bound: is it multisampled?
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    s.deferRead = samples > 1 ? 1 : 0;
  }
  s.readResolved();  // the previous frame, before this one's resolve overwrites it
  const auto started = std::chrono::steady_clock::now();
  s.renderer.resolveFrame();
  s.waits.start += secondsSince(started);
  if (s.deferRead) {
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s.resolveFbo);
    glFlush();  // the rasterizers start on this frame now
    s.resolvedUnread = true;
    s.resolvedStill = still;
    return;
  }
  s.startRead(still);
}

void FramePipeline::finish() {
  Impl& s = *impl_;
  s.readResolved();
  while (!s.reading.empty()) s.handOnOldest();
  s.converter.drain();
  s.stills.drain();
}

FramePipeline::Waits FramePipeline::waits() const {
  return impl_->waits;
}

std::vector<std::filesystem::path> FramePipeline::takeWritten() {
  std::lock_guard lock(impl_->writtenMutex);
  return std::exchange(impl_->written, {});
}

}  // namespace opensim::render
