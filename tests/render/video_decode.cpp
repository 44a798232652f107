#include "tests/render/video_decode.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace opensim::render::testing {

DecodedVideo decodeVideo(const std::filesystem::path& file) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) {
    throw std::runtime_error(file.string() + ": libavformat cannot open it");
  }
  avformat_find_stream_info(format, nullptr);
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0) throw std::runtime_error(file.string() + ": no video stream");
  AVStream* stream = format->streams[index];
  AVCodecContext* decoder = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(decoder, stream->codecpar);
  avcodec_open2(decoder, codec, nullptr);

  DecodedVideo video;
  video.codecName = codec->name;
  video.width = stream->codecpar->width;
  video.height = stream->codecpar->height;
  const char* pixFmt = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  video.pixelFormat = pixFmt ? pixFmt : "";
  video.frameRate = av_q2d(stream->avg_frame_rate);
  video.durationSeconds = static_cast<double>(format->duration) / AV_TIME_BASE;

  SwsContext* sws = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(decoder, frame) == 0) {
      if (!sws) {
        sws = sws_getContext(frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                             frame->width, frame->height, AV_PIX_FMT_RGBA,
                             SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr,
                             nullptr);
        const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(sws, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
      }
      image::Image rgba(frame->width, frame->height);
      std::uint8_t* dst[1] = {rgba.rgba.data()};
      const int dstStride[1] = {frame->width * 4};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dstStride);
      video.frames.push_back(std::move(rgba));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(decoder, packet);
      receive();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(decoder, nullptr);
  receive();
  sws_freeContext(sws);
  av_packet_free(&packet);
  av_frame_free(&frame);
  avcodec_free_context(&decoder);
  avformat_close_input(&format);
  return video;
}

double psnr(const image::Image& a, const image::Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("psnr: sizes differ");
  double sum = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = static_cast<double>(a.rgba[i]) - b.rgba[i];
    sum += d * d;
  }
  const double mse = sum / (static_cast<double>(a.width) * a.height * 3);
  if (mse == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(255.0 * 255.0 / mse);
}

std::vector<std::string> topLevelBoxes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> boxes;
  for (;;) {
    unsigned char header[8];
    if (!in.read(reinterpret_cast<char*>(header), 8)) break;
    std::uint64_t size =
        (std::uint64_t{header[0]} << 24) | (header[1] << 16) | (header[2] << 8) | header[3];
    boxes.emplace_back(reinterpret_cast<char*>(header + 4), 4);
    std::uint64_t headerSize = 8;
    if (size == 1) {  // 64-bit size follows
      unsigned char large[8];
      if (!in.read(reinterpret_cast<char*>(large), 8)) break;
      size = 0;
      for (unsigned char byte : large) size = (size << 8) | byte;
      headerSize = 16;
    }
    if (size == 0) break;  // extends to the end of the file
    in.seekg(static_cast<std::streamoff>(size - headerSize), std::ios::cur);
  }
  return boxes;
}

}  // namespace opensim::render::testing
