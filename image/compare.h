// Comparing an actual image against an expected one, in tiers.
//
// How the tiers combine (first match decides; CompareResult::decidedBy says which):
//  1. Bytes: identical RGBA bytes -> Identical, at once.
//  2. Pixel tier, exactly the rule of OpenImageIO 2.4's idiff (Debian 12's
//     openimageio-tools): a pixel fails when any of its four channels differs by more than
//     `fail` (values in [0, 1]). At most allowFailures failing pixels -> Pass. Otherwise
//     a channel differing by more than hardFail -> Fail (the hard cap; tier HardFail), and
//     at most failPercent % of the pixels failing -> Pass. (So, as in idiff, hardFail only
//     bites once some pixel is over `fail`, and allowFailures overrides it.)
//  3. With Metric::Pixel that is the end -> Fail. With SSIM or FLIP the pixels that the
//     pixel tier rejected get a second, perceptual look: such a pixel still fails only if
//     its FLIP error (or its DSSIM = (1 - SSIM) / 2) also exceeds perceptualThreshold; the
//     pair passes when at most allowFailures, or failPercent % of the pixels, fail both
//     ways -> Pass, else Fail.
// So the perceptual tier only rescues the cases in between (differences too big for the
// numeric threshold but invisible, such as noise or antialiasing), never a hard failure,
// and never turns a numeric pass into a failure. Default metric: Pixel (idiff's verdicts).
//
// Channel values are what idiff reads from a PNG: OpenImageIO associates alpha on load
// (each colour byte becomes floor(c * a / 255)) and converts bytes to float as
// v * (1.0f / 255); differences and thresholds are compared in float, as idiff does.
// Fully opaque images are unaffected. The perceptual metrics see the same associated
// colours, i.e. the image composited over black. The warn thresholds mirror idiff's
// -warn / -warnpercent / -hardwarn: idiff exits 1 ("WARNING") when the pixel tier passes
// with failing pixels within the allowed share and more than warnPercent % of the pixels
// over `warn` (or one over hardWarn). Warnings never fail a pair.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/flip.h"
#include "image/image.h"

namespace opensim::image {

enum class Metric { Pixel, SSIM, FLIP };
enum class Verdict { Identical, Pass, Fail };
enum class Tier { Bytes, HardFail, Pixel, Perceptual };

// Per-pixel perceptual thresholds used when CompareOptions::perceptualThreshold is NaN:
//  FLIP: the FLIP error of two flat patches one just-noticeable difference apart
//        (HyAB distance 2.3, Sharma 2003), about 0.10;
//  SSIM: DSSIM 0.05 (SSIM 0.9), which on a flat region admits noise of standard
//        deviation up to 2.55/255 (DSSIM = s^2 / (2 (s^2 + C2)) for noise s).
double defaultPerceptualThreshold(Metric metric);

struct CompareOptions {
  double fail = 1e-6;      // per-channel difference a pixel may have (idiff -fail)
  double failPercent = 0;  // % of pixels allowed to fail (idiff -failpercent)
  double hardFail = std::numeric_limits<double>::infinity();  // idiff -hardfail
  long allowFailures = 0;  // this many pixels may fail by any amount (idiff -allowfailures)
  double warn = 1e-6;      // idiff -warn
  double warnPercent = 0;  // idiff -warnpercent
  double hardWarn = std::numeric_limits<double>::infinity();  // idiff -hardwarn
  Metric metric = Metric::Pixel;
  double perceptualThreshold = std::numeric_limits<double>::quiet_NaN();  // NaN: default
  double flipPixelsPerDegree = kFlipDefaultPixelsPerDegree;               // FLIP's viewer
};

// Throws std::invalid_argument naming the option when a value is negative, NaN or,
// for the percentages, above 100.
void validate(const CompareOptions& options);

struct CompareResult {
  Verdict verdict = Verdict::Identical;
  Tier decidedBy = Tier::Bytes;
  bool warned = false;  // idiff would print WARNING (exit 1) rather than PASS
  int width = 0, height = 0;
  double maxError = 0;                     // largest channel difference, in [0, 1]
  int maxX = 0, maxY = 0, maxChannel = 0;  // first pixel (raster order) and channel with it
  double meanError = 0, rmsError = 0;      // over all pixels and four channels
  double psnr = std::numeric_limits<double>::infinity();  // 20 log10(1 / rms), dB
  long pixelsOverFail = 0, pixelsOverWarn = 0;
  double percentOverFail = 0;
  // Perceptual tier (NaN / 0 when metric is Pixel or the images are identical).
  Metric metric = Metric::Pixel;
  double perceptual = std::numeric_limits<double>::quiet_NaN();           // mean FLIP, or mean SSIM
  double perceptualThreshold = std::numeric_limits<double>::quiet_NaN();  // as applied
  double perceptualMax = std::numeric_limits<double>::quiet_NaN();        // worst FLIP / DSSIM
  long pixelsOverPerceptual = 0;
  double percentOverPerceptual = 0;

  bool passed() const { return verdict != Verdict::Fail; }
  // The exit code idiff gives for the numeric comparison: 0 pass, 1 warning, 2 failure.
  int idiffExitCode() const;
  std::string summary() const;  // one line: verdict, tier, figures
};

// Raised for images of different sizes and other inputs that cannot be compared.
class CompareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Compares actual against expected. Throws CompareError naming both sizes when they
// differ, and std::invalid_argument for bad options.
CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options = {});

// "name.png" -> "name.<index>.png" (index 0 is the path itself).
std::filesystem::path alternatePath(const std::filesystem::path& golden, int index);

struct AlternateCandidate {
  std::filesystem::path path;
  std::optional<CompareResult> result;  // empty when the file could not be compared
  std::string error;                    // why not (unreadable, different size)
};

struct AlternateComparison {
  std::vector<AlternateCandidate> candidates;  // golden, then name.1.png, name.2.png, ...
  int matched = -1;                            // index of the first that passed, or -1
  int closest = -1;  // the match, else the comparable candidate with fewest failing pixels
  bool passed() const { return matched >= 0; }
  const CompareResult* best() const;  // result of `closest`, or null if none compared
  std::string summary() const;        // names the matching (or closest) file
};

// Tries golden, then name.1.png, name.2.png, ... while they exist, stopping at the first
// that passes. A missing primary golden throws ImageError (it is never created here).
AlternateComparison compareWithAlternates(const Image& actual, const std::filesystem::path& golden,
                                          const CompareOptions& options = {});

// An amplified, colour-mapped difference: per pixel the largest channel difference
// times `amplify`, on the magma colour scale (so any nonzero difference is visible);
// pixels that do not differ show the expected image dimmed to a quarter, for context.
Image diffImage(const Image& expected, const Image& actual, double amplify = 10);

// The per-pixel perceptual error (FLIP, or DSSIM) on the magma scale; Pixel gives diffImage.
Image perceptualImage(const Image& expected, const Image& actual, Metric metric,
                      double flipPixelsPerDegree = kFlipDefaultPixelsPerDegree);

// True for an image not worth keeping as a golden: empty, fully transparent, or with every
// channel spanning at most `tolerance` levels over the whole image (a uniform fill, or
// one with only dithering noise in it).
bool isBlankOrUniform(const Image& image, int tolerance = 2);

const char* toString(Metric metric);
const char* toString(Verdict verdict);
const char* toString(Tier tier);
// "pixel", "ssim", "flip" (any case) -> Metric; throws std::invalid_argument otherwise.
Metric parseMetric(const std::string& name);

}  // namespace opensim::image
