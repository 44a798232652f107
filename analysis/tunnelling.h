// Tunnelling: particles fast enough to cross a thin surface within one step must still
// bounce off it, never end up behind it.
#pragma once

#include <cstdint>

#include "sim/integrator.h"

namespace opensim::analysis {

enum class Target {
  Triangle,  // the thesis's (0, 60, -10), (20, 55, 40), (-20, 55, 40), restitution 0.4
  Plane,     // y = 0, restitution 0.8
  Box,       // the cube [-10, 10] x [-20, 0] x [-10, 10] as 12 triangles (MeshCollider), 0.8
  Mesh,  // a bumpy 11 x 11 grid, y = 0.5 sin(x / 3) cos(z / 4) on [-20, 20]^2 (MeshCollider), 0.8
};
constexpr Target kAllTargets[] = {Target::Triangle, Target::Plane, Target::Box, Target::Mesh};
const char* targetName(Target target);

struct TunnellingResult {
  int shots = 0;
  int signFlips = 0;  // steps that crossed the target and ended behind it
  int responses = 0;  // collisions the colliders reported
  double minStepOverDistance = 0.0, maxStepOverDistance = 0.0;  // first step length / distance
};

// `shots` particles under gravity (0, -9, 0), each from the positive side at a random
// distance d in [0.01, 5] from a random aim point of the target (inside the triangle with a
// 5% margin; the box's top face, the mesh's surface), on a random direction within 80 degrees
// of the normal (the box's and the mesh's: +y), at a speed that carries it 10 to 1000 times d
// in one step of dt. After each of `steps` steps, a particle whose straight step crossed the
// target (inside the triangle) and ended more than a rounding distance behind it counts as a
// sign flip of the signed distance; for the box, one that ends inside it; for the mesh, one
// that ends below it. Seeded: reproducible.
TunnellingResult shootAt(Target target, sim::Integrator method, int shots, std::uint32_t seed,
                         double dt = 1.0 / 30.0, int steps = 3);

}  // namespace opensim::analysis
