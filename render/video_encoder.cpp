#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "render/ffmpeg_util.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace opensim::render {
namespace {

// libx264 if present; otherwise another H.264 encoder, then MPEG-4 part 2 (still an MP4
// that common players open). The caller is warned whenever the asked encoder is not used.
const AVCodec* chooseEncoder(const std::string& wanted, const std::string& label) {
  if (const AVCodec* c = avcodec_find_encoder_by_name(wanted.c_str())) return c;
  const AVCodec* fallback = avcodec_find_encoder_by_name("libopenh264");
  if (!fallback) fallback = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!fallback) fallback = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (fallback) {
    std::fprintf(stderr, "opensim: warning: %s: video encoder '%s' is not available, using '%s'\n",
                 label.c_str(), wanted.c_str(), fallback->name);
  }
  return fallback;
}

}  // namespace

std::string ffmpegError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return std::string(text) + " (" + std::to_string(code) + ")";
}

void VideoEncoder::fail(const std::string& what, int code) const {
  throw RenderError("MP4 " + label_ + ": " + what + ": " + ffmpegError(code));
}

void VideoEncoder::open(const std::filesystem::path& file, const std::string& label, int width,
                        int height, const VideoOptions& options) {
  label_ = label;
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw RenderError("MP4 " + label + ": size " + std::to_string(width) + "x" +
                      std::to_string(height) +
                      " is not allowed: yuv420p needs a positive, even width and height");
  }
  if (options.fps <= 0 || options.fps > 1000) {
    throw RenderError("MP4 " + label + ": fps " + std::to_string(options.fps) +
                      ", expected 1..1000");
  }
  if (options.crf < 0 || options.crf > 51) {
    throw RenderError("MP4 " + label + ": crf " + std::to_string(options.crf) + ", expected 0..51");
  }
  // x264's banner and statistics are noise on a render's console; keep warnings and errors
  // (unless the program chose a level itself).
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);
  if (options.gopFrames < 0) {
    throw RenderError("MP4 " + label + ": gopFrames " + std::to_string(options.gopFrames) +
                      ", expected 0 (one second) or more");
  }
  codecType_ = chooseEncoder(options.encoder, label);
  if (!codecType_)
    throw RenderError("MP4 " + label + ": no H.264 or MPEG-4 video encoder available");
  encoderName_ = codecType_->name;
  options_ = options;
  gopFrames_ = options.gopFrames > 0 ? options.gopFrames : options.fps;
  nextPts_ = gopStart_ = 0;

  int rc = avformat_alloc_output_context2(&format_, nullptr, "mp4", file.c_str());
  if (rc < 0 || !format_) fail("cannot set up the MP4 muxer", rc);
  codec_ = avcodec_alloc_context3(codecType_);
  codec_->width = width;
  codec_->height = height;
  openCodec();

  stream_ = avformat_new_stream(format_, nullptr);
  if (!stream_) fail("cannot add a video stream", AVERROR(ENOMEM));
  stream_->time_base = codec_->time_base;
  stream_->avg_frame_rate = codec_->framerate;
  rc = avcodec_parameters_from_context(stream_->codecpar, codec_);
  if (rc < 0) fail("cannot copy the encoder parameters", rc);

  rc = avio_open(&format_->pb, file.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) fail("cannot create " + file.string() + " (is the folder writable?)", rc);
  fileOpen_ = true;
  if (!options.comment.empty())
    av_dict_set(&format_->metadata, "comment", options.comment.c_str(), 0);
  AVDictionary* muxerOptions = nullptr;
  av_dict_set(&muxerOptions, "movflags", "+faststart", 0);  // moov first: streams in browsers
  rc = avformat_write_header(format_, &muxerOptions);
  av_dict_free(&muxerOptions);
  if (rc < 0) fail("cannot write the MP4 header", rc);
  headerWritten_ = true;

  // RGBA (full range sRGB) -> limited-range BT.709 YUV, the tagging above.
  sws_ = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                        SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr,
                        nullptr);
  if (!sws_) fail("cannot set up the RGBA to yuv420p conversion", AVERROR(EINVAL));
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(sws_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);

  yuv_ = av_frame_alloc();
  packet_ = av_packet_alloc();
  yuv_->format = AV_PIX_FMT_YUV420P;
  yuv_->width = width;
  yuv_->height = height;
  rc = av_frame_get_buffer(yuv_, 0);
  if (rc < 0) fail("cannot allocate a video frame", rc);
}

void VideoEncoder::openCodec() {
  codec_->pix_fmt = AV_PIX_FMT_YUV420P;
  codec_->time_base = AVRational{1, options_.fps};
  codec_->framerate = AVRational{options_.fps, 1};
  codec_->gop_size = gopFrames_;  // every GOP starts with a keyframe of its own encoder
  codec_->thread_count = options_.encoderThreads;
  codec_->colorspace = AVCOL_SPC_BT709;
  codec_->color_primaries = AVCOL_PRI_BT709;
  codec_->color_trc = AVCOL_TRC_BT709;
  codec_->color_range = AVCOL_RANGE_MPEG;
  if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  codec_->flags |= AV_CODEC_FLAG_CLOSED_GOP;
  if (encoderName_ == "libx264") {
    av_opt_set(codec_->priv_data, "preset", options_.preset.c_str(), 0);
    av_opt_set(codec_->priv_data, "crf", std::to_string(options_.crf).c_str(), 0);
  } else {
    codec_->flags |= AV_CODEC_FLAG_QSCALE;
    codec_->global_quality = FF_QP2LAMBDA * 3;
    codec_->bit_rate = 0;
  }
  const int rc = avcodec_open2(codec_, codecType_, nullptr);
  if (rc < 0) fail("cannot open the " + encoderName_ + " encoder", rc);
}

void VideoEncoder::restartCodec() {
  settleRetiring(false);  // the GOP before the one ending: flushed long ago, written now
  const int width = codec_->width, height = codec_->height;
  retiring_ = std::make_unique<Retiring>();
  Retiring* r = retiring_.get();
  r->codec = std::exchange(codec_, nullptr);
  r->gopStart = gopStart_;
  r->thread = std::thread([this, r] {
    try {
      int rc = avcodec_send_frame(r->codec, nullptr);
      if (rc < 0) fail("cannot flush the encoder", rc);
      for (;;) {
        AVPacket* packet = av_packet_alloc();
        if (!packet) fail("cannot hold a packet", AVERROR(ENOMEM));
        rc = avcodec_receive_packet(r->codec, packet);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) {
          av_packet_free(&packet);
          break;
        }
        r->packets.push_back(packet);
        if (rc < 0) fail("the encoder failed", rc);
      }
    } catch (...) {
      r->error = std::current_exception();
    }
    avcodec_free_context(&r->codec);  // x264's threads joined here, not on the caller's
    r->done = true;
  });
  codec_ = avcodec_alloc_context3(codecType_);
  codec_->width = width;
  codec_->height = height;
  openCodec();
  // The stream's one set of headers (avcC) must fit every GOP: the same options give the
  // same sequence and picture parameter sets.
  const AVCodecParameters* par = stream_->codecpar;
  if (codec_->extradata_size != par->extradata_size ||
      (par->extradata_size > 0 &&
       std::memcmp(codec_->extradata, par->extradata, size_t(par->extradata_size)) != 0))
    fail("the encoder's headers changed between GOPs", AVERROR_BUG);
  gopStart_ = nextPts_;
}

namespace {

// Writes `packets` with `write` until one throws, then frees them all; rethrows the first error.
template <class Write>
void writeAll(std::vector<AVPacket*>& packets, std::exception_ptr error, Write write) {
  try {
    if (!error)
      for (AVPacket* p : packets) write(p);
  } catch (...) {
    error = std::current_exception();
  }
  for (AVPacket*& p : packets) av_packet_free(&p);
  packets.clear();
  if (error) std::rethrow_exception(error);
}

}  // namespace

void VideoEncoder::settleRetiring(bool onlyIfDone) {
  if (!retiring_ || (onlyIfDone && !retiring_->done)) return;
  retiring_->thread.join();
  const std::unique_ptr<Retiring> r = std::move(retiring_);
  writeAll(r->packets, r->error, [&](AVPacket* p) { writePacket(p, r->gopStart); });
  writeAll(held_, nullptr, [&](AVPacket* p) { writePacket(p, gopStart_); });
}

void VideoEncoder::dropRetiring() {
  if (retiring_) {
    retiring_->thread.join();
    for (AVPacket*& p : retiring_->packets) av_packet_free(&p);
    retiring_.reset();
  }
  for (AVPacket*& p : held_) av_packet_free(&p);
  held_.clear();
}

void VideoEncoder::encode(const image::Image& rgba) {
  if (nextPts_ > gopStart_ && (nextPts_ - gopStart_) % gopFrames_ == 0) restartCodec();
  settleRetiring(true);
  int rc = av_frame_make_writable(yuv_);  // the encoder may still hold the previous one
  if (rc < 0) fail("cannot reuse the video frame", rc);
  const std::uint8_t* src[1] = {rgba.rgba.data()};
  const int srcStride[1] = {rgba.width * 4};
  sws_scale(sws_, src, srcStride, 0, rgba.height, yuv_->data, yuv_->linesize);
  yuv_->pts = nextPts_++ - gopStart_;
  yuv_->pkt_duration = 1;
  rc = avcodec_send_frame(codec_, yuv_);
  if (rc < 0) fail("cannot encode frame " + std::to_string(nextPts_ - 1), rc);
  drainPackets();
}

void VideoEncoder::drainPackets() {
  for (;;) {
    int rc = avcodec_receive_packet(codec_, packet_);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    if (rc < 0) fail("the encoder failed", rc);
    if (!retiring_) {
      writePacket(packet_, gopStart_);
      continue;
    }
    AVPacket* held = av_packet_alloc();  // after the previous GOP's packets
    if (!held) fail("cannot hold a packet", AVERROR(ENOMEM));
    av_packet_move_ref(held, packet_);
    held_.push_back(held);
  }
}

void VideoEncoder::writePacket(AVPacket* packet, long long gopStart) {
  if (packet->duration == 0) packet->duration = 1;  // constant frame rate
  if (packet->pts != AV_NOPTS_VALUE) packet->pts += gopStart;
  if (packet->dts != AV_NOPTS_VALUE) packet->dts += gopStart;
  av_packet_rescale_ts(packet, AVRational{1, options_.fps}, stream_->time_base);
  packet->stream_index = stream_->index;
  const int rc = av_interleaved_write_frame(format_, packet);  // takes the packet's reference
  if (rc < 0) fail("cannot write to the file (disk full?)", rc);
}

void VideoEncoder::finish() {
  settleRetiring(false);
  int rc = avcodec_send_frame(codec_, nullptr);
  if (rc < 0) fail("cannot flush the encoder", rc);
  drainPackets();
  rc = av_write_trailer(format_);
  if (rc < 0) fail("cannot write the MP4 index", rc);
  headerWritten_ = false;
  rc = avio_closep(&format_->pb);
  fileOpen_ = false;
  if (rc < 0) fail("cannot close the file", rc);
  close();
}

void VideoEncoder::close() {
  dropRetiring();
  if (format_ && fileOpen_) avio_closep(&format_->pb);
  fileOpen_ = false;
  headerWritten_ = false;
  if (format_) avformat_free_context(format_);
  format_ = nullptr;
  stream_ = nullptr;
  avcodec_free_context(&codec_);
  sws_freeContext(sws_);
  sws_ = nullptr;
  av_frame_free(&yuv_);
  av_packet_free(&packet_);
}

}  // namespace opensim::render
