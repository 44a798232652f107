// Writes scene text to a temporary file and builds it, for the scene tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene.h"
#include "tests/support/temp_folder.h"

namespace opensim::scene::testing {

inline std::filesystem::path writeScene(const std::string& name, const std::string& text) {
  // One folder per process (ctest runs the scene tests side by side), removed at its exit.
  static const opensim::testing::TempFolder dir("scene_tests");
  const auto file = dir / (name + ".toml");
  std::ofstream(file) << text;
  return file;
}

inline std::filesystem::path assets() {
  return OPENSIM_SOURCE_DIR "/assets";
}

// Every error of building `text`, as one string ("" when it builds).
inline std::string errorsOf(const std::string& name, const std::string& text) {
  const auto errors = check(writeScene(name, text), assets());
  return errors.empty() ? "" : SceneError(errors).what();
}

}  // namespace opensim::scene::testing
