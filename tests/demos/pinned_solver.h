// The physics tests of the demos check analytic bounds derived from one solver (RK4 or Euler
// at the thesis's step), while each demo's default is the cheaper one docs/accuracy/demos.md
// chose (tested in solver_choice_test.cpp). So they build the demo with that solver pinned.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "demos/demo.h"

namespace opensim::demos {

// `demo` with integrator=`integrator`, dt=`dt`, then `settings` (which may override them).
inline std::unique_ptr<Demo> makeWithSolver(const std::string& demo, const std::string& integrator,
                                            const std::string& dt,
                                            const std::vector<std::string>& settings) {
  std::vector<std::string> all{"integrator=" + integrator, "dt=" + dt};
  all.insert(all.end(), settings.begin(), settings.end());
  return findDemo(demo).make(all, Assets::locate());
}

}  // namespace opensim::demos
