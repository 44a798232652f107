// A scene's error measure without a reference run, for emitters under gravity alone: every
// living emitted particle against its exact parabola x0 + v0 a + g a^2 / 2 since its birth
// (age a, g the sum of the scene's weight forces), the largest miss over look.size. The
// fountain's measure (thesis 5.2.4): its sparks fly free between birth and death.
#pragma once

#include <string>

#include "demos/demo.h"

namespace opensim::demos {

ErrorMeasure ballisticFromBirth(const std::string& sizeName, double tolerance);

}  // namespace opensim::demos
