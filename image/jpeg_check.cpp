#include "image/jpeg_check.h"

#include <algorithm>
#include <cstdint>
#include <memory>

#include "image/image.h"
#include "image/jpeg_entropy.h"

namespace opensim::image {
namespace {

using jpeg::kNoMarker;

// Markers (ITU T.81 table B.1).
constexpr int kSoi = 0xD8, kEoi = 0xD9, kSos = 0xDA, kDnl = 0xDC, kDri = 0xDD, kDqt = 0xDB,
              kDht = 0xC4;
bool isFrame(int m) {
  return m == 0xC0 || m == 0xC1 || m == 0xC2;
}  // the SOFs stb_image reads

class JpegWalk {
 public:
  JpegWalk(std::string_view bytes, const std::string& name, const SizeCheck& checkSize)
      : in_{bytes}, name_(name), checkSize_(checkSize) {}

  // stbi__decode_jpeg_image's order: SOI, segments to the frame header, then scans and segments
  // to EOI. Each step returns false where stb_image stops with its own error.
  void run() {
    if (in_.marker() != kSoi) return;
    int m = in_.marker();
    while (!isFrame(m)) {
      if (!segment(m)) return;
      m = in_.marker();
      while (m == kNoMarker) {  // stb_image skips padding between these segments
        if (in_.atEnd()) return;
        m = in_.marker();
      }
    }
    if (!frame(m)) return;
    for (m = in_.marker(); m != kEoi;) {
      if (m == kSos) {
        if (!scan(m)) return;
        continue;  // scan() set m to the marker after the scan, as stb_image finds it
      }
      if (!(m == kDnl ? dnl() : segment(m))) return;
      m = in_.marker();
    }
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& what) const {
    throw ImageError(name_ + ": corrupt JPEG: " + what + " (the segment at byte " +
                     std::to_string(at) + ")");
  }

  // stbi__process_marker: the segments allowed anywhere.
  bool segment(int m) {
    const size_t at = in_.at - 2;
    if (m == kDri) {
      if (in_.get16() != 4) return false;
      restartInterval_ = in_.get16();
      return true;
    }
    if (m == kDqt) {
      int left = in_.get16() - 2;
      while (left > 0) {
        const int q = in_.get8(), precision = q >> 4, table = q & 15;
        if (precision > 1 || table > 3) return false;
        quantDc_[table] = precision ? in_.get16() : in_.get8();  // the first entry is the DC's
        in_.skip(precision ? 126 : 63);
        quant_[table] = true;
        left -= precision ? 129 : 65;
      }
      return left == 0;
    }
    if (m == kDht) {
      int left = in_.get16() - 2;
      while (left > 0) {
        const int q = in_.get8(), tableClass = q >> 4, table = q & 15;
        if (tableClass > 1 || table > 3) return false;
        int counts[16], codes = 0;
        for (int& count : counts) codes += count = in_.get8();
        if (codes > 256)
          fail(at, "a Huffman table (DHT) lists " + std::to_string(codes) +
                       " codes; a table holds at most 256");
        jpeg::Huffman& huffman = (tableClass == 0 ? dc_ : ac_)[table];
        for (int i = 0; i < codes; ++i) huffman.values[i] = std::uint8_t(in_.get8());
        if (!huffman.build(counts, tableClass == 1)) return false;
        (tableClass == 0 ? hasDc_ : hasAc_)[table] = true;
        left -= 17 + codes;
      }
      return left == 0;
    }
    if ((m >= 0xE0 && m <= 0xEF) || m == 0xFE) {  // APPn, COM: skipped
      const int length = in_.get16();
      if (length < 2) return false;
      in_.skip(length - 2);
      return true;
    }
    return false;  // stb_image: "unknown marker"
  }

  // stbi__process_frame_header: the components, their sampling and quantization tables.
  bool frame(int m) {
    jpeg::Frame& f = frame_;
    f.progressive = m == 0xC2;
    const int length = in_.get16();
    if (length < 11 || in_.get8() != 8) return false;
    f.height = in_.get16();
    f.width = in_.get16();
    f.components = in_.get8();
    if (f.height == 0 || f.width == 0 ||
        (f.components != 1 && f.components != 3 && f.components != 4) ||
        length != 8 + 3 * f.components)
      return false;
    int hMax = 1, vMax = 1;
    for (int i = 0; i < f.components; ++i) {
      f.ids[i] = in_.get8();
      const int sampling = in_.get8();
      f.h[i] = sampling >> 4;
      f.v[i] = sampling & 15;
      f.quantOf[i] = in_.get8();
      if (f.h[i] == 0 || f.h[i] > 4 || f.v[i] == 0 || f.v[i] > 4 || f.quantOf[i] > 3) return false;
      hMax = std::max(hMax, f.h[i]);
      vMax = std::max(vMax, f.v[i]);
    }
    for (int i = 0; i < f.components; ++i)
      if (hMax % f.h[i] != 0 || vMax % f.v[i] != 0) return false;  // stb_image: "bad H", "bad V"
    checkSize_(f.width, f.height);  // before the decoder allocates for the blocks
    decoder_ = std::make_unique<jpeg::EntropyDecoder>(f);
    return true;
  }

  // stbi__process_scan_header; then every table stbi__parse_entropy_coded_data will read must
  // be defined (a baseline scan: both Huffman tables of each component; a progressive one: the
  // DC table in a first DC scan, the AC table in an AC scan; and the quantization tables), and
  // the data decodes without stb_image's undefined behaviour. Sets `m` to the next marker.
  bool scan(int& m) {
    const size_t at = in_.at - 2;
    jpeg::Scan s;
    const int length = in_.get16();
    s.count = in_.get8();
    if (s.count < 1 || s.count > 4 || s.count > frame_.components || length != 6 + 2 * s.count)
      return false;
    for (int i = 0; i < s.count; ++i) {
      const int id = in_.get8(), tables = in_.get8();
      const int n = int(std::find(frame_.ids, frame_.ids + frame_.components, id) - frame_.ids);
      if (n == frame_.components || tables >> 4 > 3 || (tables & 15) > 3) return false;
      s.component[i] = n;
      s.dcOf[n] = tables >> 4;
      s.acOf[n] = tables & 15;
    }
    s.start = in_.get8();
    s.end = in_.get8();
    const int approximation = in_.get8();
    s.high = approximation >> 4;
    s.low = approximation & 15;
    if (frame_.progressive
            ? s.start > 63 || s.end > 63 || s.start > s.end || s.high > 13 || s.low > 13
            : s.start != 0 || s.high != 0 || s.low != 0)
      return false;
    if (!frame_.progressive) s.end = 63;
    const bool usesDc = !frame_.progressive || (s.start == 0 && s.high == 0);
    const bool usesAc = !frame_.progressive || s.start > 0;
    for (int i = 0; i < s.count; ++i) {
      const int n = s.component[i];
      const std::string component = "component " + std::to_string(frame_.ids[n]);
      if (usesDc && !hasDc_[s.dcOf[n]]) fail(at, undefined("DC Huffman", s.dcOf[n], component));
      if (usesAc && !hasAc_[s.acOf[n]]) fail(at, undefined("AC Huffman", s.acOf[n], component));
      if (!quant_[frame_.quantOf[n]])
        fail(at, undefined("quantization", frame_.quantOf[n], component));
    }
    const jpeg::ScanEnd end = decoder_->decode(in_, s, dc_, ac_, quantDc_, restartInterval_);
    if (end.kind == jpeg::ScanEnd::Undefined) fail(at, "the scan (SOS): " + end.problem);
    if (end.kind == jpeg::ScanEnd::Failed) return false;
    m = end.marker;
    if (m == kNoMarker) {  // stb_image looks on for 0xFF and takes the byte after it
      while (!in_.atEnd())
        if (in_.get8() == 0xFF) {
          m = in_.get8();
          break;
        }
      if (m == kNoMarker) m = in_.marker();
    }
    return true;
  }

  static std::string undefined(const char* kind, int table, const std::string& component) {
    return "the scan (SOS) reads " + component + " with " + kind + " table " +
           std::to_string(table) + ", which no segment before it defines";
  }

  bool dnl() { return in_.get16() == 4 && in_.get16() == frame_.height; }

  jpeg::Reader in_;
  const std::string& name_;
  const SizeCheck& checkSize_;
  jpeg::Huffman dc_[4], ac_[4];
  bool hasDc_[4] = {}, hasAc_[4] = {}, quant_[4] = {};
  int quantDc_[4] = {}, restartInterval_ = 0;
  jpeg::Frame frame_;
  std::unique_ptr<jpeg::EntropyDecoder> decoder_;
};

}  // namespace

void checkJpegSegments(std::string_view bytes, const std::string& name,
                       const SizeCheck& checkSize) {
  JpegWalk(bytes, name, checkSize).run();
}

}  // namespace opensim::image
