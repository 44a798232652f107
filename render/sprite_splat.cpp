#include "render/sprite_splat.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>

#include "render/error.h"

namespace opensim::render {
namespace {

// Work is cut by the input alone: fixed chunks of sprites for projecting and binning, fixed
// bands of rows for splatting (each band written by one task only).
constexpr std::size_t kChunk = 16384;
constexpr int kBandRows = 8;

constexpr struct {
  SpritePath path;
  std::string_view name;
} kPaths[] = {{SpritePath::Auto, "auto"}, {SpritePath::Gl, "gl"}, {SpritePath::Splat, "splat"}};

// round(a * b / 255) for a, b in [0, 255], as llvmpipe's unorm8 multiply.
inline unsigned mul255(unsigned a, unsigned b) {
  const unsigned p = a * b + 128;
  return (p + (p >> 8)) >> 8;
}

// Where in a pixel GL tests coverage: its centre, or the standard 4x MSAA pattern (the one
// llvmpipe uses); other sample counts are taken as the centre. The fragment is shaded at the
// centre either way, and the resolve averages the samples: a pixel gets covered / n of it.
struct Samples {
  int n;
  float x[4], y[4];
  float lo, hi;  // the smallest and largest offset
};
constexpr Samples kCentre{1, {0.5f}, {0.5f}, 0.5f, 0.5f};
constexpr Samples kFour{
    4, {0.375f, 0.875f, 0.125f, 0.625f}, {0.125f, 0.375f, 0.625f, 0.875f}, 0.125f, 0.875f};
const Samples& samplesOf(int count) {
  return count == 4 ? kFour : kCentre;
}

// Pixels p (along one axis) with a sample p + offset in [lo, hi), clipped to [0, limit).
inline void coveredRange(const Samples& s, float lo, float hi, int limit, int& first, int& last) {
  first = std::max(0, int(std::ceil(lo - s.hi)));
  last = std::min(limit - 1, int(std::ceil(hi - s.lo)) - 1);
}

// Bit k set: sample k of pixel p lies in [lo, hi) along x (or y).
inline unsigned sampleMask(const Samples& s, const float* offsets, int p, float lo, float hi) {
  unsigned mask = 0;
  for (int k = 0; k < s.n; ++k) {
    const float at = float(p) + offsets[k];
    if (at >= lo && at < hi) mask |= 1u << k;
  }
  return mask;
}

// One level's bilinear weights along an axis at coordinate s in [0, 1], wrapped (GL_REPEAT).
struct Tap {
  int i0, i1;
  float w1;
};
inline Tap tapAt(float s, int size) {
  const float u = s * float(size) - 0.5f;
  const float f = std::floor(u);
  int i0 = int(f);            // a sprite's s is within [0, 1], so i0 is within [-1, size - 1] ...
  while (i0 < 0) i0 += size;  // ... and these loops run at most once
  while (i0 >= size) i0 -= size;
  return {i0, i0 + 1 == size ? 0 : i0 + 1, u - f};
}

// The mip levels and their weight for a sprite of `side` pixels (GL_LINEAR_MIPMAP_LINEAR,
// GL_LINEAR magnification).
struct LevelPair {
  int l0, l1;
  float w1;
};
LevelPair levelsFor(const MipChain& tex, float side) {
  const image::Image& base = tex.levels.front();
  const float rho = float(std::max(base.width, base.height)) / side;
  const int last = int(tex.levels.size()) - 1;
  if (rho <= 1) return {0, 0, 0};
  // llvmpipe's level of detail: log2 with the mantissa taken linearly (exact at powers of 2,
  // up to 0.086 low between them); the exact log2 would pick visibly finer levels than GL.
  int exponent = 0;
  const float mantissa = std::frexp(rho, &exponent);  // rho = mantissa 2^exponent, [0.5, 1)
  const float lambda = std::min(float(exponent - 1) + (2 * mantissa - 1), float(last));
  const int l0 = int(lambda);
  if (l0 >= last) return {last, last, 0};
  return {l0, l0 + 1, lambda - float(l0)};
}

// One level's bilinear weights and texel offsets for a pixel (GL_REPEAT wrap done).
struct Footprint {
  const std::uint8_t* texel[4];
  float weight[4];
};
inline Footprint footprintOf(const image::Image& level, const Tap& tx, const Tap& ty, float w) {
  const std::uint8_t* r0 = level.rgba.data() + std::size_t(ty.i0) * std::size_t(level.width) * 4;
  const std::uint8_t* r1 = level.rgba.data() + std::size_t(ty.i1) * std::size_t(level.width) * 4;
  return {{r0 + 4 * tx.i0, r0 + 4 * tx.i1, r1 + 4 * tx.i0, r1 + 4 * tx.i1},
          {(1 - tx.w1) * (1 - ty.w1) * w, tx.w1 * (1 - ty.w1) * w, (1 - tx.w1) * ty.w1 * w,
           tx.w1 * ty.w1 * w}};
}
// Channel k of the trilinear sample (one or two levels' footprints), in 0..255 units.
inline float channel(const Footprint* f, int levels, int k) {
  float v = 0;
  for (int l = 0; l < levels; ++l)
    for (int t = 0; t < 4; ++t) v += f[l].weight[t] * float(f[l].texel[t][k]);
  return v;
}

constexpr int kBits[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

// A value in 0..255 units (a colour in [0, 1] times a texel byte) rounded to a byte.
inline unsigned toUnorm8(float v) {
  return unsigned(std::clamp(v, 0.0f, 255.0f) + 0.5f);
}

inline std::uint8_t saturatingAdd(std::uint8_t v, unsigned add) {
  const unsigned s = v + add;
  return std::uint8_t(s > 255 ? 255 : s);
}

}  // namespace

SpritePath parseSpritePath(std::string_view name) {
  std::string valid;
  for (const auto& p : kPaths) {
    if (p.name == name) return p.path;
    valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  }
  throw RenderError("sprite path '" + std::string(name) + "' is not one of " + valid);
}

std::string_view spritePathName(SpritePath path) {
  for (const auto& p : kPaths)
    if (p.path == path) return p.name;
  return "auto";
}

SpriteSplatter::SpriteSplatter(int threads) : threads_(1) {
  setThreads(threads);
}

void SpriteSplatter::setThreads(int threads) {
  if (threads < 1)
    throw RenderError("splat threads: " + std::to_string(threads) + ", expected >= 1");
  threads_ = threads;
}

// task(k) for k in [0, count): which thread runs which k changes nothing (each k writes
// only its own outputs).
template <class Task>
void SpriteSplatter::parallel(int count, const Task& task) {
  const int helpers = std::min(threads_, count) - 1;
  if (helpers <= 0) {
    for (int k = 0; k < count; ++k) task(k);
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int k = next++; k < count; k = next++) task(k);
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(helpers));
  for (int h = 0; h < helpers; ++h) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

SpriteSplatter::Result SpriteSplatter::splat(std::span<const Vec3f> centres,
                                             std::span<const Color> colours, float size,
                                             const MipChain& texture, const SplatFrame& frame,
                                             float maxPixels, image::Image& target) {
  if (texture.levels.empty()) throw RenderError("splat: a texture without levels");
  if (target.width != frame.width || target.height != frame.height)
    throw RenderError("splat: target of " + std::to_string(target.width) + "x" +
                      std::to_string(target.height) + " for a frame of " +
                      std::to_string(frame.width) + "x" + std::to_string(frame.height));
  const std::size_t n = centres.size();
  const int width = frame.width, height = frame.height;
  const int chunks = int((n + kChunk - 1) / kChunk);
  const int bands = (height + kBandRows - 1) / kBandRows;
  projected_.resize(n);
  taken_.assign(n, 0);
  bandCounts_.assign(std::size_t(chunks) * std::size_t(bands), 0);
  std::vector<int> firstRow(std::size_t(chunks), height), lastRow(std::size_t(chunks), -1);
  const float unitPixels = frame.projectionYY * 0.5f * float(height);
  const Eigen::Matrix4f& vp = frame.viewProjection;
  const Samples& samples = samplesOf(frame.samples);

  // 1. Project each sprite and count it in every band its rows cross.
  parallel(chunks, [&](int c) {
    const std::size_t begin = std::size_t(c) * kChunk, end = std::min(n, begin + kChunk);
    std::uint32_t* counts = bandCounts_.data() + std::size_t(c) * std::size_t(bands);
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector4f clip =
          vp * Eigen::Vector4f(centres[i].x(), centres[i].y(), centres[i].z(), 1);
      if (!(clip.w() > 0) || clip.z() < -clip.w() || clip.z() > clip.w()) continue;
      const float side = size * unitPixels / clip.w();
      if (side > maxPixels) {
        taken_[i] = 2;
        continue;
      }
      const float cx = (clip.x() / clip.w() + 1) * 0.5f * float(width);
      const float cy = (clip.y() / clip.w() + 1) * 0.5f * float(height);
      const float x0 = cx - 0.5f * side, y1 = cy + 0.5f * side;
      int px0, px1, py0, py1;
      coveredRange(samples, x0, x0 + side, width, px0, px1);
      coveredRange(samples, y1 - side, y1, height, py0, py1);
      if (px0 > px1 || py0 > py1) continue;
      taken_[i] = 1;
      projected_[i] = {x0, y1, side, std::uint32_t(i)};
      for (int b = py0 / kBandRows; b <= py1 / kBandRows; ++b) ++counts[b];
      firstRow[std::size_t(c)] = std::min(firstRow[std::size_t(c)], py0);
      lastRow[std::size_t(c)] = std::max(lastRow[std::size_t(c)], py1);
    }
  });

  // 2. Band-major offsets: band b's sprites are chunk 0's, then chunk 1's, ... (input order).
  bandStarts_.resize(bandCounts_.size() + 1);
  std::uint32_t total = 0;
  for (int b = 0; b < bands; ++b)
    for (int c = 0; c < chunks; ++c) {
      const std::size_t k = std::size_t(c) * std::size_t(bands) + std::size_t(b);
      bandStarts_[k] = total;
      total += bandCounts_[k];
    }
  std::vector<std::uint32_t> bandBegin(std::size_t(bands) + 1, total);
  for (int b = 0; b < bands && chunks > 0; ++b)
    bandBegin[std::size_t(b)] = bandStarts_[std::size_t(b)];
  binned_.resize(total);
  parallel(chunks, [&](int c) {
    const std::size_t begin = std::size_t(c) * kChunk, end = std::min(n, begin + kChunk);
    std::uint32_t* cursor = bandStarts_.data() + std::size_t(c) * std::size_t(bands);
    for (std::size_t i = begin; i < end; ++i) {
      if (taken_[i] != 1) continue;
      const Projected& p = projected_[i];
      int py0, py1;
      coveredRange(samples, p.y1 - p.side, p.y1, height, py0, py1);
      for (int b = py0 / kBandRows; b <= py1 / kBandRows; ++b) binned_[cursor[b]++] = p.index;
    }
  });

  // 3. Each band adds its sprites' pixels in its rows.
  const bool oneColour = colours.size() == 1;
  parallel(bands, [&](int b) {
    const int rowLo = b * kBandRows, rowHi = std::min(height, rowLo + kBandRows) - 1;
    std::vector<Tap> cols[2];
    std::vector<unsigned> colMasks;
    for (std::uint32_t e = bandBegin[std::size_t(b)]; e < bandBegin[std::size_t(b) + 1]; ++e) {
      const Projected& p = projected_[binned_[e]];
      const Color& col = colours[oneColour ? 0 : p.index];
      int px0, px1, py0, py1;
      coveredRange(samples, p.x0, p.x0 + p.side, width, px0, px1);
      coveredRange(samples, p.y1 - p.side, p.y1, height, py0, py1);
      py0 = std::max(py0, rowLo);
      py1 = std::min(py1, rowHi);
      const LevelPair lv = levelsFor(texture, p.side);
      const int levelsUsed = lv.w1 > 0 ? 2 : 1;
      const image::Image* level[2] = {&texture.levels[std::size_t(lv.l0)],
                                      &texture.levels[std::size_t(lv.l1)]};
      const float weight[2] = {1 - lv.w1, lv.w1};
      for (int l = 0; l < levelsUsed; ++l) {
        cols[l].clear();
        for (int px = px0; px <= px1; ++px)
          cols[l].push_back(tapAt((float(px) + 0.5f - p.x0) / p.side, level[l]->width));
      }
      colMasks.clear();
      for (int px = px0; px <= px1; ++px)
        colMasks.push_back(sampleMask(samples, samples.x, px, p.x0, p.x0 + p.side));
      for (int py = py0; py <= py1; ++py) {
        const float t = (p.y1 - (float(py) + 0.5f)) / p.side;  // t = 0 at the quad's top
        Tap rows[2];
        for (int l = 0; l < levelsUsed; ++l) rows[l] = tapAt(t, level[l]->height);
        const unsigned rowMask = sampleMask(samples, samples.y, py, p.y1 - p.side, p.y1);
        std::uint8_t* out = target.pixel(px0, py);
        for (int px = px0; px <= px1; ++px, out += 4) {
          const int covered = kBits[(rowMask & colMasks[std::size_t(px - px0)]) & 15u];
          if (covered == 0) continue;
          Footprint f[2];
          for (int l = 0; l < levelsUsed; ++l)
            f[l] = footprintOf(*level[l], cols[l][std::size_t(px - px0)], rows[l], weight[l]);
          // The fragment (colour x texel, alpha x texel alpha) as unorm8, then src x alpha.
          const unsigned alpha = toUnorm8(col[3] * channel(f, levelsUsed, 3));
          if (alpha == 0) continue;
          for (int k = 0; k < 3; ++k) {
            const unsigned add = mul255(toUnorm8(col[k] * channel(f, levelsUsed, k)), alpha);
            out[k] = saturatingAdd(
                out[k], covered == samples.n ? add
                                             : (unsigned(covered) * add + unsigned(samples.n / 2)) /
                                                   unsigned(samples.n));
          }
        }
      }
    }
  });

  Result result;
  for (std::size_t i = 0; i < n; ++i)
    if (taken_[i] == 2) result.left.push_back(std::uint32_t(i));
  result.firstRow = height;
  result.lastRow = 0;
  for (int c = 0; c < chunks; ++c) {
    result.firstRow = std::min(result.firstRow, firstRow[std::size_t(c)]);
    result.lastRow = std::max(result.lastRow, lastRow[std::size_t(c)] + 1);
  }
  if (result.lastRow <= result.firstRow) result.firstRow = result.lastRow = 0;
  return result;
}

}  // namespace opensim::render
