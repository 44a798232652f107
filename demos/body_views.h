// Views a scene's [look] may name (scene_views.cpp lists them): a planet orbiting a sun with
// its predicted Kepler ellipse (thesis 5.1.2), a particle bouncing down a collider onto the
// ground (5.1.4), and a textured mesh on a turntable with its voxel field (5.3).
#pragma once

#include "demos/scene_demo.h"

namespace opensim::demos {

// Particles 0 (a textured sun, as large as the first merge's distance) and 1 (a planet, gone
// once it merged), the planet's fading trail (a set of style "trails": its frames, colour and
// width), the star field, and the Kepler ellipse of the start state under the scene's
// gravitation; the camera frames that ellipse, or both bodies when they are not bound.
void twoBodyOrbitView(const SceneDemo& demo, DrawContext& context);

// Each particle a sphere with a shadow on the ground y = 0 and a fading trail (a "trails"
// set), every collider mesh as glass on posts; the camera follows particle 0 down and along +z.
void bounceView(const SceneDemo& demo, DrawContext& context);

// Every mesh set's textured surface on a backdrop, the camera turning about the origin; the
// field overlay shows the equatorial layer of the voxel field.
void turntableView(const SceneDemo& demo, DrawContext& context);

}  // namespace opensim::demos
