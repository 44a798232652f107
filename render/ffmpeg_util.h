// Internal: one video stream encoded with libavcodec into an MP4 with libavformat.
// Not thread-safe: Mp4Writer drives it from its encoder thread.
#pragma once

#include <atomic>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "image/image.h"
#include "render/mp4_writer.h"

struct AVCodec;
struct AVCodecContext;
struct AVFormatContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
struct SwsContext;

namespace opensim::render {

// "Error text (code)" for an FFmpeg return value.
std::string ffmpegError(int code);

class VideoEncoder {
 public:
  VideoEncoder() = default;
  ~VideoEncoder() { close(); }
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Opens `file` for writing; `label` names the video in errors. Throws RenderError.
  void open(const std::filesystem::path& file, const std::string& label, int width, int height,
            const VideoOptions& options);
  void encode(const image::Image& rgba);  // RGBA -> yuv420p (BT.709, limited range), encode
  void finish();                          // flush, write the trailer, close the file
  void close();                           // release everything (idempotent)
  const std::string& name() const { return encoderName_; }

 private:
  // A finished GOP's encoder, flushed on a thread of its own while the next GOP's encoder
  // takes frames (a flush encodes every frame still in x264's lookahead: without the overlap
  // the frames behind it wait). Its packets are written, in order, before the next GOP's.
  struct Retiring {
    AVCodecContext* codec = nullptr;
    long long gopStart = 0;
    std::vector<AVPacket*> packets;
    std::exception_ptr error;
    std::atomic<bool> done{false};
    std::thread thread;
  };

  void drainPackets();
  void writePacket(AVPacket* packet, long long gopStart);
  void openCodec();     // codec_ from options_, a fresh encoder
  void restartCodec();  // codec_ retired (flushed beside the next GOP), a fresh one opened
  // Waits for the retiring encoder (unless `onlyIfDone` and it is still flushing), writes its
  // packets and then the ones the next GOP made meanwhile; rethrows its error.
  void settleRetiring(bool onlyIfDone);
  void dropRetiring();  // joins it and frees what it holds, writing nothing
  [[noreturn]] void fail(const std::string& what, int code) const;

  std::string label_, encoderName_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  SwsContext* sws_ = nullptr;
  AVFrame* yuv_ = nullptr;
  AVPacket* packet_ = nullptr;
  long long nextPts_ = 0;
  // Each GOP's encoder sees pts from 0; its packets are moved by gopStart_ in the file.
  long long gopStart_ = 0;
  int gopFrames_ = 0;
  VideoOptions options_;
  const AVCodec* codecType_ = nullptr;
  std::unique_ptr<Retiring> retiring_;
  std::vector<AVPacket*> held_;  // this GOP's packets while the previous one still flushes
  bool fileOpen_ = false, headerWritten_ = false;
};

}  // namespace opensim::render
