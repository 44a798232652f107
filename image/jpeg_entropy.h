// A JPEG scan's entropy-coded data decoded the way stb_image decodes it, without the pixels, to
// find what its decoder does undefined with a corrupt file before it runs: its bit reader,
// when a marker cuts the data short, consumes bits it does not have and then shifts by 32 or
// more (stbi__grow_buffer_unsafe), and its DC sums overflow an int (stbi__jpeg_decode_block).
// stb_image 2.28 checks both; Debian 12's does not, and cannot be patched here. The decoding
// follows stb_image's exactly (its fast tables, fill bytes, restart intervals, progressive
// end-of-band runs and refinements), so it ends each scan at the marker stb_image ends at.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace opensim::image::jpeg {

inline constexpr int kNoMarker = 0xFF;  // stb_image's STBI__MARKER_none

// The bytes as stb_image's context reads them: 0 past the end, a skip stops there.
struct Reader {
  std::string_view bytes;
  size_t at = 0;
  int get8() { return at < bytes.size() ? std::uint8_t(bytes[at++]) : 0; }
  int get16() {
    const int high = get8();
    return high << 8 | get8();
  }
  void skip(int n) { at = n < 0 ? bytes.size() : std::min(bytes.size(), at + size_t(n)); }
  bool atEnd() const { return at >= bytes.size(); }
  // stbi__get_marker: 0xFF, any fill bytes 0xFF, then the marker.
  int marker() {
    int x = get8();
    if (x != 0xFF) return kNoMarker;
    while (x == 0xFF) x = get8();
    return x;
  }
};

// A Huffman table as stbi__build_huffman builds it (from at most 256 codes).
struct Huffman {
  std::uint8_t fast[512] = {};
  std::uint16_t code[256] = {};
  std::uint8_t values[256] = {};
  std::uint8_t size[257] = {};
  std::uint32_t maxcode[18] = {};
  int delta[17] = {};
  std::int16_t fastAc[512] = {};  // stbi__build_fast_ac, for AC tables
  // False where stb_image refuses the lengths ("bad code lengths").
  bool build(const int counts[16], bool ac);
};

struct Frame {
  int width = 0, height = 0, components = 0;
  bool progressive = false;
  int ids[4] = {}, h[4] = {}, v[4] = {}, quantOf[4] = {};
};

struct Scan {
  int count = 0;
  int component[4] = {};                      // indexes into the frame's, in the scan's order
  int dcOf[4] = {}, acOf[4] = {};             // each frame component's tables (the last given wins)
  int start = 0, end = 0, high = 0, low = 0;  // spectral selection, successive approximation
};

// What decoding a scan ends with: the marker found (kNoMarker if none), or stb_image's own
// failure (a bad code), or the undefined behaviour it would reach (`problem` says which).
struct ScanEnd {
  enum { Marker, Failed, Undefined } kind = Marker;
  int marker = kNoMarker;
  std::string problem;
};

class EntropyDecoder {
 public:
  explicit EntropyDecoder(const Frame& frame);
  // Decodes the scan whose data starts at `in`, with the tables defined then (quantDc: each
  // quantization table's DC entry, the one a DC sum is multiplied by).
  ScanEnd decode(Reader& in, const Scan& scan, const Huffman dc[4], const Huffman ac[4],
                 const int quantDc[4], int restartInterval);

 private:
  struct Component {
    int x = 0, y = 0, coeffW = 0, coeffH = 0;
    std::vector<std::uint64_t> nonzero;  // progressive: bit k, coefficient k (natural order)
    std::vector<bool> started;           // progressive: a first DC scan zeroed the block
  };
  Frame frame_;
  int mcuX_ = 0, mcuY_ = 0;
  Component comps_[4];
};

}  // namespace opensim::image::jpeg
