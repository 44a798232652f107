// Bad --set values are refused before a demo is built, by an error naming the parameter:
// out of range, not a number, not one of the choices, or (water) a particle on the pinned
// border.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "demos/demo.h"

namespace opensim::demos {
namespace {

struct BadValues {
  std::string demo;
  std::vector<std::string> assignments;
};

class RefusedValues : public testing::TestWithParam<BadValues> {};

TEST_P(RefusedValues, NameTheParameter) {
  const BadValues& b = GetParam();
  for (const std::string& bad : b.assignments) {
    try {
      findDemo(b.demo).make({bad}, Assets::locate());
      ADD_FAILURE() << b.demo << ": " << bad << " was accepted";
    } catch (const ParamError& e) {
      // The message names the parameter and the value it refused.
      const std::string key = bad.substr(0, bad.find('=')), value = bad.substr(bad.find('=') + 1);
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(value), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Demos, RefusedValues,
    testing::Values(
        BadValues{"cloth", {"ks=-1", "kd=1e9", "viscosity=-0.1", "g=abc", "dt=0"}},
        BadValues{"fireball",
                  {"speed=-1", "force=0", "sets.fireball.style_blend=maybe", "size=0", "mass=x"}},
        BadValues{"reconstruction",
                  {"radius=200", "gain=-1", "viscosity=x", "scale=3", "timelapse=0"}},
        BadValues{"water", {"ks=-1", "ks=abc", "pull=1000", "particle=0", "particle=31"}},
        BadValues{"rope", {"integrator=leapfrog", "particles=1", "ks=1e9"}}),
    [](const auto& test) { return test.param.demo; });

}  // namespace
}  // namespace opensim::demos
