// The parameter list of the per-demo tests: every demo in the registry, so adding a demo
// adds its golden, sensitivity and state-hash tests with no test code.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "demos/demo.h"

namespace opensim::golden {

inline std::vector<std::string> registryDemoNames() {
  std::vector<std::string> names;
  for (const auto& d : demos::registry()) names.push_back(d.name);
  return names;
}

// GoogleTest names allow letters, digits and '_' only.
inline std::string testNameOf(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& ch : name) {
    const bool ok =
        (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9');
    if (!ok) ch = '_';
  }
  return name;
}

}  // namespace opensim::golden
