// The one exception type of the renderer: what() names the file, size or GL object at fault
// and what was expected, so a failed render can be fixed without a debugger.
#pragma once

#include <stdexcept>

namespace opensim::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace opensim::render
