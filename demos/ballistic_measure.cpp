#include "demos/ballistic_measure.h"

#include <algorithm>

#include "demos/scene_demo.h"
#include "sim/forces.h"

namespace opensim::demos {

ErrorMeasure ballisticFromBirth(const std::string& sizeName, double tolerance) {
  ErrorMeasure m;
  m.what = "max distance of a spark from its exact parabola / " + sizeName;
  m.tolerance = tolerance;
  m.needsReference = false;
  m.atFrame = [](const Demo& run, const Eigen::Matrix3Xd*) {
    const auto& demo = static_cast<const SceneDemo&>(run);  // a scene's measure
    const auto& forces = demo.simulation().forces();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int f = 0; f < forces.size(); ++f)
      if (const auto* weight = dynamic_cast<const sim::Weight*>(&forces[f])) g += weight->g;
    const auto& ps = demo.particles();
    double worst = 0;
    for (const auto& e : demo.scene().emitters) {
      for (int k = 0; k < e->capacity(); ++k) {
        if (!e->alive(k)) continue;
        const double age = demo.time() - e->bornAt(k);
        const Eigen::Vector3d exact =
            e->bornPosition(k) + e->bornVelocity(k) * age + 0.5 * age * age * g;
        worst = std::max(worst, (ps.position(e->first() + k) - exact).norm());
      }
    }
    return worst / demo.scene().look.size;
  };
  return m;
}

}  // namespace opensim::demos
