// A scene built in Python: a sim::Simulation shared with the Python object, stepped in equal
// sub-steps that fit a frame (as ParticleDemo does) and drawn generically: spheres at the
// particles (pinned ones grey), every SpringForce's springs, the asked-for overlays, the
// camera framing the particles as they were at the first frame drawn.
#pragma once

#include <memory>
#include <optional>

#include "demos/demo.h"
#include "render/camera.h"
#include "sim/simulation.h"

namespace opensim::python {

class SimulationScene : public demos::Demo {
 public:
  // maxDt: the largest solver step (a frame is split into equal steps no larger).
  SimulationScene(std::shared_ptr<sim::Simulation> simulation, double maxDt);

  void step(double frameSeconds) override;
  void draw(demos::DrawContext& context) const override;
  const sim::ParticleSystem& particles() const override { return sim_->particles(); }
  double time() const override { return sim_->time(); }
  std::string solverLabel() const override;
  const sim::Simulation& simulation() const { return *sim_; }

 private:
  std::shared_ptr<sim::Simulation> sim_;
  double maxDt_;
  struct Framing {
    render::Vec3f centre;
    float size;
  };
  mutable std::optional<Framing> framing_;
};

}  // namespace opensim::python
