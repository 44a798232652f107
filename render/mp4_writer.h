// H.264 MP4 (yuv420p, BT.709, moov atom first for streaming) through FFmpeg's libraries,
// in-process. Colour conversion and encoding run on a background thread fed by a bounded
// queue, so they overlap with drawing the next frames.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "image/image.h"
#include "render/error.h"

namespace opensim::render {

struct VideoOptions {
  int fps = 30;
  int crf = 20;                     // x264 constant rate factor (lower = better, 0..51)
  std::string preset = "veryfast";  // x264 preset
  std::string encoder = "libx264";  // if unavailable: another H.264 encoder, then mpeg4,
                                    // with a warning on stderr
  int queueFrames = 3;              // frames buffered between the caller and the encoder
  int encoderThreads = 0;           // 0 = the encoder's own choice
  // Frames per closed GOP (0: fps, one second). Each GOP is encoded by a fresh encoder,
  // so its bytes depend only on its own frames and these options: a
  // render split at GOP boundaries (`opensim render --frames A:B`) and joined again
  // (`opensim concat`) is the same video as one made in one go.
  int gopFrames = 0;
  std::string comment;  // the MP4's `comment` metadata (the run's parameters)
};

// Frame i of a video is at time i / fps: animation time comes from the frame number,
// never from the wall clock, so the same input gives the same frames.
inline double frameTime(int frameIndex, int fps) {
  return static_cast<double>(frameIndex) / fps;
}

// For a program that writes videos, called once at its start: freed memory stays in the
// heap (glibc's mmap and trim thresholds raised to the most it allows). Every GOP is a fresh
// x264 encoder whose frame buffers, tens of megabytes, are freed and allocated again each
// second; at glibc's defaults they went back to the kernel and came back as new pages,
// faulted in and zeroed (measured: a tenth of a render's CPU).
void keepFreedMemoryForEncoders();

class Mp4Writer {
 public:
  // Opens a unique temporary beside finalPath (base::OutputFile: O_EXCL, no-follow, so two
  // renders into one folder never share it); throws RenderError naming the path if the
  // folder cannot be written or finalPath is not a regular file, or the size if it is not
  // positive and even (yuv420p).
  Mp4Writer(std::filesystem::path finalPath, int width, int height, VideoOptions options = {});
  // Queues a frame (top-down RGBA8 of the writer's size); blocks while the queue is full.
  // Rethrows an error the encoder thread met.
  void addFrame(image::Image frame);
  // A frame the encoder is done with (pixels stale), to fill and add again; an empty image
  // when none is free yet. Saves a large allocation per frame:
  //   image::Image frame = writer.recycledFrame();
  //   renderer.finishFrame(frame);
  //   writer.addFrame(std::move(frame));
  image::Image recycledFrame();
  // Encodes what is queued, flushes, writes the index (moov first), fsyncs and renames the
  // temporary to finalPath. Throws if no frame was added (and then leaves nothing behind).
  void finish();
  // Without finish() (an exception or an interrupt unwound past it), the temporary is
  // removed and a previous video under finalPath stays as it was: a file under finalPath is
  // always complete.
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  int framesWritten() const;  // frames added so far
  // Wall time the encoder thread spent converting and encoding, and that addFrame spent
  // waiting for room in the queue (high when encoding is the bottleneck).
  double encodeSeconds() const;
  double blockedSeconds() const;
  std::string encoderName() const;
  const std::filesystem::path& finalPath() const;
  std::filesystem::path partialPath() const;  // the temporary being written

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace opensim::render
