// Alternates, folders, difference images, the blank-golden guard and the HTML report.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "image/compare.h"
#include "image/compare_folders.h"
#include "image/report.h"
#include "test_images.h"
#include "tests/support/temp_folder.h"

namespace opensim::image {
namespace {

using testing::scene;
using TempDir = opensim::testing::TempFolder;
using testing::uniform;
using testing::withNoise;
using testing::withPixels;

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Alternates, NamesAreNumberedBeforeTheExtension) {
  EXPECT_EQ(alternatePath("g/fountain_t2.png", 0), "g/fountain_t2.png");
  EXPECT_EQ(alternatePath("g/fountain_t2.png", 3), "g/fountain_t2.3.png");
}

TEST(Alternates, TheReportNamesWhichAlternateMatched) {
  TempDir dir;
  const Image a = scene(40, 30), b = scene(40, 30, 1, 0), c = scene(40, 30, 0, 1);
  writePngAtomic(dir / "g.png", a);
  writePngAtomic(dir / "g.1.png", b);
  writePngAtomic(dir / "g.2.png", c);
  const AlternateComparison m = compareWithAlternates(c, dir / "g.png");
  ASSERT_TRUE(m.passed());
  EXPECT_EQ(m.matched, 2);
  EXPECT_EQ(m.candidates.size(), 3u);
  EXPECT_NE(m.summary().find("g.2.png"), std::string::npos) << m.summary();
  EXPECT_EQ(compareWithAlternates(a, dir / "g.png").matched, 0);  // stops at the first
  EXPECT_EQ(compareWithAlternates(a, dir / "g.png").candidates.size(), 1u);
}

TEST(Alternates, NoMatchReportsTheClosestAndKeepsGoingPastBadFiles) {
  TempDir dir;
  const Image a = scene(40, 30);
  writePngAtomic(dir / "g.png", uniform(20, 20, 1, 2, 3));  // other size: not comparable
  writePngAtomic(dir / "g.1.png", withPixels(a, 20, 50));
  writePngAtomic(dir / "g.2.png", withPixels(a, 2, 50));
  const AlternateComparison m = compareWithAlternates(a, dir / "g.png");
  EXPECT_FALSE(m.passed());
  EXPECT_EQ(m.closest, 2);
  EXPECT_EQ(m.best()->pixelsOverFail, 2);
  EXPECT_NE(m.candidates[0].error.find("20x20"), std::string::npos) << m.candidates[0].error;
}

TEST(Alternates, AMissingGoldenIsAnErrorNeverCreated) {
  TempDir dir;
  EXPECT_THROW(compareWithAlternates(scene(8, 8), dir / "none.png"), ImageError);
  EXPECT_FALSE(std::filesystem::exists(dir / "none.png"));
}

TEST(Folders, PairsByRelativePathAndReportsMissingExtraAndErrors) {
  TempDir e, a;
  std::filesystem::create_directories(e / "sub");
  std::filesystem::create_directories(a / "sub");
  const Image s = scene(32, 24);
  writePngAtomic(e / "same.png", s), writePngAtomic(a / "same.png", s);
  writePngAtomic(e / "sub/diff.png", s), writePngAtomic(a / "sub/diff.png", withPixels(s, 3, 40));
  writePngAtomic(e / "alt.png", s), writePngAtomic(e / "alt.1.png", scene(32, 24, 2, 0));
  writePngAtomic(a / "alt.png", scene(32, 24, 2, 0));
  writePngAtomic(e / "gone.png", s);
  writePngAtomic(a / "new.png", s);
  writePngAtomic(e / "size.png", s), writePngAtomic(a / "size.png", scene(16, 24));
  const FolderComparison fc = compareFolders(e.path(), a.path());
  ASSERT_EQ(fc.entries.size(), 6u);  // alt.1.png is an alternate, not an entry
  EXPECT_EQ(fc.matched, 2);          // same.png, alt.png (via alt.1.png)
  EXPECT_EQ(fc.differing, 1);
  EXPECT_EQ(fc.missing, 1);
  EXPECT_EQ(fc.extra, 1);
  EXPECT_EQ(fc.errors, 1);
  EXPECT_EQ(fc.exitCode(), 2);
  for (const FolderEntry& en : fc.entries) {
    if (en.name == "alt.png") {
      EXPECT_EQ(en.alternate, 1);
    } else if (en.name == "sub/diff.png") {
      EXPECT_EQ(en.result->pixelsOverFail, 3);
    } else if (en.name == "gone.png") {
      EXPECT_EQ(en.status, FolderEntry::Status::MissingInActual);
    } else if (en.name == "new.png") {
      EXPECT_EQ(en.status, FolderEntry::Status::ExtraInActual);
    } else if (en.name == "size.png") {
      EXPECT_NE(en.error.find("16x24"), std::string::npos) << en.error;
    }
  }
  EXPECT_THROW(compareFolders(e / "same.png", a.path()), ImageError);
}

TEST(DiffImage, MarksExactlyTheDifferingPixelsAndAmplifies) {
  const Image e = scene(40, 30), a = withPixels(e, 4, 3);
  const Image d = diffImage(e, a, 10), d1 = diffImage(e, a, 1);
  int brightened = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const bool differs = std::memcmp(e.pixel(x, y), a.pixel(x, y), 4) != 0;
      const std::uint8_t* p = d.pixel(x, y);
      const int luminance = p[0] + p[1] + p[2];
      if (differs) {
        ++brightened;
        EXPECT_GT(luminance, d1.pixel(x, y)[0] + d1.pixel(x, y)[1] + d1.pixel(x, y)[2]);
      } else {
        EXPECT_EQ(p[0], e.pixel(x, y)[0] / 4);  // context: the expected image, dimmed
      }
    }
  EXPECT_EQ(brightened, 4);
}

TEST(BlankGuard, RefusesEmptyUniformTransparentAndNoiseOnlyImages) {
  EXPECT_TRUE(isBlankOrUniform(Image()));
  EXPECT_TRUE(isBlankOrUniform(uniform(32, 32, 40, 40, 60)));
  EXPECT_TRUE(isBlankOrUniform(uniform(32, 32, 200, 10, 10, 0)));
  EXPECT_TRUE(isBlankOrUniform(withNoise(uniform(32, 32, 40, 40, 60), 1)));  // spans 2 levels
  EXPECT_FALSE(isBlankOrUniform(withNoise(uniform(32, 32, 40, 40, 60), 2)));
  EXPECT_FALSE(isBlankOrUniform(scene(32, 32)));
  EXPECT_FALSE(isBlankOrUniform(withPixels(uniform(64, 64, 0, 0, 0), 1, 255)));  // one particle
}

TEST(Report, IsSelfContainedAndWritesThePicturesBeside) {
  TempDir dir;
  const Image e = scene(40, 30), a = scene(40, 30, 1, 0);
  CompareOptions o;
  o.metric = Metric::FLIP;
  const CompareResult r = compareImages(e, a, o);
  const auto page = writeReport(dir / "report", {{"demo/fountain_t1.png", &e, &a, r, "note <1>"},
                                                 {"same.png", &e, &e, compareImages(e, e), ""}});
  const std::string html = readText(page);
  EXPECT_EQ(page.filename(), "index.html");
  for (const char* f : {"demo__fountain_t1.expected.png", "demo__fountain_t1.actual.png",
                        "demo__fountain_t1.diff.png", "demo__fountain_t1.flip.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "report" / f)) << f;
  }
  EXPECT_FALSE(
      std::filesystem::exists(dir / "report/same.expected.png"));  // identical: listed only
  // The embedded copy is the file beside the page, byte for byte.
  const std::string png = readText(dir / "report/demo__fountain_t1.diff.png");
  EXPECT_NE(html.find("data:image/png;base64," + base64(png)), std::string::npos);
  EXPECT_NE(html.find("note &lt;1&gt;"), std::string::npos);
  EXPECT_NE(html.find(r.summary().substr(0, 20)), std::string::npos);
  for (const auto& f : std::filesystem::directory_iterator(dir / "report")) {
    EXPECT_EQ(f.path().string().find(".tmp"), std::string::npos) << f.path();
  }
}

TEST(Report, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

}  // namespace
}  // namespace opensim::image
