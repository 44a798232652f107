#include "python/python_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "render/renderer.h"
#include "sim/forces.h"

namespace opensim::python {

SimulationScene::SimulationScene(std::shared_ptr<sim::Simulation> simulation, double maxDt)
    : sim_(std::move(simulation)), maxDt_(maxDt) {
  sim::checkStep(maxDt, "Scene(simulation, dt=...)");
}

void SimulationScene::step(double frameSeconds) {
  const int steps = std::max(1, int(std::ceil(frameSeconds / maxDt_ - 1e-9)));
  for (int s = 0; s < steps; ++s) sim_->step(frameSeconds / steps);
}

std::string SimulationScene::solverLabel() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s, dt %g", std::string(sim::name(sim_->integrator())).c_str(),
                maxDt_);
  return buf;
}

void SimulationScene::draw(demos::DrawContext& c) const {
  const auto& ps = sim_->particles();
  if (!framing_) {
    const Eigen::Matrix3Xd& x = ps.positions();
    const Eigen::Vector3d centre =
        ps.empty() ? Eigen::Vector3d::Zero()
                   : Eigen::Vector3d(0.5 * (x.rowwise().minCoeff() + x.rowwise().maxCoeff()));
    framing_ = Framing{centre.cast<float>(), float(std::max(demos::largestSide(x), 1e-3))};
  }
  auto& r = c.renderer;
  const float size = framing_->size;
  r.beginFrame(render::Camera::orbit(framing_->centre, 1.8f * size, 30, 20));
  const auto points = demos::toFloat(ps.positions());
  std::vector<render::Vec3f> free, pinned;
  for (int i = 0; i < ps.size(); ++i)
    (ps.isBlocked(i) ? pinned : free).push_back(points[size_t(i)]);
  const float radius = 0.012f * size;
  r.drawSpheres(free, radius, {0.85f, 0.55f, 0.3f, 1});
  r.drawSpheres(pinned, 1.5f * radius, {0.6f, 0.62f, 0.68f, 1});
  for (int f = 0; f < sim_->forces().size(); ++f) {
    if (const auto* springs = dynamic_cast<const sim::SpringForce*>(&sim_->forces()[f]))
      demos::drawSprings(r, ps, springs->springs, 1.5f);
  }
  demos::drawParticleOverlays(r, *sim_, c.overlays, 0.1f * size);
}

}  // namespace opensim::python
