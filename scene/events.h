// [events.NAME]: what happens once at a time (an explosion, an impulse, particles held or
// released), one kind per entry like the forces. A parameter that changes at a time is a
// keyframed key with `interpolation = "step"` (docs/scenes.md, Keyframes).
#pragma once

#include "scene/kinds.h"

namespace opensim::scene {

const std::vector<KindEntry>& eventKinds();
const Keys& eventKeys();  // common to every kind: `time`

}  // namespace opensim::scene
