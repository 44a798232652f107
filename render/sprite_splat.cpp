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

// Pixels p (along one axis) with a sample p + offset in [lo, hi), clipped to [from, to]
// (clamped as floats, so a sprite far off the frame converts no huge value to int).
inline void coveredRange(const Samples& s, float lo, float hi, int from, int to, int& first,
                         int& last) {
  const float a = float(from), b = float(to) + 1;
  first = int(std::clamp(std::ceil(lo - s.hi), a, b));
  last = int(std::clamp(std::ceil(hi - s.lo), a, b)) - 1;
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
struct Bilinear {
  const std::uint8_t* texel[4];
  float weight[4];
};
inline Bilinear bilinearOf(const image::Image& level, const Tap& tx, const Tap& ty, float w) {
  const std::uint8_t* r0 = level.rgba.data() + std::size_t(ty.i0) * std::size_t(level.width) * 4;
  const std::uint8_t* r1 = level.rgba.data() + std::size_t(ty.i1) * std::size_t(level.width) * 4;
  return {{r0 + 4 * tx.i0, r0 + 4 * tx.i1, r1 + 4 * tx.i0, r1 + 4 * tx.i1},
          {(1 - tx.w1) * (1 - ty.w1) * w, tx.w1 * (1 - ty.w1) * w, (1 - tx.w1) * ty.w1 * w,
           tx.w1 * ty.w1 * w}};
}
// Channel k of the trilinear sample (one or two levels' footprints), in 0..255 units.
inline float channel(const Bilinear* f, int levels, int k) {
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

// A window coordinate snapped to llvmpipe's vertex grid (8 sub-pixel bits).
constexpr float kSubPixel = 256;
inline float snap(float v) {
  return std::floor(v * kSubPixel + 0.5f) / kSubPixel;
}

// One pixel of a sprite's footprint: its samples covered (0: nothing to add) and the texture
// sample at its centre, channels in 0..255 units.
struct Texel {
  float t[4];
  std::uint8_t covered;
};

// The pixels [x, x + w) x [y, y + h) a sprite covers, rows bottom-up.
struct Footprint {
  int x = 0, y = 0, w = 0, h = 0;
  std::vector<Texel> texels;
};

// The per-column taps and sample masks computeFootprint reuses from sprite to sprite.
struct Scratch {
  std::vector<Tap> cols[2];
  std::vector<unsigned> colMasks;
};

// The footprint of the quad with left edge x0, top edge y1 and side `side` (window
// coordinates), over the pixels [cx0, cx1] x [cy0, cy1] only. A texture whose colour is the
// same at every texel (constantRgb, else null) is sampled for alpha only: the filtered colour
// is that colour (a quarter of the fetches).
void computeFootprint(const MipChain& texture, const float* constantRgb, const Samples& samples,
                      float x0, float y1, float side, int cx0, int cx1, int cy0, int cy1,
                      Scratch& scratch, Footprint& out) {
  int px0, px1, py0, py1;
  coveredRange(samples, x0, x0 + side, cx0, cx1, px0, px1);
  coveredRange(samples, y1 - side, y1, cy0, cy1, py0, py1);
  out.x = px0;
  out.y = py0;
  out.w = std::max(0, px1 - px0 + 1);
  out.h = std::max(0, py1 - py0 + 1);
  out.texels.assign(std::size_t(out.w) * std::size_t(out.h), Texel{});
  if (out.texels.empty()) return;
  const LevelPair lv = levelsFor(texture, side);
  const int levelsUsed = lv.w1 > 0 ? 2 : 1;
  const image::Image* level[2] = {&texture.levels[std::size_t(lv.l0)],
                                  &texture.levels[std::size_t(lv.l1)]};
  const float weight[2] = {1 - lv.w1, lv.w1};
  for (int l = 0; l < levelsUsed; ++l) {
    scratch.cols[l].clear();
    for (int px = px0; px <= px1; ++px)
      scratch.cols[l].push_back(tapAt((float(px) + 0.5f - x0) / side, level[l]->width));
  }
  scratch.colMasks.clear();
  for (int px = px0; px <= px1; ++px)
    scratch.colMasks.push_back(sampleMask(samples, samples.x, px, x0, x0 + side));
  Texel* texel = out.texels.data();
  for (int py = py0; py <= py1; ++py) {
    const float t = (y1 - (float(py) + 0.5f)) / side;  // t = 0 at the quad's top
    Tap rows[2];
    for (int l = 0; l < levelsUsed; ++l) rows[l] = tapAt(t, level[l]->height);
    const unsigned rowMask = sampleMask(samples, samples.y, py, y1 - side, y1);
    for (int px = px0; px <= px1; ++px, ++texel) {
      const int covered = kBits[(rowMask & scratch.colMasks[std::size_t(px - px0)]) & 15u];
      if (covered == 0) continue;
      Bilinear f[2];
      for (int l = 0; l < levelsUsed; ++l)
        f[l] = bilinearOf(*level[l], scratch.cols[l][std::size_t(px - px0)], rows[l], weight[l]);
      if (constantRgb) {
        for (int k = 0; k < 3; ++k) texel->t[k] = constantRgb[k];
        texel->t[3] = channel(f, levelsUsed, 3);
      } else {
        for (int k = 0; k < 4; ++k) texel->t[k] = channel(f, levelsUsed, k);
      }
      // No alpha, nothing added (whatever the colour): skipped like an uncovered pixel.
      texel->covered = texel->t[3] > 0 ? std::uint8_t(covered) : 0;
    }
  }
}

// Adds one texel's blend bytes to a pixel: the fragment (colour x texel, alpha x texel
// alpha) as unorm8, then src x alpha, then the pixel's share of its n = 1 << shift samples,
// round(covered x add / n), saturated. Without branches: an uncovered texel or a zero alpha
// adds 0 (mul255(x, 0) = 0, and (0 + n / 2) >> shift = 0), and all n covered adds `add`.
inline void addTexel(std::uint8_t* out, const Texel& texel, const float* col, unsigned shift) {
  const unsigned alpha = toUnorm8(col[3] * texel.t[3]);
  const unsigned covered = texel.covered, half = (1u << shift) >> 1;
  for (int k = 0; k < 3; ++k) {
    const unsigned add = mul255(toUnorm8(col[k] * texel.t[k]), alpha);
    out[k] = saturatingAdd(out[k], (covered * add + half) >> shift);
  }
}

// Adds footprint f, moved by (dx, dy) pixels, to target over the pixels [cx0, cx1] x
// [cy0, cy1] only.
void addFootprint(const Footprint& f, int dx, int dy, int cx0, int cx1, int cy0, int cy1,
                  const float* col, unsigned shift, image::Image& target) {
  const int x0 = std::max(cx0, f.x + dx), x1 = std::min(cx1, f.x + dx + f.w - 1);
  const int y0 = std::max(cy0, f.y + dy), y1 = std::min(cy1, f.y + dy + f.h - 1);
  for (int y = y0; y <= y1; ++y) {
    const Texel* texel =
        f.texels.data() + std::size_t(y - f.y - dy) * std::size_t(f.w) + std::size_t(x0 - f.x - dx);
    std::uint8_t* out = target.pixel(x0, y);
    for (int x = x0; x <= x1; ++x, ++texel, out += 4) addTexel(out, *texel, col, shift);
  }
}

// The colour of every texel of every level, in 0..255 units, if it is one colour; else false.
bool constantColour(const MipChain& texture, float rgb[3]) {
  const std::uint8_t* first = texture.levels.front().rgba.data();
  for (const image::Image& level : texture.levels)
    for (std::size_t i = 0; i < level.rgba.size(); i += 4)
      if (level.rgba[i] != first[0] || level.rgba[i + 1] != first[1] ||
          level.rgba[i + 2] != first[2])
        return false;
  for (int k = 0; k < 3; ++k) rgb[k] = float(first[k]);
  return true;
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
  float rgb[3];
  const float* constantRgb = constantColour(texture, rgb) ? rgb : nullptr;

  // 1. Project each sprite, its corners snapped, and count it in every band its rows cross.
  parallel(chunks, [&](int c) {
    const std::size_t begin = std::size_t(c) * kChunk, end = std::min(n, begin + kChunk);
    std::uint32_t* counts = bandCounts_.data() + std::size_t(c) * std::size_t(bands);
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector4f clip =
          vp * Eigen::Vector4f(centres[i].x(), centres[i].y(), centres[i].z(), 1);
      if (!(clip.w() > 0) || clip.z() < -clip.w() || clip.z() > clip.w()) continue;
      const float exactSide = size * unitPixels / clip.w();
      if (exactSide > maxPixels) {
        taken_[i] = 2;
        continue;
      }
      const float cx = (clip.x() / clip.w() + 1) * 0.5f * float(width);
      const float cy = (clip.y() / clip.w() + 1) * 0.5f * float(height);
      const float half = 0.5f * exactSide;
      const float x0 = snap(cx - half), y1 = snap(cy + half);
      const float side = snap(cx + half) - x0;  // the same in y (a square, as GL's quad)
      if (!(side > 0)) continue;                // under a grid step: no sample is covered
      int px0, px1, py0, py1;
      coveredRange(samples, x0, x0 + side, 0, width - 1, px0, px1);
      coveredRange(samples, y1 - side, y1, 0, height - 1, py0, py1);
      if (px0 > px1 || py0 > py1) continue;
      taken_[i] = 1;
      projected_[i] = {x0, y1, side};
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
      coveredRange(samples, p.y1 - p.side, p.y1, 0, height - 1, py0, py1);
      const Color& col = colours[colours.size() == 1 ? 0 : i];
      const Binned entry{p, {col[0], col[1], col[2], col[3]}};
      for (int b = py0 / kBandRows; b <= py1 / kBandRows; ++b) binned_[cursor[b]++] = entry;
    }
  });

  // 3. Each band adds its sprites' footprints in its rows.
  const unsigned shift = samples.n == 4 ? 2 : 0;  // the sample counts are 1 and 4
  parallel(bands, [&](int b) {
    const int rowLo = b * kBandRows, rowHi = std::min(height, rowLo + kBandRows) - 1;
    Scratch scratch;
    Footprint footprint;
    for (std::uint32_t e = bandBegin[std::size_t(b)]; e < bandBegin[std::size_t(b) + 1]; ++e) {
      const Projected& p = binned_[e].at;
      computeFootprint(texture, constantRgb, samples, p.x0, p.y1, p.side, 0, width - 1, rowLo,
                       rowHi, scratch, footprint);
      addFootprint(footprint, 0, 0, 0, width - 1, rowLo, rowHi, binned_[e].colour, shift, target);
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
