#include "scene/merges.h"

#include <algorithm>
#include <memory>

namespace opensim::scene {

void Merge::resolve(sim::ParticleSystem& ps, double dt) {
  for (int k = 0; k < set.count; ++k) {
    if (times[size_t(k)] >= 0) continue;
    const int i = set.first + k;
    for (int j = into.first; j < into.first + into.count; ++j) {
      if (j == i || (ps.position(i) - ps.position(j)).norm() > distance) continue;
      ps.block(j);
      ps.block(i);
      times[size_t(k)] = ps.time() + dt;  // the time at the end of this step
      break;
    }
  }
}

bool Merge::any() const {
  return std::any_of(times.begin(), times.end(), [](double t) { return t >= 0; });
}

void mergeCollider(Reader& r, Build& b) {
  const SetRange* set = b.set(r, "set");
  const SetRange* into = b.set(r, "into");
  const double distance = r.number("distance");
  if (!set || !into) return;
  auto merge = std::make_shared<Merge>();
  merge->set = {set->first, set->count, nullptr};
  merge->into = {into->first, into->count, nullptr};
  merge->distance = distance;
  merge->times.assign(size_t(set->count), -1.0);
  b.sim.addAfterStep([merge](sim::ParticleSystem& ps, double dt) { merge->resolve(ps, dt); });
  if (b.merges) b.merges->push_back(merge);
}

}  // namespace opensim::scene
