// The scene files in scenes/ and the format's description: every file checks, a scene's
// registry entry is the same run as the file, every view the schema allows exists, the JSON
// Schema is valid JSON naming every kind, and docs/scenes.md carries the schema's reference.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "demos/scene_demo.h"
#include "scene/kinds.h"
#include "scene/schema.h"
#include "tests/scene/scene_test_support.h"

namespace opensim::demos {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> sceneFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(OPENSIM_SOURCE_DIR "/scenes"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  return files;
}

TEST(SceneFiles, EveryBuiltInSceneChecks) {
  const auto files = sceneFiles();
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    const auto errors = scene::check(f, scene::testing::assets());
    EXPECT_TRUE(errors.empty()) << scene::SceneError(errors).what();
  }
}

TEST(SceneFiles, TheRegistryEntryAndTheFileAreTheSameRun) {
  const DemoInfo& byName = findDemo("rope");
  const DemoInfo& byFile = findDemo(OPENSIM_SOURCE_DIR "/scenes/rope.toml");
  EXPECT_EQ(&byName, &byFile);
  auto a = byName.make({"ks=40"}, Assets::locate());
  auto b = sceneDemoInfo(OPENSIM_SOURCE_DIR "/scenes/rope.toml")
               .make({"forces.springs.ks=40"}, Assets::locate());
  for (int f = 0; f < 30; ++f) a->step(1.0 / 30), b->step(1.0 / 30);
  EXPECT_EQ(a->simulation().stateHash(), b->simulation().stateHash());
  auto c = byName.make({}, Assets::locate());
  for (int f = 0; f < 30; ++f) c->step(1.0 / 30);
  EXPECT_NE(a->simulation().stateHash(), c->simulation().stateHash());  // ks=40 did change it
}

TEST(SceneFiles, ListParamsOffersEveryKeyTheSceneSets) {
  const DemoInfo& rope = findDemo("rope");
  auto has = [&](const std::string& key) {
    return std::any_of(rope.params.begin(), rope.params.end(),
                       [&](auto& p) { return p.key == key; });
  };
  for (const char* key :
       {"ks", "integrator", "dt", "forces.springs.kd", "sets.rope.count", "look.size"})
    EXPECT_TRUE(has(key)) << key;
  EXPECT_THROW(rope.make({"forces.springs.ks=-1"}, Assets::locate()), ParamError);  // its range
}

// Vectors, colours and strings are --set as TOML, checked by the scene with the key named.
TEST(SceneFiles, SetReachesVectorColourAndTextKeys) {
  const DemoInfo& rope = findDemo("rope");
  for (const char* key : {"sets.rope.start", "look.background", "title"})
    EXPECT_TRUE(std::any_of(rope.params.begin(), rope.params.end(), [&](auto& p) {
      return p.key == key;
    })) << key;
  const auto demo = rope.make(
      {"sets.rope.start=[0, 50, 0]", "look.background=[1, 0, 0, 1]", "title=A shorter fall"},
      Assets::locate());
  const auto& scene = static_cast<const SceneDemo&>(*demo).scene();
  EXPECT_EQ(demo->simulation().particles().position(0), Eigen::Vector3d(0, 50, 0));
  EXPECT_EQ(scene.look.background, Eigen::Vector4d(1, 0, 0, 1));
  EXPECT_EQ(scene.title, "A shorter fall");
  try {
    rope.make({"sets.rope.start=[0, 50]"}, Assets::locate());
    ADD_FAILURE() << "a two-number start was accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("sets.rope.start"), std::string::npos) << e.what();
  }
}

TEST(SceneSchema, EveryViewItAllowsIsImplemented) {
  const auto& look = scene::findTable("look")->keys;
  const auto view = std::find_if(look.begin(), look.end(), [](auto& k) { return k.key == "view"; });
  ASSERT_NE(view, look.end());
  for (const auto& name : view->choices) EXPECT_NE(findView(name), nullptr) << name;
}

TEST(SceneSchema, IsJsonNamingEveryKind) {
  const auto schema = nlohmann::json::parse(scene::jsonSchema());
  const auto& forces = schema["properties"]["forces"]["additionalProperties"]["oneOf"];
  ASSERT_EQ(forces.size(), scene::forceKinds().size());
  for (size_t k = 0; k < forces.size(); ++k)
    EXPECT_EQ(forces[k]["properties"]["kind"]["enum"][0], scene::forceKinds()[k].kind.name);
  EXPECT_EQ(schema["properties"]["solver"]["properties"]["dt"]["maximum"], 1);
}

TEST(SceneSchema, TheDocCarriesTheReferenceOfTheSchema) {
  std::ifstream in(OPENSIM_SOURCE_DIR "/docs/scenes.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_NE(doc.str().find(scene::markdownReference()), std::string::npos)
      << "docs/scenes.md is out of step with the schema; regenerate its reference with\n"
         "  opensim scene --markdown";
}

}  // namespace
}  // namespace opensim::demos
