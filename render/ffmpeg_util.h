// Internal: one video stream encoded with libavcodec into an MP4 with libavformat.
// Not thread-safe: Mp4Writer drives it from its encoder thread.
#pragma once

#include <filesystem>
#include <string>

#include "image/image.h"
#include "render/mp4_writer.h"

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
  void drainPackets();
  [[noreturn]] void fail(const std::string& what, int code) const;

  std::string label_, encoderName_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  SwsContext* sws_ = nullptr;
  AVFrame* yuv_ = nullptr;
  AVPacket* packet_ = nullptr;
  long long nextPts_ = 0;
  bool fileOpen_ = false, headerWritten_ = false;
};

}  // namespace opensim::render
