// Electric charges (thesis 5.1.1). Four equal charges on the x axis, the two outer ones
// blocked; the inner two feel only Coulomb forces and oscillate about their equilibrium.
// This file is the template every demo follows: parameters, scene set-up in the
// constructor (as in the thesis's listing), a step, a draw, and an entry for registry.cpp.
#include <array>
#include <cmath>

#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/forces.h"

namespace opensim::demos {
namespace {

class ChargesDemo : public ParticleDemo {
 public:
  ChargesDemo(const Params& p) : ParticleDemo(p) {
    // ps.setNumParticles(4) and the positions of the listing; q = 1 each.
    auto& ps = sim_.particles();
    const double inner = p.real("inner"), q = p.real("charge"), m = p.real("mass");
    ps.add({-10, 0, 0}, {0, 0, 0}, m, q);
    ps.add({-inner, 0, 0}, {0, 0, 0}, m, q);
    ps.add({inner, 0, 0}, {0, 0, 0}, m, q);
    ps.add({10, 0, 0}, {0, 0, 0}, m, q);
    ps.block(0);  // the outer charges are fixed
    ps.block(3);
    // calculateElectricForce: Force::electric(ps, 200)
    sim_.forces().add<sim::PairwiseCoulomb>(p.real("C"));
  }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const float sway = 12 * std::sin(0.2f * float(time()));  // a slow sway, from simulated time
    r.beginFrame(render::Camera::orbit({0, 0, 0}, 25, sway, 14));
    r.drawGround(-4, 40, 2);
    const auto& ps = particles();
    const auto x = toFloat(ps.positions());
    r.drawSpheres({x.data() + 1, 2}, 0.7f, {1.0f, 0.85f, 0.3f, 1});  // free charges
    r.drawSpheres({x.data(), 1}, 0.9f, {0.55f, 0.6f, 0.7f, 1});      // blocked
    r.drawSpheres({x.data() + 3, 1}, 0.9f, {0.55f, 0.6f, 0.7f, 1});
    r.drawLines(std::vector<render::Vec3f>{{-12, 0, 0}, {12, 0, 0}}, {0.5f, 0.5f, 0.55f, 0.6f}, 1);
    // Ticks at the equilibrium +-x_e the inner pair swings about.
    const float e = float(equilibrium_);
    r.drawLines(
        std::vector<render::Vec3f>{{-e, -1.2f, 0}, {-e, 1.2f, 0}, {e, -1.2f, 0}, {e, 1.2f, 0}},
        {0.45f, 0.9f, 0.55f, 0.8f}, 2);
    const std::array<render::Color, 1> glow{render::Color(1.0f, 0.75f, 0.3f, 0.35f)};
    r.drawSprites({x.data() + 1, 2}, glow, 3.2f, nullptr, render::Blend::Additive);
    drawParticleOverlays(r, sim_, c.overlays, 4.0f);
  }

 private:
  // Where the inner pair would rest: 1/(10-x)^2 = 1/(2x)^2 + 1/(10+x)^2 (equal charges, the
  // fixed ones at -10 and 10), by bisection; the net force falls from +inf at 0 to -inf at 10.
  static double equilibrium() {
    double lo = 0.01, hi = 9.99;
    for (int i = 0; i < 100; ++i) {
      const double x = 0.5 * (lo + hi);
      const double net = 1 / (4 * x * x) + 1 / ((10 + x) * (10 + x)) - 1 / ((10 - x) * (10 - x));
      (net > 0 ? lo : hi) = x;
    }
    return 0.5 * (lo + hi);
  }

  double equilibrium_ = equilibrium();
};

}  // namespace

DemoInfo chargesDemo() {
  DemoInfo d;
  d.name = "charges";
  d.title = "Electric charges";
  d.description = "Four equal charges, the outer two fixed: the inner pair oscillates (Coulomb)";
  d.section = "5.1.1";
  d.defaultSeconds = 10;
  d.stillTimes = {0, 1.5, 5};
  d.defaultOverlays = "velocities,forces";
  d.params = {
      real("C", 200, 0.001, 1e6, "Coulomb constant (the thesis uses 200, not SI)"),
      real("charge", 1, 0.001, 100, "charge q of every particle"),
      real("mass", 1, 0.001, 1e6, "mass of every particle"),
      real("inner", 5, 0.5, 9.5, "start position |x| of the inner charges"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "charges velocity-verlet x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::VelocityVerlet),
      stepParam(1.0 / 30),
  };
  // Error: how far the charges stray from a far finer run, over the 20 units the fixed
  // charges span (1e-3 of it is under a pixel at 720p).
  d.accuracy = deviationFromReference("the fixed charges' span", 20);
  d.create = [](const Params& p, const Assets&) { return std::make_unique<ChargesDemo>(p); };
  return d;
}

}  // namespace opensim::demos
