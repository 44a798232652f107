// Streaming separable filtering for the perceptual metrics (internal to opensim::image).
//
// SSIM and FLIP both blur many signals of two images with small separable kernels and
// then combine them per pixel. Doing that plane by plane would write and re-read tens
// of megabytes for a 1280x720 pair; instead the image is walked in vertical strips, each
// row is filtered horizontally into a ring of 2r+1 rows, and every output row is summed
// vertically from that ring and handed to the caller at once. Nothing leaves the cache,
// and nothing is allocated per pixel. Edges are clamped (the reference FLIP code does the
// same), so a constant image stays exactly constant.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace opensim::image::detail {

inline constexpr int kMaxTaps = 511;     // kernels up to radius 255
inline constexpr int kStripWidth = 256;  // columns per strip; a multiple of every block

// Strips of kStripWidth columns covering `width`.
inline int stripCount(int width) {
  return (width + kStripWidth - 1) / kStripWidth;
}

// For j < m <= 4: out[j][i] = sum over k < taps of w[j][k] * src[k][i], for i < n.
// Works in blocks of up to 64 columns, so it reads src[k][i] and writes out[j][i] up to
// i < n rounded up to 64: callers give rows with that much room (the values there are
// garbage and never used). Taps where every kernel is zero are skipped, so kernels padded
// with zeros to a common radius cost nothing extra. parity: 1 when every kernel is
// symmetric, -1 when every one is antisymmetric (see kernelParity), which halves the
// multiply-adds; 0 otherwise.
void sumOfScaledRows(float* const* out, const float* const* w, int m, const float* const* src,
                     int taps, int n, int parity = 0);

// Two output rows at once, for j < m <= 2: out0[j][i] = sum over k < taps of
// w[j][k] * src[k][i] and out1[j][i] = the same over src[k + 1] (taps + 1 source rows).
// Same room rules as sumOfScaledRows.
void sumOfScaledRowsTwo(float* const* out0, float* const* out1, const float* const* w, int m,
                        const float* const* src, int taps, int n);

// 1 if w[k] == w[taps-1-k] for all k, -1 if w[k] == -w[taps-1-k], else 0 (taps odd).
int kernelParity(const float* w, int taps);

struct SeparablePlan {
  int radius = 0;  // every kernel has 2 * radius + 1 taps
  int inputs = 0;  // rows the source fills per image row
  // Horizontal pass: (input row index, kernel) -> intermediate rows, in order.
  std::vector<std::pair<int, const float*>> horizontal;
  // Vertical pass: (intermediate index, kernel) -> output rows, in order.
  std::vector<std::pair<int, const float*>> vertical;
};

// source(y, xStart, count, float* const* rows): fill rows[i][j], j < count, with input i
//   of image row y at column clamp(xStart + j, 0, width - 1).
// sink(y, x0, n, const float* const* out): out[v][j] is vertical output v at (x0 + j, y);
//   rows hold kStripWidth values, the first n meaningful.
// Only the strips [firstStrip, endStrip) are filtered (all by default): strips are
// independent, so threads can share one image between them, each with its own sink state.
template <class Source, class Sink>
void runSeparable(int width, int height, const SeparablePlan& plan, Source&& source, Sink&& sink,
                  int firstStrip = 0, int endStrip = -1) {
  const int r = plan.radius, taps = 2 * r + 1, strip = kStripWidth;
  if (taps > kMaxTaps) throw std::invalid_argument("runSeparable: kernel radius above 255");
  const int padded = strip + 2 * r;
  const int ringRows = taps + 1;  // output rows come in pairs: y and y + 1
  const size_t nh = plan.horizontal.size(), nv = plan.vertical.size();
  std::vector<float> inputs(static_cast<size_t>(plan.inputs) * padded);
  std::vector<float> ring(nh * ringRows * strip);
  std::vector<float> outputs(2 * nv * strip);
  std::vector<float*> inputRows(plan.inputs), outputRows(2 * nv);
  std::vector<const float*> tapRows(taps + 1);
  for (int i = 0; i < plan.inputs; ++i) inputRows[i] = &inputs[static_cast<size_t>(i) * padded];
  for (size_t v = 0; v < 2 * nv; ++v) outputRows[v] = &outputs[v * strip];
  auto ringRow = [&](size_t stage, int imageRow) {
    return &ring[(stage * ringRows + static_cast<size_t>(imageRow % ringRows)) * strip];
  };
  // Consecutive stages reading the same row run together: one load, many sums. The
  // horizontal ones also need the same parity (paired taps), up to 4 kernels; the vertical
  // ones make two rows each, so up to 2 kernels.
  struct Group {
    size_t first;
    int count, parity;
  };
  auto groups = [&](const std::vector<std::pair<int, const float*>>& stages, bool vertical) {
    std::vector<Group> g;
    for (size_t s = 0; s < stages.size(); ++s) {
      const int parity = vertical ? 0 : kernelParity(stages[s].second, taps);
      if (!g.empty() && g.back().count < (vertical ? 2 : 4) && g.back().parity == parity &&
          stages[g.back().first].first == stages[s].first) {
        ++g.back().count;
      } else {
        g.push_back({s, 1, parity});
      }
    }
    return g;
  };
  const auto hGroups = groups(plan.horizontal, false), vGroups = groups(plan.vertical, true);
  float* outs[4];
  float* outs1[4];
  const float* kernels[4];

  const int lastX = endStrip < 0 ? width : std::min(width, endStrip * strip);
  for (int x0 = firstStrip * strip; x0 < lastX; x0 += strip) {
    const int n = std::min(strip, width - x0);
    int nextRow = 0;  // next image row to filter horizontally
    for (int y = 0; y < height; y += 2) {
      for (; nextRow <= std::min(height - 1, y + 1 + r); ++nextRow) {
        source(nextRow, x0 - r, n + 2 * r, inputRows.data());
        for (const auto& [first, count, parity] : hGroups) {
          const float* in = inputRows[plan.horizontal[first].first];
          for (int k = 0; k < taps; ++k) tapRows[k] = in + k;
          for (int j = 0; j < count; ++j) {
            outs[j] = ringRow(first + j, nextRow);
            kernels[j] = plan.horizontal[first + j].second;
          }
          sumOfScaledRows(outs, kernels, count, tapRows.data(), taps, n, parity);
        }
      }
      for (const auto& [first, count, parity] : vGroups) {
        const size_t h = static_cast<size_t>(plan.vertical[first].first);
        for (int k = 0; k <= taps; ++k)
          tapRows[k] = ringRow(h, std::clamp(y - r + k, 0, height - 1));
        for (int j = 0; j < count; ++j) {
          outs[j] = outputRows[first + j];
          outs1[j] = outputRows[nv + first + j];
          kernels[j] = plan.vertical[first + j].second;
        }
        sumOfScaledRowsTwo(outs, outs1, kernels, count, tapRows.data(), taps, n);
      }
      const float* const* out = outputRows.data();
      sink(y, x0, n, out);
      if (y + 1 < height) sink(y + 1, x0, n, out + nv);
    }
  }
}

}  // namespace opensim::image::detail
