// The voxel force field overlay (`--show field`): the thesis drew its voxel structures as a
// box of cells with one vector per cell (figures 5.2.2.1 and 5.3.2a). Used by the fireball
// and reconstruction demos.
#pragma once

#include "render/renderer.h"
#include "sim/voxel_grid.h"

namespace opensim::demos {

inline const render::Color kFieldColour{0.35f, 0.95f, 0.55f, 0.85f};

// The 12 edges of the grid's bounding box.
void drawFieldBox(render::Renderer& r, const sim::VectorField& field,
                  const render::Color& colour = {0.5f, 0.75f, 0.6f, 0.6f});

// Which cells get an arrow: every `stride`-th cell along each axis, in every layer or only
// in the layer through the grid's centre normal to axis `sliceNormal` (0 x, 1 y, 2 z; -1 =
// every layer), and only cells whose centre lies within `maxDistance` of the grid's centre
// (0 = no limit).
struct FieldSampling {
  int stride = 1;
  int sliceNormal = -1;
  double maxDistance = 0;
};

// One arrow per sampled cell, from its centre along its vector, scaled so the longest drawn
// arrow is `longest` world units.
void drawFieldArrows(render::Renderer& r, const sim::VectorField& field, const FieldSampling& s,
                     float longest, const render::Color& colour = kFieldColour);

}  // namespace opensim::demos
