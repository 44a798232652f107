#include "image/compare.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "image/compare_fastmath.h"
#include "image/compare_pixels.h"
#include "image/flip.h"
#include "image/ssim.h"

namespace opensim::image {

namespace {

using detail::channelError;

void requireNonNegative(const char* name, double v) {
  if (std::isnan(v) || v < 0) {
    throw std::invalid_argument(std::string("compare option ") + name +
                                " must be a number >= 0, got " + std::to_string(v));
  }
}

void requirePercent(const char* name, double v) {
  requireNonNegative(name, v);
  if (v > 100) {
    throw std::invalid_argument(std::string("compare option ") + name +
                                " is a percentage (0 to 100), got " + std::to_string(v));
  }
}

constexpr int kChunk = 4096;  // pixels; 4 * 255^2 * 4096 squared levels fit in int32

// Bytes to floats exactly as OpenImageIO converts them (v * (1.0f / 255)). Kept out of
// line: inlined beside the subtraction, FMA contraction would fuse the two roundings
// into one and change differences that sit on a threshold.
[[gnu::noinline]] OPENSIM_IMAGE_HOT void toFloats(const std::uint8_t* __restrict bytes,
                                                  float* __restrict out, int values) {
  for (int j = 0; j < values; ++j) out[j] = static_cast<float>(bytes[j]) * (1.0f / 255.0f);
}

OPENSIM_IMAGE_HOT
void absDifference(const float* __restrict x, const float* __restrict y, float* __restrict out,
                   int values) {
  for (int j = 0; j < values; ++j) out[j] = std::fabs(x[j] - y[j]);
}

struct ChunkStats {
  std::int32_t levels = 0, squares = 0;  // channel differences in levels (for mean, RMS)
  std::int32_t maxBits = 0;              // positive floats order like their bits
  std::int32_t overFail = 0, overWarn = 0;
};

OPENSIM_IMAGE_HOT
ChunkStats chunkStats(const float* __restrict f, int n, float fail, float warn) {
  std::int32_t levels = 0, squares = 0, maxBits = 0, overFail = 0, overWarn = 0;
  for (int i = 0; i < n; ++i) {
    const float* p = f + 4 * i;
    const float worst = detail::maxf(detail::maxf(p[0], p[1]), detail::maxf(p[2], p[3]));
    for (int c = 0; c < 4; ++c) {
      const std::int32_t d = static_cast<std::int32_t>(p[c] * 255.0f + 0.5f);  // exact level
      levels += d;
      squares += d * d;
    }
    overFail += worst > fail;
    overWarn += worst > warn;
    maxBits = std::max(maxBits, std::bit_cast<std::int32_t>(worst));
  }
  return {levels, squares, maxBits, overFail, overWarn};
}

// One pass over both images: idiff's figures and counts.
void pixelTier(const Image& e, const Image& a, const CompareOptions& o, CompareResult& r) {
  const float fail = static_cast<float>(o.fail), warn = static_cast<float>(o.warn);
  const size_t n = static_cast<size_t>(e.width) * e.height;
  std::int64_t levels = 0, squares = 0;
  std::int32_t maxBits = 0;
  size_t maxChunk = 0;
  long overFail = 0, overWarn = 0;
  std::vector<float> f(4 * static_cast<size_t>(kChunk)), fe(f.size()), fa(f.size());
  for (size_t start = 0; start < n; start += kChunk) {
    const int count = static_cast<int>(std::min<size_t>(kChunk, n - start));
    const std::uint8_t* pe = &e.rgba[4 * start];
    const std::uint8_t* pa = &a.rgba[4 * start];
    if (std::memcmp(pe, pa, 4 * static_cast<size_t>(count)) == 0) continue;
    toFloats(pe, fe.data(), 4 * count);  // alpha not yet associated: fixed up below
    toFloats(pa, fa.data(), 4 * count);
    absDifference(fe.data(), fa.data(), f.data(), 4 * count);
    for (int i = 0; i < count; ++i) {  // pixels not fully opaque: associate alpha
      if ((pe[4 * i + 3] & pa[4 * i + 3]) != 255) {
        for (int c = 0; c < 4; ++c)
          f[4 * static_cast<size_t>(i) + c] = channelError(pe + 4 * i, pa + 4 * i, c);
      }
    }
    const ChunkStats c = chunkStats(f.data(), count, fail, warn);
    levels += c.levels, squares += c.squares;
    overFail += c.overFail, overWarn += c.overWarn;
    if (c.maxBits > maxBits) maxBits = c.maxBits, maxChunk = start;
  }
  // The first pixel and channel with the largest difference, as idiff reports it: in the
  // first chunk that holds it, scanning pixels and then channels in order.
  const float maxError = std::bit_cast<float>(maxBits);
  size_t maxAt = 0;
  int maxChannel = 0;
  if (maxError > 0) {
    for (size_t i = maxChunk; i < n; ++i) {
      int c = 0;
      while (c < 4 && !(channelError(&e.rgba[4 * i], &a.rgba[4 * i], c) == maxError)) ++c;
      if (c < 4) {
        maxAt = i, maxChannel = c;
        break;
      }
    }
  }
  const double values = 4.0 * static_cast<double>(n);
  r.maxError = maxError;
  r.maxX = static_cast<int>(maxAt % static_cast<size_t>(e.width));
  r.maxY = static_cast<int>(maxAt / static_cast<size_t>(e.width));
  r.maxChannel = maxChannel;
  r.meanError = static_cast<double>(levels) / 255.0 / values;
  r.rmsError = std::sqrt(static_cast<double>(squares) / values) / 255.0;
  r.psnr =
      r.rmsError > 0 ? 20 * std::log10(1 / r.rmsError) : std::numeric_limits<double>::infinity();
  r.pixelsOverFail = overFail;
  r.pixelsOverWarn = overWarn;
  r.percentOverFail = 100.0 * static_cast<double>(overFail) / static_cast<double>(n);
}

// idiff 2.4: warn when nwarn > warnpercent / 100 * npels || maxerror > hardwarn (percentages
// are read as float), but only once the failure checks have run and passed.
bool warns(const CompareOptions& o, const CompareResult& r, size_t n) {
  return static_cast<double>(r.pixelsOverWarn) >
             static_cast<float>(o.warnPercent) / 100.0 * static_cast<double>(n) ||
         r.maxError > static_cast<float>(o.hardWarn);
}

double allowedPixels(const CompareOptions& o, size_t n) {
  return static_cast<float>(o.failPercent) / 100.0 * static_cast<double>(n);
}

// Perceptual tier: counts the pixels that fail both numerically and perceptually.
void perceptualTier(const Image& e, const Image& a, const CompareOptions& o, CompareResult& r) {
  const bool flip = o.metric == Metric::FLIP;
  std::vector<float> map = flip ? flipErrorMap(e, a, o.flipPixelsPerDegree) : ssimMap(e, a);
  const float threshold = static_cast<float>(r.perceptualThreshold);
  const float fail = static_cast<float>(o.fail);
  double sum = 0;
  float worst = 0;
  long over = 0;
  for (size_t i = 0; i < map.size(); ++i) {
    sum += map[i];
    const float err = flip ? map[i] : (1.0f - map[i]) / 2;  // DSSIM for SSIM
    worst = std::max(worst, err);
    if (err > threshold && detail::pixelError(&e.rgba[4 * i], &a.rgba[4 * i]) > fail) {
      ++over;
    }
  }
  r.perceptual = sum / static_cast<double>(map.size());
  r.perceptualMax = worst;
  r.pixelsOverPerceptual = over;
  r.percentOverPerceptual = 100.0 * static_cast<double>(over) / static_cast<double>(map.size());
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

double defaultPerceptualThreshold(Metric metric) {
  switch (metric) {
    case Metric::FLIP:
      return flipColorErrorForHyAB(2.3);
    case Metric::SSIM:
      return 0.05;
    case Metric::Pixel:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void validate(const CompareOptions& o) {
  requireNonNegative("fail", o.fail);
  requirePercent("failpercent", o.failPercent);
  requireNonNegative("hardfail", o.hardFail);
  if (o.allowFailures < 0) {
    throw std::invalid_argument("compare option allowfailures must be >= 0, got " +
                                std::to_string(o.allowFailures));
  }
  requireNonNegative("warn", o.warn);
  requirePercent("warnpercent", o.warnPercent);
  requireNonNegative("hardwarn", o.hardWarn);
  if (!std::isnan(o.perceptualThreshold)) requireNonNegative("threshold", o.perceptualThreshold);
  if (!(o.flipPixelsPerDegree > 0) || !(o.flipPixelsPerDegree <= flipMaxPixelsPerDegree())) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "compare option ppd (FLIP pixels per degree) must be in (0, %.0f], got %g",
                  flipMaxPixelsPerDegree(), o.flipPixelsPerDegree);
    throw std::invalid_argument(text);
  }
}

CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options) {
  validate(options);
  if (expected.width != actual.width || expected.height != actual.height) {
    throw CompareError("image sizes differ: expected is " + std::to_string(expected.width) + "x" +
                       std::to_string(expected.height) + ", actual is " +
                       std::to_string(actual.width) + "x" + std::to_string(actual.height));
  }
  if (expected.empty()) throw CompareError("cannot compare empty images (0 pixels)");
  CompareResult r;
  r.width = expected.width;
  r.height = expected.height;
  r.metric = options.metric;
  if (expected.rgba == actual.rgba) return r;  // tier 1: Identical, all figures zero

  pixelTier(expected, actual, options, r);
  const size_t n = static_cast<size_t>(r.width) * r.height;
  if (options.metric != Metric::Pixel) {
    r.perceptualThreshold = std::isnan(options.perceptualThreshold)
                                ? defaultPerceptualThreshold(options.metric)
                                : options.perceptualThreshold;
    perceptualTier(expected, actual, options, r);  // figures for the report, even if not needed
  }
  const auto allowed = [&](long failing) {
    return failing <= options.allowFailures ||
           static_cast<double>(failing) <= allowedPixels(options, n);
  };
  if (r.pixelsOverFail <= options.allowFailures) {
    r.verdict = Verdict::Pass, r.decidedBy = Tier::Pixel;
  } else if (r.maxError > static_cast<float>(options.hardFail)) {
    r.verdict = Verdict::Fail, r.decidedBy = Tier::HardFail;
  } else if (allowed(r.pixelsOverFail)) {
    r.verdict = Verdict::Pass, r.decidedBy = Tier::Pixel;
    r.warned = warns(options, r, n);
  } else if (options.metric == Metric::Pixel) {
    r.verdict = Verdict::Fail, r.decidedBy = Tier::Pixel;
  } else {
    r.decidedBy = Tier::Perceptual;
    r.verdict = allowed(r.pixelsOverPerceptual) ? Verdict::Pass : Verdict::Fail;
  }
  return r;
}

int CompareResult::idiffExitCode() const {
  if (verdict == Verdict::Identical) return 0;
  if (decidedBy == Tier::HardFail || (decidedBy == Tier::Pixel && verdict == Verdict::Fail) ||
      decidedBy == Tier::Perceptual) {
    return 2;  // the numeric tiers failed (the perceptual tier is ours, not idiff's)
  }
  return warned ? 1 : 0;
}

std::string CompareResult::summary() const {
  std::ostringstream s;
  s << (verdict == Verdict::Identical ? "IDENTICAL" : verdict == Verdict::Pass ? "PASS" : "FAIL");
  if (verdict == Verdict::Identical) {
    s << " (same bytes, " << width << "x" << height << ")";
    return s.str();
  }
  static const char* channels = "RGBA";
  s << " (" << toString(decidedBy) << " tier): " << pixelsOverFail << " of "
    << static_cast<long>(width) * height << " pixels (" << fmt(percentOverFail)
    << "%) over the fail threshold; max error " << fmt(maxError) << " at (" << maxX << ", " << maxY
    << ") " << channels[maxChannel] << "; mean " << fmt(meanError) << ", RMS " << fmt(rmsError)
    << ", PSNR " << fmt(psnr) << " dB";
  if (metric != Metric::Pixel) {
    s << "; " << toString(metric) << " mean " << fmt(perceptual) << ", worst "
      << (metric == Metric::SSIM ? "DSSIM " : "") << fmt(perceptualMax) << ", "
      << pixelsOverPerceptual << " pixels (" << fmt(percentOverPerceptual) << "%) over "
      << fmt(perceptualThreshold) << " in both tiers";
  }
  if (warned && verdict == Verdict::Pass) s << "; over the warn threshold";
  return s.str();
}

const char* toString(Metric metric) {
  switch (metric) {
    case Metric::Pixel:
      return "pixel";
    case Metric::SSIM:
      return "SSIM";
    case Metric::FLIP:
      return "FLIP";
  }
  return "?";
}

const char* toString(Verdict verdict) {
  switch (verdict) {
    case Verdict::Identical:
      return "identical";
    case Verdict::Pass:
      return "pass";
    case Verdict::Fail:
      return "fail";
  }
  return "?";
}

const char* toString(Tier tier) {
  switch (tier) {
    case Tier::Bytes:
      return "bytes";
    case Tier::HardFail:
      return "hard-fail";
    case Tier::Pixel:
      return "pixel";
    case Tier::Perceptual:
      return "perceptual";
  }
  return "?";
}

Metric parseMetric(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "pixel") return Metric::Pixel;
  if (lower == "ssim") return Metric::SSIM;
  if (lower == "flip") return Metric::FLIP;
  throw std::invalid_argument("unknown metric '" + name + "': expected pixel, ssim or flip");
}

}  // namespace opensim::image
