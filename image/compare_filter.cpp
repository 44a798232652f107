#include "image/compare_filter.h"

#include <array>
#include <cstring>

#include "image/compare_fastmath.h"

namespace opensim::image::detail {

namespace {

// Eight floats, as a GCC/Clang vector: one AVX register in the x86-64-v3 clone, two SSE
// registers in the baseline one.
typedef float v8 __attribute__((vector_size(32)));

// M kernels over the same source rows, V vectors (8V floats) per block: the M * V sums
// stay in registers across all taps, so each block is stored once, not once per tap.
// M * V = 8 keeps eight independent FMA chains in flight without spilling.
// Always inlined, so that each clone of the caller compiles it for its own instruction set.
template <int M, int V>
[[gnu::always_inline]] inline void blocked(float* const* out, const float* const* w,
                                           const float* const* src, const int* active, int nActive,
                                           int n) {
  constexpr int B = 8 * V;
  for (int i = 0; i < n; i += B) {
    v8 acc[M][V] = {};
    for (int a = 0; a < nActive; ++a) {
      const int k = active[a];
      const float* s = src[k] + i;
      v8 x[V];
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) std::memcpy(&x[v], s + 8 * v, sizeof(v8));  // unaligned load
#pragma GCC unroll 4
      for (int m = 0; m < M; ++m) {
        const float wk = w[m][k];
#pragma GCC unroll 8
        for (int v = 0; v < V; ++v) acc[m][v] += wk * x[v];
      }
    }
#pragma GCC unroll 4
    for (int m = 0; m < M; ++m)
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) std::memcpy(out[m] + i + 8 * v, &acc[m][v], sizeof(v8));
  }
}

// The same for kernels that are all symmetric (Parity = 1) or all antisymmetric (-1):
// taps k and 2r - k share a weight (up to sign), so their rows are added (or subtracted)
// first and multiplied once, which halves the multiply-adds.
template <int M, int V, int Parity>
[[gnu::always_inline]] inline void paired(float* const* out, const float* const* w,
                                          const float* const* src, const int* active, int nActive,
                                          int centre, int n) {
  constexpr int B = 8 * V;
  for (int i = 0; i < n; i += B) {
    v8 acc[M][V] = {};
    for (int a = 0; a < nActive; ++a) {
      const int k = active[a];  // k < centre
      const float* s = src[k] + i;
      const float* t = src[2 * centre - k] + i;
      v8 x[V];
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) {
        v8 p, q;
        std::memcpy(&p, s + 8 * v, sizeof(v8));
        std::memcpy(&q, t + 8 * v, sizeof(v8));
        x[v] = Parity > 0 ? p + q : p - q;
      }
#pragma GCC unroll 4
      for (int m = 0; m < M; ++m) {
        const float wk = w[m][k];
#pragma GCC unroll 8
        for (int v = 0; v < V; ++v) acc[m][v] += wk * x[v];
      }
    }
    if (Parity > 0) {  // the centre tap (an antisymmetric kernel is zero there)
      const float* s = src[centre] + i;
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) {
        v8 p;
        std::memcpy(&p, s + 8 * v, sizeof(v8));
#pragma GCC unroll 4
        for (int m = 0; m < M; ++m) acc[m][v] += w[m][centre] * p;
      }
    }
#pragma GCC unroll 4
    for (int m = 0; m < M; ++m)
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) std::memcpy(out[m] + i + 8 * v, &acc[m][v], sizeof(v8));
  }
}

template <int Parity>
[[gnu::always_inline]] inline void dispatch(float* const* out, const float* const* w, int m,
                                            const float* const* src, const int* active, int nActive,
                                            int centre, int n) {
  switch (m) {
    case 1:
      paired<1, 8, Parity>(out, w, src, active, nActive, centre, n);
      break;
    case 2:
      paired<2, 4, Parity>(out, w, src, active, nActive, centre, n);
      break;
    case 3:
      paired<3, 2, Parity>(out, w, src, active, nActive, centre, n);
      break;
    default:
      paired<4, 2, Parity>(out, w, src, active, nActive, centre, n);
      break;
  }
}

// Two output rows at once from taps + 1 source rows: out0 = sum w[k] src[k], out1 =
// sum w[k] src[k + 1]. Each source row is loaded once for both, which halves the loads
// of the vertical pass (whose rows, unlike the horizontal pass's, are not in registers).
template <int M, int V>
[[gnu::always_inline]] inline void blockedTwo(float* const* out0, float* const* out1,
                                              const float (*w0)[kMaxTaps + 1],
                                              const float (*w1)[kMaxTaps + 1],
                                              const float* const* src, const int* active,
                                              int nActive, int n) {
  constexpr int B = 8 * V;
  for (int i = 0; i < n; i += B) {
    v8 acc0[M][V] = {}, acc1[M][V] = {};
    for (int a = 0; a < nActive; ++a) {
      const int t = active[a];
      const float* s = src[t] + i;
      v8 x[V];
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) std::memcpy(&x[v], s + 8 * v, sizeof(v8));
#pragma GCC unroll 4
      for (int m = 0; m < M; ++m) {
        const float u = w0[m][t], z = w1[m][t];
#pragma GCC unroll 8
        for (int v = 0; v < V; ++v) {
          acc0[m][v] += u * x[v];
          acc1[m][v] += z * x[v];
        }
      }
    }
#pragma GCC unroll 4
    for (int m = 0; m < M; ++m)
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) {
        std::memcpy(out0[m] + i + 8 * v, &acc0[m][v], sizeof(v8));
        std::memcpy(out1[m] + i + 8 * v, &acc1[m][v], sizeof(v8));
      }
  }
}

OPENSIM_IMAGE_HOT
void sumOfScaledRowsTwoImpl(float* const* out0, float* const* out1, const float* const* w, int m,
                            const float* const* src, int taps, int n) {
  float w0[2][kMaxTaps + 1], w1[2][kMaxTaps + 1];  // weights of row t for each output
  std::array<int, kMaxTaps + 1> active;
  int nActive = 0;
  for (int t = 0; t <= taps; ++t) {
    bool any = false;
    for (int j = 0; j < m; ++j) {
      w0[j][t] = t < taps ? w[j][t] : 0.0f;
      w1[j][t] = t > 0 ? w[j][t - 1] : 0.0f;
      any = any || w0[j][t] != 0.0f || w1[j][t] != 0.0f;
    }
    if (any) active[static_cast<size_t>(nActive++)] = t;
  }
  if (m == 1) {
    blockedTwo<1, 4>(out0, out1, w0, w1, src, active.data(), nActive, n);
  } else {
    blockedTwo<2, 2>(out0, out1, w0, w1, src, active.data(), nActive, n);
  }
}

OPENSIM_IMAGE_HOT
void sumOfScaledRowsImpl(float* const* out, const float* const* w, int m, const float* const* src,
                         int taps, int n, int parity) {
  std::array<int, kMaxTaps> active;  // taps where some kernel is nonzero
  int nActive = 0;
  const int last = parity != 0 ? taps / 2 : taps;  // paired: the first half only
  for (int k = 0; k < last; ++k) {
    bool any = false;
    for (int j = 0; j < m; ++j) any = any || w[j][k] != 0.0f;
    if (any) active[static_cast<size_t>(nActive++)] = k;
  }
  if (parity > 0) return dispatch<1>(out, w, m, src, active.data(), nActive, taps / 2, n);
  if (parity < 0) return dispatch<-1>(out, w, m, src, active.data(), nActive, taps / 2, n);
  switch (m) {
    case 1:
      blocked<1, 8>(out, w, src, active.data(), nActive, n);
      break;
    case 2:
      blocked<2, 4>(out, w, src, active.data(), nActive, n);
      break;
    case 3:
      blocked<3, 2>(out, w, src, active.data(), nActive, n);
      break;
    default:
      blocked<4, 2>(out, w, src, active.data(), nActive, n);
      break;
  }
}

}  // namespace

void sumOfScaledRows(float* const* out, const float* const* w, int m, const float* const* src,
                     int taps, int n, int parity) {
  sumOfScaledRowsImpl(out, w, m, src, taps, n, parity);
}

void sumOfScaledRowsTwo(float* const* out0, float* const* out1, const float* const* w, int m,
                        const float* const* src, int taps, int n) {
  sumOfScaledRowsTwoImpl(out0, out1, w, m, src, taps, n);
}

int kernelParity(const float* w, int taps) {
  bool symmetric = true, antisymmetric = true;
  for (int k = 0; k < taps; ++k) {
    symmetric = symmetric && w[k] == w[taps - 1 - k];
    antisymmetric = antisymmetric && w[k] == -w[taps - 1 - k];
  }
  return symmetric ? 1 : antisymmetric ? -1 : 0;
}

}  // namespace opensim::image::detail
