// The visual measure (issue 15): FLIP figures of synthetic frames against the bounds, the
// frames it scores, demos.md's visual section, and the selection on a tiny case (the
// charges for one second: two scored frames a trial).
#include "demos/visual_measure.h"

#include <gtest/gtest.h>

#include "demos/solver_choice.h"

namespace opensim::demos {
namespace {

image::Image grey(int w, int h, std::uint8_t level) {
  image::Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = p[1] = p[2] = level;
      p[3] = 255;
    }
  return im;
}

image::Image withDot(image::Image im, int cx, int cy) {
  for (int y = cy - 2; y <= cy + 2; ++y)
    for (int x = cx - 2; x <= cx + 2; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = p[1] = p[2] = 255;
    }
  return im;
}

TEST(VisualMeasure, TheBoundsAreOneJustNoticeablePixelAndOneInTwentyOnAverage) {
  const VisualBounds b = VisualBounds::standard();
  EXPECT_NEAR(b.worst, 0.10, 0.01);  // the compare tier's FLIP threshold
  EXPECT_DOUBLE_EQ(b.mean, b.worst / 20);
}

TEST(VisualMeasure, IdenticalFramesScoreZeroAndAMovedDotFails) {
  const VisualBounds b = VisualBounds::standard();
  const image::Image a = withDot(grey(48, 32, 40), 20, 16);
  EXPECT_EQ(flipScore(a, a).against(b), 0.0);
  // A dot moved by three times its width: an edge appears and one vanishes.
  const FlipScore moved = flipScore(a, withDot(grey(48, 32, 40), 35, 16));
  EXPECT_GT(moved.worst, b.worst);
  EXPECT_GT(moved.against(b), 1.0);
  // One grey level everywhere (1/255) is under one just-noticeable difference.
  const FlipScore tint = flipScore(grey(48, 32, 40), grey(48, 32, 41));
  EXPECT_LT(tint.worst, b.worst);
}

TEST(VisualMeasure, ARunKeepsItsWorstFrameOfEachFigure) {
  FlipScore run;
  run.takeWorst({0.001, 0.2});
  run.takeWorst({0.004, 0.05});
  EXPECT_DOUBLE_EQ(run.mean, 0.004);
  EXPECT_DOUBLE_EQ(run.worst, 0.2);
  const VisualBounds b{0.1, 0.005};
  EXPECT_DOUBLE_EQ(run.against(b), 2.0);  // the largest pixel, twice its bound
}

TEST(VisualMeasure, ScoresEveryNthFrameAndTheLast) {
  EXPECT_FALSE(scoredFrame(0, 100));  // the same start for every run
  EXPECT_TRUE(scoredFrame(kEveryNthFrame, 100));
  EXPECT_FALSE(scoredFrame(kEveryNthFrame + 1, 100));
  EXPECT_TRUE(scoredFrame(99, 100));
}

TEST(VisualMeasure, TheVisualSectionReplacesItselfAndKeepsTheRest) {
  const std::string section = std::string(kVisualBegin) + "\nnew\n" + kVisualEnd + "\n";
  const std::string first = withVisualSection("# errors\n", section);
  EXPECT_EQ(first, "# errors\n\n" + section);
  const std::string again =
      withVisualSection(first, std::string(kVisualBegin) + "\nnewer\n" + kVisualEnd + "\n");
  EXPECT_EQ(again.find("\nnew\n"), std::string::npos);  // only the newer one is left
  EXPECT_EQ(visualSection(again).find("newer"), std::string(kVisualBegin).size() + 1);
  EXPECT_EQ(again.substr(0, 9), "# errors\n");
}

TEST(VisualMeasure, PicksTheCheapestRunWhoseFramesPassOnATinyCase) {
  const DemoInfo& d = findDemo("charges");
  ChoiceRequest r{1, 30, 2.0, {}};  // two seconds: frames 30 and 59 are scored
  r.visual = true;
  const SolverChoice c = chooseSolver(d, Assets::locate(), r);
  ASSERT_NE(c.pick(), nullptr) << choiceText(c);
  const SolverTrial& pick = *c.pick();
  EXPECT_LE(pick.error, 1.0);
  EXPECT_DOUBLE_EQ(pick.error, pick.flip.against(VisualBounds::standard()));
  for (const SolverTrial& t : c.trials) {
    if (t.cost < pick.cost) {
      EXPECT_FALSE(t.meets(1.0)) << choiceText(c);
    }
  }
  ASSERT_TRUE(c.defaultTrial.has_value());
  EXPECT_TRUE(std::isfinite(c.defaultTrial->ownError));
}

}  // namespace
}  // namespace opensim::demos
