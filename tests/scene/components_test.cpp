// Scene-layer components added with the planets, collision and reconstruction scenes: the
// merge collider, word parameters, a mesh set's scale, [solver] timelapse and
// [accuracy] reference_substeps.
#include <gtest/gtest.h>

#include "scene/scene.h"
#include "tests/scene/scene_test_support.h"

namespace opensim::scene {
namespace {
using testing::errorsOf;
using testing::writeScene;

Scene build(const std::string& name, const std::string& text, sim::Simulation& sim,
            const std::vector<std::string>& settings = {}) {
  auto source = SceneSource::read(writeScene(name, text));
  source.set(settings);
  return source.build(sim, testing::assets());
}

// Two particles 3 apart closing at 1 + 1 per second: they are 1 apart after 1 s.
const std::string kPair = R"([sets.a]
kind = "list"
positions = [[0, 0, 0]]
velocity = [1, 0, 0]
[sets.b]
kind = "list"
positions = [[3, 0, 0]]
velocity = [-1, 0, 0]
[colliders.stick]
kind = "merge"
set = "b"
into = "a"
distance = 1
)";

TEST(MergeCollider, BothStopAfterTheStepThatBringsThemWithinTheDistance) {
  sim::Simulation sim;
  const Scene s = build("pair", kPair, sim);
  ASSERT_EQ(s.merges.size(), 1u);
  const double dt = 0.125;  // exact in binary: the gap is 1 exactly after 8 steps
  for (int k = 0; k < 7; ++k) sim.step(dt);
  EXPECT_FALSE(s.merges[0]->any());
  EXPECT_FALSE(sim.particles().isBlocked(0));
  sim.step(dt);  // gap 1 = distance: merged
  ASSERT_TRUE(s.merges[0]->any());
  EXPECT_DOUBLE_EQ(s.merges[0]->times[0], 1.0);  // the end of that step
  EXPECT_TRUE(sim.particles().isBlocked(0));
  EXPECT_TRUE(sim.particles().isBlocked(1));
  const Eigen::Matrix3Xd stuck = sim.particles().positions();
  for (int k = 0; k < 8; ++k) sim.step(dt);
  EXPECT_EQ(sim.particles().positions(), stuck);
  EXPECT_EQ(s.merges[0]->times[0], 1.0);  // it merged once
}

TEST(MergeCollider, AnUnknownSetIsReportedWithTheNearestName) {
  std::string text = kPair;
  text.replace(text.find("into = \"a\""), 10, "into = \"c\"");
  EXPECT_NE(errorsOf("pair_bad", text).find("colliders.stick.into: no particle set 'c'"),
            std::string::npos)
      << errorsOf("pair_bad", text);
}

const std::string kWords = R"([params]
test = { default = "edges", choices = ["edges", "area"], help = "the inside test" }
[sets.p]
kind = "list"
positions = [[0, 10, 0]]
[colliders.tri]
kind = "triangle"
a = [-1, 0, -1]
b = [1, 0, -1]
c = [0, 0, 1]
inside = "test"
)";

std::string readValue(const Scene& s, const std::string& dotted) {
  for (const auto& k : s.keys)
    if (k.dotted == dotted) return k.value;
  return "(not read)";
}

TEST(WordParameters, AChoiceKeyNamingOneTakesItsWordAndSetChangesIt) {
  sim::Simulation a, b;
  const Scene byDefault = build("words", kWords, a);
  ASSERT_EQ(byDefault.params.size(), 1u);
  EXPECT_EQ(byDefault.params[0].word, "edges");
  EXPECT_EQ(readValue(byDefault, "colliders.tri.inside"), "edges");
  const Scene changed = build("words", kWords, b, {"test=area"});
  EXPECT_EQ(readValue(changed, "colliders.tri.inside"), "area");
  // The triangle is a shape the views draw, its corners in order.
  ASSERT_EQ(changed.colliderShapes.size(), 1u);
  EXPECT_EQ(changed.colliderShapes[0].mesh->vertices[2], Eigen::Vector3d(0, 0, 1));
}

TEST(WordParameters, ADefaultOutsideItsChoicesOrAWordNoKeyAcceptsIsAnError) {
  std::string text = kWords;
  text.replace(text.find("default = \"edges\""), 17, "default = \"sides\"");
  EXPECT_NE(errorsOf("words_bad", text).find("'sides' is not one of its own `choices`"),
            std::string::npos)
      << errorsOf("words_bad", text);
  std::string wrong = kWords;
  wrong.replace(wrong.find("[\"edges\", \"area\"]"), 17, "[\"edges\", \"round\"]");
  wrong.replace(wrong.find("default = \"edges\""), 17, "default = \"round\"");
  EXPECT_NE(errorsOf("words_wrong", wrong).find("colliders.tri.inside: 'round' is not valid"),
            std::string::npos)
      << errorsOf("words_wrong", wrong);
}

TEST(SceneSolver, TimelapseAndReferenceSubstepsAreRead) {
  sim::Simulation sim;
  const Scene s = build("lapse",
                        kWords +
                            "[solver]\ntimelapse = 6\n[accuracy]\n"
                            "reference_substeps = 32\n",
                        sim);
  EXPECT_EQ(s.timelapse, 6);
  EXPECT_EQ(s.accuracy.referenceSubsteps, 32);
  EXPECT_NE(errorsOf("lapse_bad", kWords + "[solver]\ntimelapse = 0\n").find("solver.timelapse"),
            std::string::npos);
}

TEST(MeshSet, ScaleScalesTheMeshAboutItsOrigin) {
  const std::string text = R"([sets.cube]
kind = "mesh"
file = "meshes/cube.ase"
scale = 0.4
)";
  sim::Simulation scaled, plain;
  build("cube_scaled", text, scaled);
  build("cube_plain", std::string(text).replace(text.find("scale = 0.4"), 11, ""), plain);
  ASSERT_EQ(scaled.particles().size(), plain.particles().size());
  EXPECT_NEAR(plain.particles().positions().cwiseAbs().maxCoeff(), 50, 1e-9);  // edge 100
  EXPECT_TRUE(scaled.particles().positions().isApprox(plain.particles().positions() * 0.4, 1e-15));
}

}  // namespace
}  // namespace opensim::scene
