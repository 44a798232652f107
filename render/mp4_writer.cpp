#include "render/mp4_writer.h"

#include <malloc.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "base/output_file.h"
#include "render/ffmpeg_util.h"

namespace opensim::render {

void keepFreedMemoryForEncoders() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

struct Mp4Writer::Impl {
  std::filesystem::path finalPath;
  std::optional<base::OutputFile> output;  // the unique temporary the encoder writes
  int width = 0, height = 0;
  VideoOptions options;
  VideoEncoder encoder;

  std::mutex mutex;
  std::condition_variable queueChanged;
  std::deque<image::Image> queue;
  std::vector<image::Image> spare;  // encoded frames, handed back by recycledFrame()
  bool closing = false, finished = false;
  std::exception_ptr encoderError;
  int framesAdded = 0;
  double encodeSeconds = 0, blockedSeconds = 0;  // guarded by mutex
  std::thread worker;

  void encodeLoop() {
    for (;;) {
      image::Image frame;
      {
        std::unique_lock lock(mutex);
        queueChanged.wait(lock, [&] { return closing || !queue.empty(); });
        if (queue.empty()) return;  // closing and drained
        frame = std::move(queue.front());
        queue.pop_front();
      }
      queueChanged.notify_all();  // room for the producer
      try {
        const auto start = std::chrono::steady_clock::now();
        encoder.encode(frame);
        const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
        std::lock_guard lock(mutex);
        encodeSeconds += spent.count();
        if (spare.size() < 4) spare.push_back(std::move(frame));
      } catch (...) {
        std::lock_guard lock(mutex);
        encoderError = std::current_exception();
        queue.clear();
        closing = true;
        queueChanged.notify_all();
        return;
      }
    }
  }

  void stopWorker() {
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    queueChanged.notify_all();
    if (worker.joinable()) worker.join();
  }

  void rethrowEncoderError() {
    std::lock_guard lock(mutex);
    if (encoderError) std::rethrow_exception(encoderError);
  }
};

Mp4Writer::Mp4Writer(std::filesystem::path finalPath, int width, int height, VideoOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.finalPath = std::move(finalPath);
  s.width = width;
  s.height = height;
  s.options = options;
  const std::filesystem::path folder =
      s.finalPath.has_parent_path() ? s.finalPath.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw RenderError("MP4 " + s.finalPath.string() + ": output folder " + folder.string() +
                      " does not exist or is not a folder");
  }
  try {
    s.output.emplace(s.finalPath);
    s.encoder.open(s.output->temporaryPath(), s.finalPath.string(), width, height, options);
  } catch (const base::OutputError& e) {
    throw RenderError("MP4 " + std::string(e.what()));
  } catch (...) {
    s.encoder.close();
    s.output.reset();
    throw;
  }
  s.worker = std::thread([&s] { s.encodeLoop(); });
}

Mp4Writer::~Mp4Writer() {
  Impl& s = *impl_;
  if (s.finished) return;
  s.stopWorker();
  s.encoder.close();
  s.output.reset();  // removes the temporary: never a half file, the old video untouched
}

void Mp4Writer::addFrame(image::Image frame) {
  Impl& s = *impl_;
  if (s.finished) throw RenderError("MP4 " + s.finalPath.string() + ": addFrame after finish()");
  if (frame.width != s.width || frame.height != s.height ||
      frame.rgba.size() != static_cast<size_t>(s.width) * s.height * 4) {
    throw RenderError("MP4 " + s.finalPath.string() + ": frame " + std::to_string(s.framesAdded) +
                      " is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      ", expected " + std::to_string(s.width) + "x" + std::to_string(s.height));
  }
  {
    std::unique_lock lock(s.mutex);
    const auto start = std::chrono::steady_clock::now();
    s.queueChanged.wait(lock, [&] {
      return s.encoderError ||
             s.queue.size() < static_cast<size_t>(std::max(1, s.options.queueFrames));
    });
    s.blockedSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s.encoderError) std::rethrow_exception(s.encoderError);
    s.queue.push_back(std::move(frame));
    ++s.framesAdded;
  }
  s.queueChanged.notify_all();
}

image::Image Mp4Writer::recycledFrame() {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  if (s.spare.empty()) return {};
  image::Image frame = std::move(s.spare.back());
  s.spare.pop_back();
  return frame;
}

void Mp4Writer::finish() {
  Impl& s = *impl_;
  if (s.finished) return;
  s.stopWorker();
  s.rethrowEncoderError();
  if (s.framesAdded == 0) {
    s.encoder.close();
    s.output.reset();
    throw RenderError("MP4 " + s.finalPath.string() + ": no frames were added; nothing is written");
  }
  s.encoder.finish();  // flush, trailer (moves the moov atom to the front), close
  try {
    s.output->commit();  // fsync, rename over the old video
  } catch (const base::OutputError& e) {
    throw RenderError("MP4 " + std::string(e.what()));
  }
  s.finished = true;
}

int Mp4Writer::framesWritten() const {
  return impl_->framesAdded;
}
double Mp4Writer::encodeSeconds() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->encodeSeconds;
}
double Mp4Writer::blockedSeconds() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->blockedSeconds;
}
std::string Mp4Writer::encoderName() const {
  return impl_->encoder.name();
}
const std::filesystem::path& Mp4Writer::finalPath() const {
  return impl_->finalPath;
}
std::filesystem::path Mp4Writer::partialPath() const {
  return impl_->output ? impl_->output->temporaryPath() : std::filesystem::path();
}

}  // namespace opensim::render
