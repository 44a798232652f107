// The one list of demos, in the thesis's order (chapter 5). Adding a demo: write its file
// (see charges.cpp as the template), declare its info function here and add it to the table;
// the program, the index page, the physics smoke test and the golden tests pick it up.
#include <algorithm>

#include "demos/demo.h"

namespace opensim::demos {

DemoInfo chargesDemo();         // 5.1.1
DemoInfo planetsDemo();         // 5.1.2
DemoInfo ropeDemo();            // 5.1.3
DemoInfo collisionDemo();       // 5.1.4
DemoInfo waterDemo();           // 5.2.1
DemoInfo fireballDemo();        // 5.2.2
DemoInfo explosionDemo();       // 5.2.3
DemoInfo fireworksDemo();       // 5.2.4
DemoInfo clothDemo();           // 5.2.5
DemoInfo reconstructionDemo();  // 5.3

const std::vector<DemoInfo>& registry() {
  static const std::vector<DemoInfo> demos = {
      chargesDemo(),
      planetsDemo(),
      ropeDemo(),
      collisionDemo(),
      waterDemo(),
      fireballDemo(),
      explosionDemo(),
      fireworksDemo(),
      clothDemo(),
      reconstructionDemo(),
  };
  return demos;
}

const DemoInfo& findDemo(const std::string& name) {
  const auto& demos = registry();
  auto it = std::find_if(demos.begin(), demos.end(), [&](auto& d) { return d.name == name; });
  if (it != demos.end()) return *it;
  std::string names;
  for (const auto& d : demos) names += (names.empty() ? "" : ", ") + d.name;
  throw ParamError("unknown demo '" + name + "'; valid demos: " + names + " (or 'all')");
}

}  // namespace opensim::demos
