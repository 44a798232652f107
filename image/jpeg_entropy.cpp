#include "image/jpeg_entropy.h"

#include <algorithm>
#include <climits>
#include <cstring>

namespace opensim::image::jpeg {
namespace {

constexpr int kFastBits = 9;
constexpr std::uint32_t kMask[17] = {0,   1,    3,    7,    15,   31,    63,    127,  255,
                                     511, 1023, 2047, 4095, 8191, 16383, 32767, 65535};
constexpr int kBias[16] = {0,    -1,   -3,    -7,    -15,   -31,   -63,    -127,
                           -255, -511, -1023, -2047, -4095, -8191, -16383, -32767};
// Zig-zag position to natural position, with stb_image's 15 extra entries for corrupt runs.
constexpr std::uint8_t kDezigzag[64 + 15] = {
    0,  1,  8,  16, 9,  2,  3,  10, 17, 24, 32, 25, 18, 11, 4,  5,  12, 19, 26, 33,
    40, 48, 41, 34, 27, 20, 13, 6,  7,  14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36,
    29, 22, 15, 23, 30, 37, 44, 51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60, 61, 54,
    47, 55, 62, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63};

bool isRestart(int m) {
  return m >= 0xD0 && m <= 0xD7;
}

std::uint32_t rotateLeft(std::uint32_t x, int n) {
  return (x << n) | (x >> (-n & 31));
}

// Thrown inside the decoder for undefined behaviour or stb_image's own failure.
struct Stop {
  ScanEnd end;
};

[[noreturn]] void undefined(const std::string& problem) {
  throw Stop{{ScanEnd::Undefined, kNoMarker, problem}};
}
[[noreturn]] void failed() {
  throw Stop{{ScanEnd::Failed, kNoMarker, {}}};
}

// stbi__jpeg's bit reader: code_buffer, code_bits, marker, nomore.
struct Bits {
  Reader& in;
  std::uint32_t buffer = 0;
  int count = 0;
  int marker = kNoMarker;
  bool nomore = false;

  void grow() {  // stbi__grow_buffer_unsafe
    do {
      const std::uint32_t b = nomore ? 0 : std::uint32_t(in.get8());
      if (b == 0xFF) {
        int c = in.get8();
        while (c == 0xFF) c = in.get8();
        if (c != 0) {
          marker = c;
          nomore = true;
          return;
        }
      }
      if (24 - count >= 32)
        undefined("its data ends at a marker " + std::to_string(-count) +
                  " bits short of the codes decoded from it (stb_image then shifts by " +
                  std::to_string(24 - count) + ")");
      buffer |= b << (24 - count);
      count += 8;
    } while (count <= 24);
  }

  int decode(const Huffman& h) {  // stbi__jpeg_huff_decode
    if (count < 16) grow();
    int k = h.fast[(buffer >> (32 - kFastBits)) & ((1 << kFastBits) - 1)];
    if (k < 255) {
      const int s = h.size[k];
      if (s > count) return -1;
      buffer <<= s;
      count -= s;
      return h.values[k];
    }
    const std::uint32_t temp = buffer >> 16;
    for (k = kFastBits + 1;; ++k)
      if (temp < h.maxcode[k]) break;
    if (k == 17) {
      count -= 16;
      return -1;
    }
    if (k > count) return -1;
    const int c = int((buffer >> (32 - k)) & kMask[k]) + h.delta[k];
    if (c < 0 || c > 255) undefined("a Huffman code indexes past its table");
    count -= k;
    buffer <<= k;
    return h.values[c];
  }

  int extendReceive(int n) {  // stbi__extend_receive
    if (count < n) grow();
    const int sign = int(buffer >> 31);
    std::uint32_t k = rotateLeft(buffer, n);
    buffer = k & ~kMask[n];
    k &= kMask[n];
    count -= n;
    return int(k + std::uint32_t(kBias[n] & (sign - 1)));
  }

  int getBits(int n) {  // stbi__jpeg_get_bits
    if (count < n) grow();
    std::uint32_t k = rotateLeft(buffer, n);
    buffer = k & ~kMask[n];
    k &= kMask[n];
    count -= n;
    return int(k);
  }

  bool getBit() {  // stbi__jpeg_get_bit
    if (count < 1) grow();
    const std::uint32_t k = buffer;
    buffer <<= 1;
    --count;
    return (k & 0x80000000u) != 0;
  }
};

// The DC sum stb_image keeps in an int, and its product with the quantization step or the
// successive-approximation scale: both overflow for a corrupt file.
int addDc(int pred, int diff) {
  const long long dc = (long long)pred + diff;
  if (dc > INT_MAX || dc < INT_MIN) undefined("the DC coefficients' running sum overflows an int");
  return int(dc);
}

void checkProduct(int dc, long long factor) {
  const long long product = dc * factor;
  if (product > INT_MAX || product < INT_MIN)
    undefined("a DC coefficient (" + std::to_string(dc) + ") times " + std::to_string(factor) +
              " overflows an int");
}

}  // namespace

bool Huffman::build(const int counts[16], bool ac) {  // stbi__build_huffman, stbi__build_fast_ac
  int k = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < counts[i]; ++j) size[k++] = std::uint8_t(i + 1);
  size[k] = 0;
  std::uint32_t next = 0;
  k = 0;
  int j = 1;
  for (; j <= 16; ++j) {
    delta[j] = k - int(next);
    if (size[k] == j) {
      while (size[k] == j) code[k++] = std::uint16_t(next++);
      if (next - 1 >= (1u << j)) return false;
    }
    maxcode[j] = next << (16 - j);
    next <<= 1;
  }
  maxcode[j] = 0xffffffff;
  std::memset(fast, 255, sizeof fast);
  for (int i = 0; i < k; ++i) {
    const int s = size[i];
    if (s > kFastBits) continue;
    const int c = code[i] << (kFastBits - s), m = 1 << (kFastBits - s);
    for (int n = 0; n < m; ++n) fast[c + n] = std::uint8_t(i);
  }
  if (!ac) return true;
  for (int i = 0; i < (1 << kFastBits); ++i) {
    fastAc[i] = 0;
    if (fast[i] == 255) continue;
    const int rs = values[fast[i]], run = (rs >> 4) & 15, magbits = rs & 15, len = size[fast[i]];
    if (magbits == 0 || len + magbits > kFastBits) continue;
    int v = ((i << len) & ((1 << kFastBits) - 1)) >> (kFastBits - magbits);
    if (v < (1 << (magbits - 1))) v += int(~0U << magbits) + 1;
    if (v >= -128 && v <= 127) fastAc[i] = std::int16_t(v * 256 + run * 16 + len + magbits);
  }
  return true;
}

EntropyDecoder::EntropyDecoder(const Frame& frame) : frame_(frame) {
  int hMax = 1, vMax = 1;
  for (int i = 0; i < frame.components; ++i) {
    hMax = std::max(hMax, frame.h[i]);
    vMax = std::max(vMax, frame.v[i]);
  }
  mcuX_ = (frame.width + hMax * 8 - 1) / (hMax * 8);
  mcuY_ = (frame.height + vMax * 8 - 1) / (vMax * 8);
  for (int i = 0; i < frame.components; ++i) {
    Component& c = comps_[i];
    c.x = (frame.width * frame.h[i] + hMax - 1) / hMax;
    c.y = (frame.height * frame.v[i] + vMax - 1) / vMax;
    c.coeffW = mcuX_ * frame.h[i];
    c.coeffH = mcuY_ * frame.v[i];
    if (frame.progressive) {
      c.nonzero.assign(size_t(c.coeffW) * size_t(c.coeffH), 0);
      c.started.assign(c.nonzero.size(), false);
    }
  }
}

ScanEnd EntropyDecoder::decode(Reader& in, const Scan& scan, const Huffman dc[4],
                               const Huffman ac[4], const int quantDc[4], int restartInterval) {
  Bits bits{in};
  int dcPred[4] = {}, todo = 0, eobRun = 0;
  const auto reset = [&] {  // stbi__jpeg_reset
    bits.buffer = 0;
    bits.count = 0;
    bits.nomore = false;
    bits.marker = kNoMarker;
    std::fill(dcPred, dcPred + 4, 0);
    todo = restartInterval ? restartInterval : 0x7fffffff;
    eobRun = 0;
  };
  // stbi__jpeg_decode_block, without the coefficients (a baseline scan needs none).
  const auto baselineBlock = [&](int n) {
    if (bits.count < 16) bits.grow();
    const int t = bits.decode(dc[scan.dcOf[n]]);
    if (t < 0 || t > 15) failed();
    dcPred[n] = addDc(dcPred[n], t ? bits.extendReceive(t) : 0);
    checkProduct(dcPred[n], quantDc[frame_.quantOf[n]]);
    const Huffman& table = ac[scan.acOf[n]];
    int k = 1;
    do {
      if (bits.count < 16) bits.grow();
      const int r = table.fastAc[(bits.buffer >> (32 - kFastBits)) & ((1 << kFastBits) - 1)];
      if (r) {
        k += (r >> 4) & 15;
        bits.buffer <<= r & 15;
        bits.count -= r & 15;
        ++k;
      } else {
        const int rs = bits.decode(table);
        if (rs < 0) failed();
        if ((rs & 15) == 0) {
          if (rs != 0xF0) break;
          k += 16;
        } else {
          k += (rs >> 4) + 1;
          bits.extendReceive(rs & 15);
        }
      }
    } while (k < 64);
  };
  // stbi__jpeg_decode_block_prog_dc.
  const auto dcBlock = [&](int n, size_t block) {
    Component& c = comps_[n];
    if (scan.end != 0) failed();
    if (bits.count < 16) bits.grow();
    if (scan.high == 0) {
      c.nonzero[block] = 0;
      c.started[block] = true;
      const int t = bits.decode(dc[scan.dcOf[n]]);
      if (t < 0 || t > 15) failed();
      dcPred[n] = addDc(dcPred[n], t ? bits.extendReceive(t) : 0);
      checkProduct(dcPred[n], 1LL << scan.low);
    } else {
      bits.getBit();
    }
  };
  // stbi__jpeg_decode_block_prog_ac; refinements read which coefficients are nonzero.
  const auto acBlock = [&](int n, size_t block) {
    Component& c = comps_[n];
    if (scan.start == 0) failed();
    if (!c.started[block])
      undefined("an AC scan of component " + std::to_string(frame_.ids[n]) +
                " comes before its first DC scan (stb_image reads uninitialised coefficients)");
    std::uint64_t& nonzero = c.nonzero[block];
    const auto set = [&](int k, int value) {
      if (std::int16_t(value) != 0)
        nonzero |= 1ULL << kDezigzag[k];
      else
        nonzero &= ~(1ULL << kDezigzag[k]);
    };
    const auto isSet = [&](int k) { return (nonzero >> kDezigzag[k] & 1) != 0; };
    const Huffman& table = ac[scan.acOf[n]];
    if (scan.high == 0) {
      if (eobRun) {
        --eobRun;
        return;
      }
      int k = scan.start;
      do {
        if (bits.count < 16) bits.grow();
        const int r = table.fastAc[(bits.buffer >> (32 - kFastBits)) & ((1 << kFastBits) - 1)];
        if (r) {
          k += (r >> 4) & 15;
          bits.buffer <<= r & 15;
          bits.count -= r & 15;
          set(k++, (r >> 8) * (1 << scan.low));
        } else {
          const int rs = bits.decode(table);
          if (rs < 0) failed();
          const int s = rs & 15, run = rs >> 4;
          if (s == 0) {
            if (run < 15) {
              eobRun = (1 << run) + (run ? bits.getBits(run) : 0) - 1;
              break;
            }
            k += 16;
          } else {
            k += run;
            set(k++, bits.extendReceive(s) * (1 << scan.low));
          }
        }
      } while (k <= scan.end);
      return;
    }
    if (eobRun) {
      --eobRun;
      for (int k = scan.start; k <= scan.end; ++k)
        if (isSet(k)) bits.getBit();
      return;
    }
    int k = scan.start;
    do {
      const int rs = bits.decode(table);
      if (rs < 0) failed();
      int run = rs >> 4, value = 0;  // a zero run (15: sixteen zeros), then ±(1 << low) or 0
      if ((rs & 15) == 0) {
        if (run < 15) {
          eobRun = (1 << run) - 1 + (run ? bits.getBits(run) : 0);
          run = 64;  // to the end of the band
        }
      } else {
        if ((rs & 15) != 1) failed();
        bits.getBit();
        value = 1;
      }
      while (k <= scan.end) {
        const int at = k++;
        if (isSet(at)) {
          bits.getBit();
        } else {
          if (run == 0) {
            set(at, value);
            break;
          }
          --run;
        }
      }
    } while (k <= scan.end);
  };
  // After each MCU: the restart interval's countdown, as stbi__parse_entropy_coded_data.
  const auto restartDone = [&] {
    if (--todo > 0) return false;
    if (bits.count < 24) bits.grow();
    if (!isRestart(bits.marker)) return true;
    reset();
    return false;
  };

  try {
    reset();
    if (scan.count == 1) {  // one component: its blocks in raster order
      const int n = scan.component[0];
      const Component& c = comps_[n];
      const int w = (c.x + 7) >> 3, h = (c.y + 7) >> 3;
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          const size_t block = size_t(i) + size_t(j) * size_t(c.coeffW);
          if (!frame_.progressive)
            baselineBlock(n);
          else if (scan.start == 0)
            dcBlock(n, block);
          else
            acBlock(n, block);
          if (restartDone()) return {ScanEnd::Marker, bits.marker, {}};
        }
    } else {  // interleaved: each MCU holds h x v blocks of each component
      for (int j = 0; j < mcuY_; ++j)
        for (int i = 0; i < mcuX_; ++i) {
          for (int k = 0; k < scan.count; ++k) {
            const int n = scan.component[k];
            for (int y = 0; y < frame_.v[n]; ++y)
              for (int x = 0; x < frame_.h[n]; ++x) {
                const size_t block = size_t(i * frame_.h[n] + x) +
                                     size_t(j * frame_.v[n] + y) * size_t(comps_[n].coeffW);
                if (!frame_.progressive)
                  baselineBlock(n);
                else
                  dcBlock(n, block);
              }
          }
          if (restartDone()) return {ScanEnd::Marker, bits.marker, {}};
        }
    }
  } catch (const Stop& stop) {
    return stop.end;
  }
  return {ScanEnd::Marker, bits.marker, {}};
}

}  // namespace opensim::image::jpeg
