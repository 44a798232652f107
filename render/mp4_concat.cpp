#include "render/mp4_concat.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>

#include "base/output_file.h"
#include "render/error.h"
#include "render/ffmpeg_util.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
}

namespace opensim::render {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what, int code = 0) {
  throw RenderError("concat: " + file.string() + ": " + what +
                    (code < 0 ? ": " + ffmpegError(code) : std::string()));
}

struct Input {
  AVFormatContext* format = nullptr;
  ~Input() { avformat_close_input(&format); }
};

struct Output {
  AVFormatContext* format = nullptr;
  bool open = false;
  ~Output() {
    if (format && open) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

// The video stream's index, or a RenderError.
int videoStream(const std::filesystem::path& file, AVFormatContext* format) {
  for (unsigned i = 0; i < format->nb_streams; ++i)
    if (format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) return int(i);
  fail(file, "no video stream");
}

// The same encoded video: codec, size, pixel format, frame rate and headers.
void checkFits(const std::filesystem::path& file, const AVStream* first, const AVStream* s) {
  const AVCodecParameters *a = first->codecpar, *b = s->codecpar;
  if (a->codec_id != b->codec_id || a->width != b->width || a->height != b->height ||
      a->format != b->format) {
    fail(file, std::string("is ") + avcodec_get_name(b->codec_id) + " " + std::to_string(b->width) +
                   "x" + std::to_string(b->height) + ", the first is " +
                   avcodec_get_name(a->codec_id) + " " + std::to_string(a->width) + "x" +
                   std::to_string(a->height));
  }
  if (av_cmp_q(first->avg_frame_rate, s->avg_frame_rate) != 0 ||
      av_cmp_q(first->time_base, s->time_base) != 0)
    fail(file, "another frame rate or time base than the first video");
  if (a->extradata_size != b->extradata_size ||
      (a->extradata_size > 0 && std::memcmp(a->extradata, b->extradata, size_t(a->extradata_size))))
    fail(file, "other encoder headers than the first video (other encoder settings?)");
}

}  // namespace

int concatMp4(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs,
              const std::string& comment) {
  if (inputs.empty()) throw RenderError("concat: no videos to join");
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);  // as the encoder
  base::OutputFile file(out);
  Output output;
  int rc =
      avformat_alloc_output_context2(&output.format, nullptr, "mp4", file.temporaryPath().c_str());
  if (rc < 0) fail(out, "cannot set up the MP4 muxer", rc);
  AVStream* stream = nullptr;
  std::optional<Input> firstInput;
  const AVStream* first = nullptr;
  AVPacket* packet = av_packet_alloc();
  std::unique_ptr<AVPacket, void (*)(AVPacket*)> packetOwner(
      packet, [](AVPacket* p) { av_packet_free(&p); });
  std::int64_t offset = 0;  // in the inputs' time base: where the next video starts
  int frames = 0;
  for (const auto& name : inputs) {
    Input in;
    rc = avformat_open_input(&in.format, name.c_str(), nullptr, nullptr);
    if (rc < 0) fail(name, "cannot be opened", rc);
    rc = avformat_find_stream_info(in.format, nullptr);
    if (rc < 0) fail(name, "cannot be read", rc);
    const int index = videoStream(name, in.format);
    const AVStream* s = in.format->streams[index];
    if (!first) {
      stream = avformat_new_stream(output.format, nullptr);
      if (!stream) fail(out, "cannot add a video stream", AVERROR(ENOMEM));
      rc = avcodec_parameters_copy(stream->codecpar, s->codecpar);
      if (rc < 0) fail(out, "cannot copy the stream parameters", rc);
      stream->codecpar->codec_tag = 0;
      stream->time_base = s->time_base;
      stream->avg_frame_rate = s->avg_frame_rate;
      if (!comment.empty()) av_dict_set(&output.format->metadata, "comment", comment.c_str(), 0);
      rc = avio_open(&output.format->pb, file.temporaryPath().c_str(), AVIO_FLAG_WRITE);
      if (rc < 0) fail(out, "cannot be written", rc);
      output.open = true;
      AVDictionary* options = nullptr;
      av_dict_set(&options, "movflags", "+faststart", 0);
      rc = avformat_write_header(output.format, &options);
      av_dict_free(&options);
      if (rc < 0) fail(out, "cannot write the MP4 header", rc);
      firstInput.emplace();
      std::swap(firstInput->format, in.format);  // kept open: `first` points into it
      first = firstInput->format->streams[index];
      s = first;
    } else {
      checkFits(name, first, s);
    }
    AVFormatContext* format = firstInput && first == s ? firstInput->format : in.format;
    std::optional<std::int64_t> start;
    std::int64_t end = 0;
    while ((rc = av_read_frame(format, packet)) >= 0) {
      if (packet->stream_index != index) {
        av_packet_unref(packet);
        continue;
      }
      if (!start) {
        if (!(packet->flags & AV_PKT_FLAG_KEY)) fail(name, "does not start with a keyframe");
        start = packet->pts;  // the keyframe's: a closed GOP shows nothing before it
      }
      end = std::max(end, packet->pts + packet->duration - *start);
      packet->pts += offset - *start;
      packet->dts += offset - *start;
      av_packet_rescale_ts(packet, s->time_base, stream->time_base);
      packet->stream_index = stream->index;
      packet->pos = -1;
      ++frames;
      rc = av_interleaved_write_frame(output.format, packet);
      if (rc < 0) fail(out, "cannot write (disk full?)", rc);
    }
    if (rc != AVERROR_EOF) fail(name, "cannot be read to the end", rc);
    if (!start) fail(name, "holds no video frames");
    offset += end;
  }
  rc = av_write_trailer(output.format);
  if (rc < 0) fail(out, "cannot write the MP4 index", rc);
  rc = avio_closep(&output.format->pb);
  output.open = false;
  if (rc < 0) fail(out, "cannot be closed", rc);
  try {
    file.commit();
  } catch (const base::OutputError& e) {
    throw RenderError("concat: " + std::string(e.what()));
  }
  return frames;
}

}  // namespace opensim::render
