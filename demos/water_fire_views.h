// Named views (a scene's [look] view, demos/scene_demo.h) for thesis 5.2's effects:
//   water-pool       the first mesh set as a sunlit, textured water surface in a tiled pool
//                    whose rim is the grid's corners (5.2.1); `--show springs` lifts the
//                    springs off the surface;
//   explosion-cloud  the sets as fire sprites cooling from white to red since the scene's
//                    first `scatter` event, the cube its velocities fill, a flash at each
//                    burst and a night sky; look.size is the cloud's width (5.2.3);
//   volcano          each emitter's sparks coloured by their remaining life (0 to 1 life
//                    units) through its `colors`, over a volcano whose crater is the origin;
//                    look.size is the fountain's height (5.2.4).
#pragma once

#include "demos/scene_demo.h"

namespace opensim::demos {

void waterPoolView(const SceneDemo& demo, DrawContext& context);
void explosionCloudView(const SceneDemo& demo, DrawContext& context);
void volcanoView(const SceneDemo& demo, DrawContext& context);

}  // namespace opensim::demos
