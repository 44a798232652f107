// The reader: unknown keys with the nearest valid one, wrong types, out-of-range values and
// syntax errors, each at FILE:LINE:COL, all in one report; expressions; kinds; include,
// [overrides] and --set.
#include <gtest/gtest.h>

#include "scene/expression_force.h"
#include "scene/scene.h"
#include "sim/forces.h"
#include "tests/scene/scene_test_support.h"

namespace opensim::scene {
namespace {
using testing::errorsOf;
using testing::writeScene;

const std::string kBall = R"(title = "ball"
[sets.ball]
kind = "list"
positions = [[0, 10, 0]]
[forces.gravity]
kind = "weight"
[colliders.floor]
kind = "plane"
restitution = 0.5
)";

TEST(SceneReader, AValidSceneHasNoErrors) {
  EXPECT_EQ(errorsOf("ball", kBall), "");
}

TEST(SceneReader, EveryErrorOfAFileIsReportedAtOnceWithItsPlace) {
  const std::string text = R"(title = "bad"
[sets.ball]
kind = "list"
positions = [[0, 10, 0]]
mass = "heavy"
[forces.gravity]
kind = "weight"
g = [0, -9]
[colliders.floor]
kind = "plane"
restitutoin = 0.5
[solver]
dt = 5
integrator = "rk5"
)";
  const std::string e = errorsOf("bad", text);
  const std::string file = writeScene("bad", text).string();
  // The typo, with the nearest valid key.
  EXPECT_NE(e.find(file +
                   ":11:15: colliders.floor.restitutoin: unknown key; did you mean 'restitution'?"),
            std::string::npos)
      << e;
  // A wrong type: an expression naming no parameter.
  EXPECT_NE(e.find(file + ":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("sets.ball.mass: expression 'heavy'"), std::string::npos) << e;
  // Two numbers where three are needed.
  EXPECT_NE(e.find(file + ":8:5: forces.gravity.g: expected [x, y, z]"), std::string::npos) << e;
  // Out of range, with the range.
  EXPECT_NE(e.find(file + ":13:6: solver.dt: 5 is out of range; expected [1e-06, 1]"),
            std::string::npos)
      << e;
  // A bad choice, with the nearest valid one.
  EXPECT_NE(e.find("solver.integrator: 'rk5' is not valid"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'rk4'?"), std::string::npos) << e;
}

TEST(SceneReader, ASyntaxErrorNamesLineAndColumn) {
  const std::string e = errorsOf("syntax", "title = \"x\"\n[sets.a]\nkind = = 3\n");
  EXPECT_NE(e.find("syntax.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax"), std::string::npos) << e;
}

// Every syntax error of a file at once, not only toml++'s first; a valid line between them
// is not reported.
TEST(SceneReader, EverySyntaxErrorIsNamed) {
  const std::string e = errorsOf("syntaxes",
                                 "title = \"x\"\n[sets.a]\nkind = = 3\ncount = 4\n"
                                 "style = \"spheres\n[look]\nsize = 1..5\n");
  EXPECT_NE(e.find("syntaxes.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntaxes.toml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntaxes.toml:7:"), std::string::npos) << e;
  EXPECT_EQ(e.find("syntaxes.toml:4:"), std::string::npos) << e;
}

// A list of whole numbers past int is an error, not an undefined conversion.
TEST(SceneReader, AHugeIndexIsOutOfRange) {
  const std::string e = errorsOf("huge_index",
                                 "[sets.a]\nkind = \"list\"\npositions = [[0, 0, 0]]\n"
                                 "blocked = [1e300]\n");
  EXPECT_NE(e.find("blocked: 1e+300 is out of range"), std::string::npos) << e;
}

TEST(SceneReader, AnUnknownKindSuggestsTheNearest) {
  const std::string e = errorsOf("kind", kBall + "[forces.drag]\nkind = \"viscosty\"\nk = 1\n");
  EXPECT_NE(e.find("forces.drag.kind: 'viscosty' is not valid"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'viscosity'?"), std::string::npos) << e;
}

TEST(SceneReader, AMissingRequiredKeyIsNamed) {
  const std::string e = errorsOf("missing", "[sets.a]\nkind = \"line\"\n");
  EXPECT_NE(e.find("missing.toml:1:1: sets.a.count: missing"), std::string::npos) << e;
}

TEST(SceneReader, AnExpressionErrorShowsTheColumnOfTheFault) {
  // Column of the value's opening quote is 6; muParser reports the fault at offset 4 ('*').
  const std::string e = errorsOf(
      "expr", "[params]\nk = { default = 1 }\n[sets.a]\nkind = \"line\"\ncount = \"k +* 2\"\n");
  EXPECT_NE(e.find("expr.toml:5:"), std::string::npos) << e;
  const auto at = e.find("expr.toml:5:");
  const int column = std::stoi(e.substr(at + std::string("expr.toml:5:").size()));
  EXPECT_GT(column, 9) << e;  // inside the string, past `count = "`
  EXPECT_LT(column, 15) << e;
}

TEST(SceneReader, ParamsAndExpressionsSetNumbers) {
  const auto file = writeScene("params", R"([params]
n = { default = 4, integer = true }
gap = { default = 2.5 }
[sets.row]
kind = "line"
count = "n"
step = ["gap", 0, 0]
)");
  sim::Simulation sim;
  auto source = SceneSource::read(file);
  Scene s = source.build(sim, testing::assets());
  ASSERT_EQ(sim.particles().size(), 4);
  EXPECT_EQ(sim.particles().position(3).x(), 7.5);
  // --set: a parameter by name, then a dotted key.
  source.set({"n=6", "sets.row.start=[0, 1, 0]"});
  sim::Simulation changed;
  source.build(changed, testing::assets());
  ASSERT_EQ(changed.particles().size(), 6);
  EXPECT_EQ(changed.particles().position(5), Eigen::Vector3d(12.5, 1, 0));
}

TEST(SceneReader, ForcesAreSummedInTheOrderWritten) {
  const auto file = writeScene("order", R"([sets.p]
kind = "list"
positions = [[1, 2, 3], [4, 5, 6]]
[forces.zeta]
kind = "weight"
[forces.alpha]
kind = "coulomb"
)");
  sim::Simulation sim;
  SceneSource::read(file).build(sim, testing::assets());
  ASSERT_EQ(sim.forces().size(), 2);
  EXPECT_EQ(sim.forces()[0].name(), "ConstantAcceleration");  // written first, sorts last
  EXPECT_EQ(sim.forces()[1].name(), "PairwiseCoulomb");
}

TEST(SceneReader, IncludeWithOverridesIsAThreeLineVariant) {
  writeScene("base", kBall);
  const auto file = writeScene(
      "variant", "include = \"base.toml\"\n[overrides.colliders.floor]\nrestitution = 0.9\n");
  sim::Simulation sim;
  SceneSource::read(file).build(sim, testing::assets());
  EXPECT_EQ(sim.colliders().size(), 1);
  EXPECT_EQ(sim.particles().size(), 1);
  // An override of a key the included scene lacks is an error, with the nearest.
  const auto bad = writeScene(
      "variant_bad", "include = \"base.toml\"\n[overrides.colliders.flor]\nrestitution = 0.9\n");
  try {
    SceneSource::read(bad);
    FAIL() << "accepted an override of a missing key";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'floor'?"), std::string::npos) << e.what();
  }
}

TEST(SceneReader, SpringsChainJoinNeighboursAtTheirStartDistance) {
  const auto file = writeScene("chain", R"([sets.c]
kind = "line"
count = 5
step = [0, 3, 4]
[forces.s]
kind = "springs"
set = "c"
ks = 10
)");
  sim::Simulation sim;
  Scene s = SceneSource::read(file).build(sim, testing::assets());
  ASSERT_EQ(s.springs.size(), 1u);
  ASSERT_EQ(s.springs[0]->size(), 4);
  EXPECT_DOUBLE_EQ((*s.springs[0])[2].rest, 5.0);  // |(0, 3, 4)|
  EXPECT_EQ((*s.springs[0])[2].i, 2);
  EXPECT_EQ((*s.springs[0])[2].j, 3);
}

TEST(SceneReader, RandomSetsRepeatWithTheirSeedAndStayInTheirShape) {
  const std::string text =
      "[sets.r]\nkind = \"random\"\ncount = 500\nshape = \"sphere\"\nradius = 2\ncentre = [1, 1, "
      "1]\nseed = 3\n";
  sim::Simulation a, b;
  SceneSource::read(writeScene("rand_a", text)).build(a, testing::assets());
  SceneSource::read(writeScene("rand_b", text)).build(b, testing::assets());
  EXPECT_EQ(a.stateHash(), b.stateHash());
  const auto& x = a.particles().positions();
  EXPECT_LE(((x.colwise() - Eigen::Vector3d(1, 1, 1)).colwise().norm()).maxCoeff(), 2.0);
  // Uniform in the ball: the mean radius^3 is half the radius^3 (P(r < s) = (s/R)^3).
  const Eigen::ArrayXd r3 =
      (x.colwise() - Eigen::Vector3d(1, 1, 1)).colwise().norm().array().cube();
  // Standard error of the mean of a uniform on [0, 8]: 8/sqrt(12 * 500) = 0.10; 4 sigma.
  EXPECT_NEAR(r3.mean(), 4.0, 0.41);
}

TEST(ExpressionForce, EvaluatesEveryParticleInBulk) {
  ExpressionForce f(
      {{"-k * x", Place{}, "fx"}, {"m * t", Place{}, "fy"}, {"i + vz", Place{}, "fz"}},
      {{"k", 3.0}});
  sim::ParticleSystem ps;
  ps.add({1, 0, 0}, {0, 0, 0.5}, 2.0);
  ps.add({-2, 0, 0}, {0, 0, 0}, 4.0);
  Eigen::Matrix3Xd force = Eigen::Matrix3Xd::Zero(3, 2);
  f.accumulate(ps, ps.positions(), ps.velocities(), 0.25, force);
  EXPECT_EQ(force.col(0), Eigen::Vector3d(-3, 0.5, 0.5));
  EXPECT_EQ(force.col(1), Eigen::Vector3d(6, 1.0, 1));
}

TEST(ExpressionForce, AnUnknownVariableIsAnErrorAtLoad) {
  EXPECT_THROW(
      ExpressionForce({{"-k * x", Place{}, "fx"}, {"0", Place{}, "fy"}, {"0", Place{}, "fz"}}, {}),
      ExpressionError);
}

}  // namespace
}  // namespace opensim::scene
