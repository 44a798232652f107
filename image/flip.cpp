#include "image/flip.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "image/compare_fastmath.h"
#include "image/compare_filter.h"
#include "image/compare_pixels.h"

namespace opensim::image {

namespace {

using detail::fastPow;
using detail::fastSqrt;
using detail::maxf;
using detail::minf;
using detail::select;

constexpr double kPi = std::numbers::pi;
using Mat3 = std::array<std::array<double, 3>, 3>;

// sRGB (D65) linear RGB <-> XYZ, and the D65 white, as in the reference code.
constexpr Mat3 kRgbToXyz = {{{10135552.0 / 24577794, 8788810.0 / 24577794, 4435075.0 / 24577794},
                             {2613072.0 / 12288897, 8788810.0 / 12288897, 887015.0 / 12288897},
                             {1425312.0 / 73733382, 8788810.0 / 73733382, 70074185.0 / 73733382}}};
constexpr Mat3 kXyzToRgb = {{{3.241003275, -1.537398934, -0.498615861},
                             {-0.969224334, 1.875930071, 0.041554224},
                             {0.055639423, -0.204011202, 1.057148933}}};
constexpr std::array<double, 3> kWhite = {0.950428545, 1.0, 1.088900371};

// Contrast sensitivity as sums of Gaussians a*sqrt(pi/b)*exp(-pi^2 x^2 / b), x in degrees,
// for the achromatic (Y), red-green (Cx) and blue-yellow (Cz) channels.
constexpr std::array<double, 3> kA1 = {1.0, 1.0, 34.1}, kB1 = {0.0047, 0.0053, 0.04};
constexpr std::array<double, 3> kA2 = {0.0, 0.0, 13.5}, kB2 = {1e-5, 1e-5, 0.025};
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kFeatureWidth = 0.082, kQf = 0.5;

double labF(double t) {
  constexpr double d = 6.0 / 29;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
}

// Hunt-adjusted L*a*b* of a linear RGB colour.
std::array<double, 3> huntLab(const std::array<double, 3>& rgb) {
  std::array<double, 3> f{};
  for (int i = 0; i < 3; ++i) {
    const double v = kRgbToXyz[i][0] * rgb[0] + kRgbToXyz[i][1] * rgb[1] + kRgbToXyz[i][2] * rgb[2];
    f[i] = labF(v / kWhite[i]);
  }
  const double L = 116 * f[1] - 16;
  return {L, 0.01 * L * 500 * (f[0] - f[1]), 0.01 * L * 200 * (f[1] - f[2])};
}

// Every constant the per-pixel loops need, as floats, in one trivially copyable block.
struct Constants {
  float toYCxCz[3][3];                    // linear RGB -> (Y, Cx, Cz), plus -16 on Y
  float toRgb[3][3];                      // filtered (Y, Cx, Cz) -> linear RGB ...
  float toRgbOffset[3];                   // ... + this offset
  float toLab[3][3];                      // linear RGB -> XYZ / white
  float pccmax, pt, slopeLow, slopeHigh;  // the colour remap's two lines
};

Constants makeConstants() {
  Constants c{};
  for (int j = 0; j < 3; ++j) {
    const double x = kRgbToXyz[0][j] / kWhite[0], y = kRgbToXyz[1][j],
                 z = kRgbToXyz[2][j] / kWhite[2];
    c.toYCxCz[0][j] = static_cast<float>(116 * y);
    c.toYCxCz[1][j] = static_cast<float>(500 * (x - y));
    c.toYCxCz[2][j] = static_cast<float>(200 * (y - z));
    for (int i = 0; i < 3; ++i) c.toLab[i][j] = static_cast<float>(kRgbToXyz[i][j] / kWhite[i]);
  }
  // XYZ = white * (Y' + Cx/500, Y', Y' - Cz/200) with Y' = (Y + 16) / 116.
  for (int i = 0; i < 3; ++i) {
    const double m0 = kXyzToRgb[i][0] * kWhite[0], m1 = kXyzToRgb[i][1],
                 m2 = kXyzToRgb[i][2] * kWhite[2];
    c.toRgb[i][0] = static_cast<float>((m0 + m1 + m2) / 116);
    c.toRgb[i][1] = static_cast<float>(m0 / 500);
    c.toRgb[i][2] = static_cast<float>(-m2 / 200);
    c.toRgbOffset[i] = static_cast<float>((m0 + m1 + m2) * 16 / 116);
  }
  const double cmax = std::pow(flipMaxHyAB(), kQc), pccmax = kPc * cmax;
  c.pccmax = static_cast<float>(pccmax);
  c.pt = static_cast<float>(kPt);
  c.slopeLow = static_cast<float>(kPt / pccmax);
  c.slopeHigh = static_cast<float>((1 - kPt) / (cmax - pccmax));
  return c;
}

const Constants& constants() {
  static const Constants c = makeConstants();
  return c;
}

const std::array<float, 256>& srgbToLinear() {
  static const std::array<float, 256> lut = [] {
    std::array<float, 256> t{};
    for (int v = 0; v < 256; ++v) {
      const double s = v / 255.0;
      t[v] = static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return lut;
}

struct Kernels {
  int radius = 0;
  std::vector<float> y, cx, cz1, cz2;  // spatial (colour) filters
  std::vector<float> g, dg, ddg;       // feature filters (Gaussian and its derivatives)
  std::vector<float> gY, dgY, ddgY;    // the same scaled by 1/116, to read Y (see below)
};

// Filter radius per pixel-per-degree: the colour filters reach 3 sigma of the widest
// Gaussian of kA/kB (b = 0.04), the feature filters 3 sigma of 0.5 kFeatureWidth ppd.
const double kColourReach = 3 * std::sqrt(0.04 / (2 * kPi * kPi));
const double kFeatureReach = 3 * 0.5 * kFeatureWidth;
constexpr int kMaxRadius = 255;  // 511 taps: the widest filter the strip pass is built for

// Both filter families padded with zeros to one radius, so one streaming pass runs them all.
// ppd must be at most flipMaxPixelsPerDegree() (checked before any size is computed).
Kernels makeKernels(double ppd) {
  const int rs = static_cast<int>(std::ceil(kColourReach * ppd));
  const double sigma = 0.5 * kFeatureWidth * ppd;
  const int rf = static_cast<int>(std::ceil(kFeatureReach * ppd));
  Kernels k;
  k.radius = std::max(rs, rf);
  const size_t taps = static_cast<size_t>(2 * k.radius + 1);
  for (auto* v : {&k.y, &k.cx, &k.cz1, &k.cz2, &k.g, &k.dg, &k.ddg}) v->assign(taps, 0.0f);

  std::vector<double> y(taps), cx(taps), cz1(taps), cz2(taps), g(taps), dg(taps), ddg(taps);
  double sy = 0, scx = 0, s1 = 0, s2 = 0, sg = 0, dgPos = 0, dgNeg = 0, ddgPos = 0, ddgNeg = 0;
  auto gauss = [](double x2, double a, double b) {
    return a * std::sqrt(kPi / b) * std::exp(-kPi * kPi * x2 / b);
  };
  // The blue-yellow filter is a sum of two 2-D Gaussians; each factors into 1-D halves
  // sqrt(a sqrt(pi/b)) exp(...), normalised together so the 2-D kernel sums to one.
  auto half = [](double x2, double a, double b) {
    return std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPi * kPi * x2 / b);
  };
  for (int i = -rs; i <= rs; ++i) {
    const size_t t = static_cast<size_t>(i + k.radius);
    const double x2 = (i / ppd) * (i / ppd);
    sy += y[t] = gauss(x2, kA1[0], kB1[0]);
    scx += cx[t] = gauss(x2, kA1[1], kB1[1]);
    s1 += cz1[t] = half(x2, kA1[2], kB1[2]);
    s2 += cz2[t] = half(x2, kA2[2], kB2[2]);
  }
  for (int i = -rf; i <= rf; ++i) {
    const size_t t = static_cast<size_t>(i + k.radius);
    const double e = std::exp(-double(i) * i / (2 * sigma * sigma));
    sg += g[t] = e;
    dg[t] = -i * e;
    ddg[t] = (double(i) * i / (sigma * sigma) - 1) * e;
    (dg[t] > 0 ? dgPos : dgNeg) += std::abs(dg[t]);
    (ddg[t] > 0 ? ddgPos : ddgNeg) += std::abs(ddg[t]);
  }
  const double czNorm = std::sqrt(s1 * s1 + s2 * s2);
  // The feature filters act on luminance in [0, 1], which is (Y + 16) / 116: scaling them
  // by 1/116 lets them read Y directly, and the +16/116 cancels because every derivative
  // filter sums to zero (the Gaussian's offset only ever meets a derivative afterwards).
  for (size_t t = 0; t < taps; ++t) {
    k.y[t] = static_cast<float>(y[t] / sy);
    k.cx[t] = static_cast<float>(cx[t] / scx);
    k.cz1[t] = static_cast<float>(cz1[t] / czNorm);
    k.cz2[t] = static_cast<float>(cz2[t] / czNorm);
    k.g[t] = static_cast<float>(g[t] / sg);
    k.dg[t] = static_cast<float>(dg[t] / (dg[t] > 0 ? dgPos : dgNeg));
    k.ddg[t] = static_cast<float>(ddg[t] / (ddg[t] > 0 ? ddgPos : ddgNeg));
  }
  k.gY = k.g, k.dgY = k.dg, k.ddgY = k.ddg;
  for (auto* v : {&k.gY, &k.dgY, &k.ddgY})
    for (float& x : *v) x /= 116.0f;
  return k;
}

typedef float v4 __attribute__((vector_size(16)));  // (Y, Cx, Cz, unused)

// byte -> its (Y, Cx, Cz) contribution, per channel: Y, Cx and Cz are linear in linear RGB,
// so a pixel is the sum of three table rows (the -16 of Y rides on the red table).
struct OpponentTables {
  v4 t[3][256];
};

const OpponentTables& opponentTables() {
  static const OpponentTables tables = [] {
    OpponentTables o{};
    const Constants& c = constants();
    const auto& lin = srgbToLinear();
    for (int ch = 0; ch < 3; ++ch)
      for (int v = 0; v < 256; ++v) {
        o.t[ch][v] = v4{c.toYCxCz[0][ch] * lin[v] - (ch == 0 ? 16.0f : 0.0f),
                        c.toYCxCz[1][ch] * lin[v], c.toYCxCz[2][ch] * lin[v], 0.0f};
      }
    return o;
  }();
  return tables;
}

// Converts columns clamp(xStart + j) of row y of one image to Y, Cx, Cz rows.
static_assert(std::endian::native == std::endian::little, "toYCxCzRow reads RGBA as one word");
void toYCxCzRow(const Image& img, int y, int xStart, int count, float* __restrict Y,
                float* __restrict Cx, float* __restrict Cz) {
  const OpponentTables& o = opponentTables();
  const std::uint8_t* row = img.pixel(0, y);
  for (int j = 0; j < count; ++j) {
    const std::uint8_t* p = row + 4 * std::clamp(xStart + j, 0, img.width - 1);
    std::uint32_t px;
    std::memcpy(&px, p, 4);  // one load; RGBA in memory order (little-endian)
    v4 s;
    if ((px >> 24) == 255) {  // opaque: the usual case, no association
      s = o.t[0][px & 255] + o.t[1][(px >> 8) & 255] + o.t[2][(px >> 16) & 255];
    } else {
      s = o.t[0][detail::associated(p, 0)] + o.t[1][detail::associated(p, 1)] +
          o.t[2][detail::associated(p, 2)];
    }
    Y[j] = s[0], Cx[j] = s[1], Cz[j] = s[2];
  }
}

inline float labFFast(float t) {
  constexpr float d3 = 216.0f / 24389.0f, factor = 841.0f / 108.0f, term = 4.0f / 29.0f;
  return select(t > d3, detail::fastCbrt(t), t * factor + term);
}

// Filtered (Y, Cx, Cz) -> clamped linear RGB -> Hunt-adjusted L*a*b*.
inline void huntLabFast(const Constants& c, float Y, float Cx, float Cz, float& L, float& A,
                        float& B) {
  float rgb[3];
  for (int i = 0; i < 3; ++i) {
    const float v = c.toRgb[i][0] * Y + c.toRgb[i][1] * Cx + c.toRgb[i][2] * Cz + c.toRgbOffset[i];
    rgb[i] = minf(maxf(v, 0.0f), 1.0f);
  }
  float f[3];
  for (int i = 0; i < 3; ++i)
    f[i] = labFFast(c.toLab[i][0] * rgb[0] + c.toLab[i][1] * rgb[1] + c.toLab[i][2] * rgb[2]);
  L = 116.0f * f[1] - 16.0f;
  A = 0.01f * L * 500.0f * (f[0] - f[1]);
  B = 0.01f * L * 200.0f * (f[1] - f[2]);
}

// Per image and pixel: Hunt-adjusted L*a*b* of the filtered colour, and the edge and point
// strengths. One out-of-line function serves both images, so identical inputs give
// bit-identical outputs (inlined twice, FMA contraction could differ between the copies,
// and FLIP of an image with itself would not be exactly zero).
struct PerImage {
  float *L, *A, *B, *edge, *point;
};

// Inputs: the filtered rows of one image. Every pointer is a restrict parameter, so the
// vectoriser needs no run-time alias checks (GCC honours restrict on parameters).
OPENSIM_IMAGE_HOT
void perImageRow(const float* __restrict Y, const float* __restrict Cx, const float* __restrict Cz1,
                 const float* __restrict Cz2, const float* __restrict dx,
                 const float* __restrict ddx, const float* __restrict dy,
                 const float* __restrict ddy, float* __restrict L, float* __restrict A,
                 float* __restrict B, float* __restrict edge, float* __restrict point, int n) {
  const Constants& c = constants();
  for (int i = 0; i < n; ++i) {
    huntLabFast(c, Y[i], Cx[i], Cz1[i] + Cz2[i], L[i], A[i], B[i]);
    edge[i] = fastSqrt(dx[i] * dx[i] + dy[i] * dy[i]);
    point[i] = fastSqrt(ddx[i] * ddx[i] + ddy[i] * ddy[i]);
  }
}

// rows: Y, Cx, Cz1, Cz2, dx, ddx, dy, ddy of one image.
void perImageRow(const float* const* rows, const PerImage& out, int n) {
  perImageRow(rows[0], rows[1], rows[2], rows[3], rows[4], rows[5], rows[6], rows[7], out.L, out.A,
              out.B, out.edge, out.point, n);
}

OPENSIM_IMAGE_HOT
void flipRow(const PerImage& r, const PerImage& t, float* __restrict out, int n) {
  const Constants& c = constants();
  const float* __restrict L1 = r.L, * __restrict A1 = r.A, * __restrict B1 = r.B, * __restrict e1 = r.edge, * __restrict p1 = r.point;
  const float* __restrict L2 = t.L, * __restrict A2 = t.A, * __restrict B2 = t.B, * __restrict e2 = t.edge, * __restrict p2 = t.point;
  for (int i = 0; i < n; ++i) {
    const float dA = A1[i] - A2[i], dB = B1[i] - B2[i];
    const float hyab = std::fabs(L1[i] - L2[i]) + fastSqrt(dA * dA + dB * dB);
    const float d = fastPow(hyab, 0.7f);
    // The remap is piecewise linear, continuous and concave: the lower of its two lines.
    const float colour = minf(d * c.slopeLow, c.pt + (d - c.pccmax) * c.slopeHigh);
    const float edge = std::fabs(e1[i] - e2[i]);
    const float point = std::fabs(p1[i] - p2[i]);
    const float feature = fastSqrt(maxf(edge, point) * 0.707106781f);  // ^kQf = 0.5
    out[i] = fastPow(colour, 1.0f - feature);
  }
}

}  // namespace

double flipMaxPixelsPerDegree() {
  return kMaxRadius / std::max(kColourReach, kFeatureReach);
}

double flipMaxHyAB() {
  const auto green = huntLab({0, 1, 0}), blue = huntLab({0, 0, 1});
  return std::abs(green[0] - blue[0]) + std::hypot(green[1] - blue[1], green[2] - blue[2]);
}

double flipColorErrorForHyAB(double hyab) {
  const double cmax = std::pow(flipMaxHyAB(), kQc), pccmax = kPc * cmax;
  const double d = std::pow(hyab, kQc);
  return d < pccmax ? d * kPt / pccmax : kPt + (d - pccmax) / (cmax - pccmax) * (1 - kPt);
}

std::vector<float> flipErrorMap(const Image& reference, const Image& test, double pixelsPerDegree) {
  if (reference.width != test.width || reference.height != test.height) {
    throw std::invalid_argument(
        "flipErrorMap: image sizes differ (" + std::to_string(reference.width) + "x" +
        std::to_string(reference.height) + " vs " + std::to_string(test.width) + "x" +
        std::to_string(test.height) + ")");
  }
  if (!(pixelsPerDegree > 0) || !std::isfinite(pixelsPerDegree)) {
    throw std::invalid_argument("flipErrorMap: pixelsPerDegree must be positive, got " +
                                std::to_string(pixelsPerDegree));
  }
  static_assert(kQf == 0.5, "flipRow takes the feature power as a square root");
  const int w = reference.width, h = reference.height;
  std::vector<float> map(static_cast<size_t>(w) * h);
  if (map.empty()) return map;
  if (pixelsPerDegree > flipMaxPixelsPerDegree()) {
    throw std::invalid_argument("flipErrorMap: pixelsPerDegree " + std::to_string(pixelsPerDegree) +
                                " needs filters wider than 511 taps (at most " +
                                std::to_string(flipMaxPixelsPerDegree()) + ")");
  }
  const Kernels k = makeKernels(pixelsPerDegree);
  // Inputs: Y, Cx, Cz of the reference (0-2) and of the test (3-5).
  // Horizontal stages per image (base b = 0 or 7): on Y the colour filter, g and ddg (all
  // symmetric, so one paired pass over Y feeds the three), dg (antisymmetric), then Cx,
  // then Cz twice.
  // Vertical stages per image: Y, Cx, Cz1, Cz2, then dx = g(dgH), ddx = g(ddgH),
  // dy = dg(gH), ddy = ddg(gH).
  detail::SeparablePlan plan;
  plan.radius = k.radius;
  plan.inputs = 6;
  for (int img = 0; img < 2; ++img) {
    const int in = 3 * img;
    plan.horizontal.insert(plan.horizontal.end(), {{in, k.y.data()},
                                                   {in, k.gY.data()},
                                                   {in, k.ddgY.data()},
                                                   {in, k.dgY.data()},
                                                   {in + 1, k.cx.data()},
                                                   {in + 2, k.cz1.data()},
                                                   {in + 2, k.cz2.data()}});
  }
  for (int img = 0; img < 2; ++img) {
    const int b = 7 * img;
    plan.vertical.insert(plan.vertical.end(), {{b, k.y.data()},
                                               {b + 4, k.cx.data()},
                                               {b + 5, k.cz1.data()},
                                               {b + 6, k.cz2.data()},
                                               {b + 3, k.g.data()},
                                               {b + 2, k.g.data()},
                                               {b + 1, k.dg.data()},
                                               {b + 1, k.ddg.data()}});
  }
  auto source = [&](int y, int xStart, int count, float* const* rows) {
    detail::prefetchRow(reference, y + 1, xStart, count);
    detail::prefetchRow(test, y + 1, xStart, count);
    toYCxCzRow(reference, y, xStart, count, rows[0], rows[1], rows[2]);
    toYCxCzRow(test, y, xStart, count, rows[3], rows[4], rows[5]);
  };
  // Strips are independent and write disjoint columns of the map: split them between
  // threads (the same arithmetic per strip, so the map is the same bit for bit).
  auto runStrips = [&](int first, int end) {
    std::vector<float> scratch(10 * detail::kStripWidth);
    auto part = [&](int i) { return &scratch[static_cast<size_t>(i) * detail::kStripWidth]; };
    const PerImage r{part(0), part(1), part(2), part(3), part(4)};
    const PerImage t{part(5), part(6), part(7), part(8), part(9)};
    auto sink = [&](int y, int x0, int n, const float* const* rows) {
      perImageRow(rows, r, n);
      perImageRow(rows + 8, t, n);
      flipRow(r, t, &map[static_cast<size_t>(y) * w + x0], n);
    };
    detail::runSeparable(w, h, plan, source, sink, first, end);
  };
  const int strips = detail::stripCount(w);
  const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, std::min(strips, 8));
  // An exception in a worker (bad_alloc) is carried to the caller, not std::terminate; so is a
  // thread that cannot start, after the started ones are joined.
  std::vector<std::exception_ptr> failures(static_cast<size_t>(threads));
  auto worker = [&](int index) {
    try {
      runStrips(strips * index / threads, strips * (index + 1) / threads);
    } catch (...) {
      failures[static_cast<size_t>(index)] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  try {
    for (int index = 1; index < threads; ++index) helpers.emplace_back(worker, index);
  } catch (...) {
    for (auto& helper : helpers) helper.join();
    throw;
  }
  worker(0);
  for (auto& helper : helpers) helper.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
  return map;
}

}  // namespace opensim::image
