// [emitters.NAME] in a scene: built into a pool after the sets, stepped by the scene demo,
// keyframed rate and path read from both keyframe forms, bad keyframes reported at their
// place, and `--set emitter.NAME.rate` reaching the rate.
#include <gtest/gtest.h>

#include "demos/scene_demo.h"
#include "tests/scene/scene_test_support.h"

namespace opensim::scene {
namespace {
using testing::errorsOf;
using testing::writeScene;

const std::string kFountain = R"(title = "fountain"
[sets.ground]
kind = "list"
positions = [[0, 0, 0]]
blocked = [0]
[emitters.sparks]
rate = [[0, 60], [1, 60], [1.5, 0]]
lifetime = 0.5
max = 200
position = { keys = [[0, 0, 0, 0], [1, 10, 0, 0]], interpolation = "step" }
velocity = "cone"
angle = 20
speed = 12
colors = [[1, 1, 0.8], [1, 0.3, 0, 0]]
sizes = [1, 0.2]
[forces.gravity]
kind = "weight"
)";

TEST(SceneEmitters, AnEmitterIsAPoolAfterTheSetsStepppedByTheScene) {
  const auto file = writeScene("fountain", kFountain);
  const auto info = demos::sceneDemoInfo(file);
  auto demo = info.make({}, demos::Assets(testing::assets()));
  const auto& scene = static_cast<const demos::SceneDemo&>(*demo).scene();
  ASSERT_EQ(scene.emitters.size(), 1u);
  const sim::Emitter& e = *scene.emitters.front();
  EXPECT_EQ(e.first(), 1);  // after the set's one particle
  EXPECT_EQ(demo->particles().size(), 201);
  for (int f = 0; f < 30; ++f) demo->step(1.0 / 30);
  EXPECT_NEAR(double(e.born()), 60, 1);        // 60/s for 1 s
  EXPECT_NEAR(e.aliveCount(), 60 * 0.5, 1.5);  // rate x lifetime
  for (int f = 0; f < 45; ++f) demo->step(1.0 / 30);
  // The rate falls linearly to 0 from 1 to 1.5 s: 15 more births; the step path moved to x 10.
  EXPECT_NEAR(double(e.born()), 75, 1.5);
  EXPECT_EQ(e.spec().position.at(1.2), Eigen::Vector3d(10, 0, 0));
}

TEST(SceneEmitters, SetEmitterNameRateReachesTheRate) {
  const auto file = writeScene("fountain", kFountain);
  const auto info = demos::sceneDemoInfo(file);
  auto demo = info.make({"emitter.sparks.rate=300"}, demos::Assets(testing::assets()));
  for (int f = 0; f < 30; ++f) demo->step(1.0 / 30);
  const auto& scene = static_cast<const demos::SceneDemo&>(*demo).scene();
  EXPECT_EQ(scene.emitters.front()->aliveCount(), 150);  // 300/s x 0.5 s
  EXPECT_THROW(info.make({"emitter.sparks.rate=-1"}, demos::Assets(testing::assets())),
               demos::ParamError);  // its range
}

TEST(SceneEmitters, BadKeyframesAndKeysAreReportedAtTheirPlace) {
  const std::string text = R"([emitters.e]
rate = [[0, 10], [0, 20]]
position = { keys = [[0, 1, 2]], interpolation = "smooth" }
lifetim = 3
)";
  const std::string e = errorsOf("bad_emitter", text);
  const std::string file = writeScene("bad_emitter", text).string();
  EXPECT_NE(e.find(file + ":2:18: emitters.e.rate: expected keyframes [[t, value], ...] with "
                          "increasing t"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(file + ":3:22: emitters.e.position: expected keyframes [[t, x, y, z], ...]"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("emitters.e.position.interpolation: 'smooth' is not valid"), std::string::npos)
      << e;
  EXPECT_NE(e.find(file + ":4:11: emitters.e.lifetim: unknown key; did you mean 'lifetime'?"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace opensim::scene

namespace opensim::scene {
namespace {

// scenes/scale/million.toml at a thousandth of its size: five shells of sparks/5 each, every
// spark alive in every frame (respawn), and none ever below the ground, which the splatted
// sprites are not depth tested against (render/renderer.h, drawSprites).
TEST(SceneEmitters, TheMillionSparksStayAliveAndAboveTheGround) {
  auto source = SceneSource::read(OPENSIM_SOURCE_DIR "/scenes/scale/million.toml");
  source.set({"sparks=1000"});
  demos::SceneDemo demo(source, demos::Assets(testing::assets()));
  ASSERT_EQ(demo.scene().emitters.size(), 5u);
  double lowest = 1e300;
  for (int frame = 0; frame < 300; ++frame) {
    demo.step(1.0 / 30);
    int alive = 0;
    for (const auto& e : demo.scene().emitters) {
      alive += e->aliveCount();
      for (int k = 0; k < e->capacity(); ++k)
        if (e->alive(k)) lowest = std::min(lowest, demo.particles().position(e->first() + k).y());
    }
    ASSERT_EQ(alive, 1000) << "frame " << frame;
  }
  EXPECT_GT(lowest, demo.scene().look.groundY);
}

}  // namespace
}  // namespace opensim::scene
