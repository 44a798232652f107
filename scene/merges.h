// Collider kind "merge": a particle of one set that comes within `distance` of a particle of
// another sticks to it, and both stop for good (blocked): the planet that reaches its sun's
// surface falls in (thesis 5.1.2). Checked after every solver step; when each merge happened
// is kept for views (an impact flash) and checkpoints.
#pragma once

#include <vector>

#include "scene/kinds.h"

namespace opensim::scene {

struct Merge {
  SetRange set, into;  // particles of `set` merge into particles of `into`
  double distance = 1;
  std::vector<double> times;  // per particle of `set`: the time it merged, or -1

  // After a step of dt from ps.time(): every particle of `set` not merged yet that is within
  // `distance` of one of `into` merges with it (the first, in index order).
  void resolve(sim::ParticleSystem& ps, double dt);
  bool any() const;  // has a merge happened?
};

// The factory of [colliders.NAME] kind = "merge" (its keys are in kinds.cpp's table).
void mergeCollider(Reader& r, Build& b);

}  // namespace opensim::scene
