// Our numeric verdicts against OpenImageIO's idiff (Debian's openimageio-tools), given the
// same thresholds, on pairs built here: noise, shifts, colour changes, single pixels and
// semi-transparent pixels. idiff exits 0 (pass), 1 (warning) or 2 (failure); so must we.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include "image/compare.h"
#include "test_images.h"
#include "tests/support/temp_folder.h"

#ifndef OPENSIM_IDIFF
#define OPENSIM_IDIFF "idiff"
#endif

namespace opensim::image {
namespace {

using testing::scene;
using TempDir = opensim::testing::TempFolder;
using testing::withNoise;
using testing::withPixels;

struct Thresholds {
  // As typed on idiff's command line; both sides parse the same strings.
  const char *fail, *failPercent, *hardFail, *allowFailures, *warn, *warnPercent, *hardWarn;
};

const Thresholds kSets[] = {
    {"1e-6", "0", "inf", "0", "1e-6", "0", "inf"},                 // idiff's defaults
    {"0.003921569", "0", "inf", "0", "0.0039215699", "0", "inf"},  // the one-level boundary
    {"0.01", "1", "inf", "0", "0.004", "0", "inf"},
    {"0.02", "5", "0.5", "0", "0.01", "10", "inf"},
    {"0.1", "50", "0.2", "0", "0.03", "100", "0.06"},
    {"0.01", "0.01", "inf", "0", "1e-6", "0", "inf"},  // 0.01%, read as a float
    {"0.2", "0", "0.02", "3", "0.01", "0", "0.05"},    // cap below -fail; allowfailures
};

Image translucent(const Image& src, std::uint8_t alpha, int delta) {
  Image img = src;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = testing::clampByte(img.rgba[i] + delta);
    img.rgba[i + 3] = alpha;
  }
  return img;
}

int runIdiff(const std::filesystem::path& a, const std::filesystem::path& b, const Thresholds& t) {
  const std::string cmd = std::string(OPENSIM_IDIFF) + " -q -fail " + t.fail + " -failpercent " +
                          t.failPercent + " -hardfail " + t.hardFail + " -allowfailures " +
                          t.allowFailures + " -warn " + t.warn + " -warnpercent " + t.warnPercent +
                          " -hardwarn " + t.hardWarn + " '" + a.string() + "' '" + b.string() +
                          "' >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Case {
  std::filesystem::path expected, actual;
  Thresholds t;
  std::string name;
  int idiff = -1;
};

// idiff takes about half a second of CPU to start (dynamic linking of its ~270
// libraries); run a few at once.
void runAll(std::vector<Case>& cases) {
  std::atomic<size_t> next{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 3; ++w) {
    workers.emplace_back([&] {
      for (size_t i; (i = next++) < cases.size();) {
        cases[i].idiff = runIdiff(cases[i].expected, cases[i].actual, cases[i].t);
      }
    });
  }
  for (auto& w : workers) w.join();
}

TEST(IdiffAgreement, SameVerdictAsIdiffOnEveryPairAndThresholdSet) {
  ASSERT_TRUE(std::filesystem::exists(OPENSIM_IDIFF))
      << OPENSIM_IDIFF << " not found: install openimageio-tools (scripts/install-deps.sh)";
  TempDir dir;
  const Image base = scene(96, 64);
  const std::uint8_t recoloured[3] = {215, 120, 40};
  Image alphaPixel = base;
  alphaPixel.pixel(40, 30)[3] = 128;
  const Image half = translucent(base, 128, 0);  // idiff associates alpha, truncating
  const Image square = scene(100, 100);
  const std::tuple<const char*, const Image*, Image> pairs[] = {
      {"identical", &base, base},
      {"noise1", &base, withNoise(base, 1)},
      {"noise4", &base, withNoise(base, 4)},
      {"noise16", &base, withNoise(base, 16)},
      {"shift1", &base, scene(96, 64, 1, 0)},
      {"shift2", &base, scene(96, 64, 0, 2)},
      {"recolour", &base, scene(96, 64, 0, 0, recoloured)},
      {"pixel1", &base, withPixels(base, 1, 1)},
      {"pixel255", &base, withPixels(base, 1, 255, 2)},
      {"pixels60", &base, withPixels(base, 60, 6)},
      {"alpha", &base, alphaPixel},
      {"half_plus1", &half, translucent(base, 128, 1)},
      {"half_plus3", &half, translucent(base, 128, 3)},
      // One pixel of 10000 against -failpercent 0.01, which idiff reads as a float.
      {"one_in_10000", &square, withPixels(square, 1, 30)},
  };
  std::vector<Case> cases;
  for (const auto& [name, expected, actual] : pairs) {
    const auto e = dir / (std::string(name) + ".expected.png");
    const auto a = dir / (std::string(name) + ".actual.png");
    writePngAtomic(e, *expected);
    writePngAtomic(a, actual);
    for (const Thresholds& t : kSets) cases.push_back({e, a, t, name});
  }
  runAll(cases);
  std::set<int> seen;
  for (const Case& c : cases) {
    const Thresholds& t = c.t;
    CompareOptions o;
    o.fail = std::stod(t.fail), o.failPercent = std::stod(t.failPercent);
    o.hardFail = std::stod(t.hardFail), o.allowFailures = std::stol(t.allowFailures);
    o.warn = std::stod(t.warn);
    o.warnPercent = std::stod(t.warnPercent), o.hardWarn = std::stod(t.hardWarn);
    const CompareResult r = compareImages(loadImage(c.expected), loadImage(c.actual), o);
    EXPECT_EQ(r.idiffExitCode(), c.idiff)
        << c.name << " with -fail " << t.fail << " -failpercent " << t.failPercent << " -hardfail "
        << t.hardFail << " -allowfailures " << t.allowFailures << " -warn " << t.warn
        << " -warnpercent " << t.warnPercent << " -hardwarn " << t.hardWarn << ": " << r.summary();
    seen.insert(c.idiff);
  }
  EXPECT_EQ(cases.size(), std::size(pairs) * std::size(kSets));
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2}));  // the pairs exercise every verdict
}

}  // namespace
}  // namespace opensim::image
