// The stages after drawing, overlapped with drawing the next frames. submit() replaces
// Renderer::finishFrame at the end of a frame: it starts an asynchronous read-back
// (render/async_readback.h) and returns, so the caller simulates and draws frame n+1 while
// llvmpipe still rasterizes frame n. As each read completes, a worker thread copies its rows
// (flipped top-down) into a recycled image and hands it to the MP4 writer, whose own thread
// converts it to YUV and encodes it; frames asked as stills are written as PNG by a second
// worker. Frames come out in order, byte for byte what finishFrame would have read. Queues
// are bounded: a slow encoder holds the caller back instead of filling memory.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "image/png_text.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"

namespace opensim::render {

class FramePipeline {
 public:
  // `video` may be null (stills only); it and `renderer` must outlive the pipeline. Stills
  // carry `pngText`. `inFlight` frames may be read back at once (at least 2).
  FramePipeline(Renderer& renderer, Mp4Writer* video, std::vector<image::TextChunk> pngText,
                int inFlight = 3);
  // Without finish() (an error or an interrupt unwinding): frames not yet handed to the
  // video are dropped, stills of frames already drawn are still written, threads joined.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Ends the frame being drawn (Renderer::resolveFrame) and queues it: to the video, and as
  // a PNG at `still` unless empty. Rethrows an error a worker met (a PNG that could not be
  // written, the encoder's).
  void submit(const std::filesystem::path& still = {});
  // Waits until every frame is in the video's queue and every still is written; rethrows.
  void finish();
  // Stills written since the last call, in order (for a verbose log on the caller's thread).
  std::vector<std::filesystem::path> takeWritten();
  // Whether read-back is asynchronous (GL 4.4 buffer storage); else submit reads at once.
  bool asynchronous() const;
  // Where submit() spent the caller's time, in seconds: queueing reads (the MSAA resolve and
  // glReadPixels into a buffer), waiting for reads to complete, and waiting for the worker to
  // free a buffer (high when conversion or encoding is the slowest stage).
  struct Waits {
    double start = 0, read = 0, worker = 0;
  };
  Waits waits() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace opensim::render
