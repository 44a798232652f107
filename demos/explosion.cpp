// Explosion (thesis 5.2.3). 500 particles and no forces, stepped with Euler. At the moment of
// the explosion every particle is put at the origin with a random velocity whose components
// are uniform in [-a/2, a/2): the cloud grows as a cube. The thesis fires it on a key press;
// here it fires on a timeline (first at `first`, then every `every` seconds), each burst a
// fresh draw from the seeded generator.
#include <array>
#include <cmath>

#include "demos/checkpoint.h"
#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/random.h"

namespace opensim::demos {
namespace {

class ExplosionDemo : public ParticleDemo {
 public:
  ExplosionDemo(const Params& p)
      : ParticleDemo(p),
        amplitude_(p.real("a")),
        first_(p.real("first")),
        every_(p.real("every")),
        rng_(std::uint64_t(p.integer("seed"))) {
    // ps.setNumParticles(500): all at the origin, at rest, until the first explosion.
    for (int i = 0; i < p.integer("particles"); ++i) sim_.particles().add({0, 0, 0});
    // calculateForce does nothing: no forces are added.
    nextExplosion_ = first_;
    if (first_ <= 0) afterStep(0);  // an explosion at t = 0
    sim::Random sky(11);  // decoration only: its own fixed seed, never the physics' stream
    for (auto& s : stars_) s = 4000.0f * sky.onSphere().cast<float>();
  }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const float reach = float(amplitude_ / 2 * std::min(every_, 4.0));  // the cloud's half-size
    const float azimuth = 25 + 6 * float(time());
    r.beginFrame(render::Camera::orbit({0, 0, 0}, 3.0f * reach, azimuth, 15),
                 render::Background{{0.03f, 0.03f, 0.06f, 1}, {0, 0, 0, 1}});
    // A night sky instead of a ground (a ground would double the frame's fill cost).
    r.drawPoints(stars_, 2.0f, {0.75f, 0.8f, 0.95f, 0.7f});
    if (!exploded_) return;  // nothing has happened yet

    // Hot white-yellow at the burst, cooling through orange to a dim red, fading out.
    const float t = float(age() / std::min(every_, 4.0));
    const float heat = std::exp(-2.2f * t), fade = std::max(0.0f, 1 - t * t * t);
    const render::Color hot(1.0f, 0.92f, 0.7f, 1), cool(0.95f, 0.25f, 0.06f, 1);
    std::vector<render::Color> colours(size_t(particles().size()));
    for (size_t i = 0; i < colours.size(); ++i) {
      const float flicker = 0.65f + 0.35f * float((i * 2654435761u) % 1000) / 1000.0f;
      render::Color col = cool + (hot - cool) * heat;
      col.w() = fade * flicker;
      colours[i] = col;
    }
    // The cube the cloud fills, half-size a t / 2 (what the test checks): a faint outline.
    const float half = float(amplitude_ / 2 * age());
    std::vector<render::Vec3f> edges;
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < 4; ++k) {
        render::Vec3f a(0, 0, 0);
        a[(axis + 1) % 3] = (k & 1) ? half : -half;
        a[(axis + 2) % 3] = (k & 2) ? half : -half;
        render::Vec3f b = a;
        a[axis] = -half;
        b[axis] = half;
        edges.insert(edges.end(), {a, b});
      }
    }
    r.drawLines(edges, {0.9f, 0.5f, 0.3f, 0.25f * fade}, 1);
    const auto x = toFloat(particles().positions());
    const render::Texture& fire = r.texture(c.assets.file("textures/fire_sprite.png"));
    r.drawSprites(x, colours, 0.075f * reach * (1 + 0.5f * t), &fire, render::Blend::Additive);
    if (age() < 0.5) {  // the flash of the burst itself
      const std::array<render::Vec3f, 1> origin{render::Vec3f::Zero()};
      const std::array<render::Color, 1> flash{render::Color(1, 0.9f, 0.7f, float(1 - 2 * age()))};
      r.drawSprites(origin, flash, 0.9f * reach, nullptr, render::Blend::Additive);
    }
    drawParticleOverlays(r, sim_, c.overlays, 0.2f * reach);
  }

 protected:
  void afterStep(double) override {
    if (time() >= nextExplosion_ - 1e-9) {
      explode();
      exploded_ = true;
      lastExplosion_ = time();
      nextExplosion_ += every_;
    }
  }

  void saveExtra(StateWriter& out) const override {
    for (std::uint64_t word : rng_.state()) out.u64(word);
    out.f64(nextExplosion_);
    out.f64(lastExplosion_);
    out.boolean(exploded_);
  }
  void restoreExtra(StateReader& in) override {
    sim::Random::State s;
    for (auto& word : s) word = in.u64();
    rng_.setState(s);
    nextExplosion_ = in.f64();
    lastExplosion_ = in.f64();
    exploded_ = in.boolean();
  }

 private:
  // explode(ps, amplitude): every particle to the origin, velocity components uniform in
  // [-a/2, a/2) (the thesis draws rand() % a - a/2, integers; these are continuous).
  double age() const { return time() - lastExplosion_; }  // seconds since the last burst

 public:
  // The cloud's width when the next burst comes (at most 4 s after the last).
  double cloudSize() const { return amplitude_ * std::min(every_, 4.0); }

 private:
  void explode() {
    auto& ps = sim_.particles();
    for (int i = 0; i < ps.size(); ++i) {
      ps.setPosition(i, Eigen::Vector3d::Zero());
      const double h = amplitude_ / 2;
      const double vx = rng_.uniform(-h, h), vy = rng_.uniform(-h, h), vz = rng_.uniform(-h, h);
      ps.setVelocity(i, {vx, vy, vz});
    }
  }

  double amplitude_, first_, every_;
  double nextExplosion_ = 0, lastExplosion_ = 0;
  bool exploded_ = false;
  std::array<render::Vec3f, 700> stars_;
  sim::Random rng_;
};

}  // namespace

DemoInfo explosionDemo() {
  DemoInfo d;
  d.name = "explosion";
  d.title = "Explosion";
  d.description = "500 particles thrown from one point with random velocities, on a timeline";
  d.section = "5.2.3";
  d.defaultSeconds = 10;
  d.stillTimes = {1.15, 2.2, 3.8};
  d.defaultOverlays = "";
  d.params = {
      integer("particles", 500, 1, 20000, "number of particles"),
      real("a", 60, 0.1, 1000, "amplitude: velocity components uniform in [-a/2, a/2)"),
      real("first", 1, 0, 100, "time of the first explosion (s)"),
      real("every", 4, 0.1, 100, "seconds between explosions"),
      integer("seed", 1, 0, 2147483647, "random seed (the same seed gives the same bursts)"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "explosion euler x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::Euler),
      stepParam(1.0 / 30),
  };
  // No force acts between bursts, so every method is exact; the error is there to show it.
  d.accuracy = deviationFromReference("the cloud's width", [](const Demo& run) {
    return static_cast<const ExplosionDemo&>(run).cloudSize();
  });
  d.create = [](const Params& p, const Assets&) { return std::make_unique<ExplosionDemo>(p); };
  return d;
}

}  // namespace opensim::demos
