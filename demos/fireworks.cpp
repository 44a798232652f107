// Fireworks / volcano (thesis 5.2.4). 500 particles leave the origin with random velocities
// in a cone about +y and fall under gravity (Euler). Each has a lifetime in [0, 1]; when it
// drops below 0 the particle starts again from the origin: a continuous fountain. The thesis
// takes 0.01 off the lifetime every frame, so its look depends on the frame rate (SPEC 5
// item 6); here the lifetime falls at `fade` per SIMULATED second (0.3 = 0.01 per 1/30 s).
#include <array>
#include <cmath>

#include "demos/checkpoint.h"
#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/forces.h"
#include "sim/random.h"

namespace opensim::demos {
namespace {

// A truncated cone standing on y = -height: crater radius `top` at y = 0, foot radius `foot`.
render::MeshData cone(float top, float foot, float height) {
  render::MeshData m;
  const int sides = 40;
  const float slope = (foot - top) / height;
  for (int k = 0; k <= sides; ++k) {
    const float a = 2 * 3.14159265f * float(k) / float(sides);
    const render::Vec3f out(std::cos(a), 0, std::sin(a));
    const render::Vec3f n = (out + render::Vec3f(0, slope, 0)).normalized();
    m.positions.push_back(top * out);
    m.positions.push_back(foot * out - render::Vec3f(0, height, 0));
    m.normals.insert(m.normals.end(), {n, n});
  }
  for (std::uint32_t k = 0; k < std::uint32_t(sides); ++k) {
    const std::uint32_t a = 2 * k;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  return m;
}

class FireworksDemo : public ParticleDemo {
 public:
  FireworksDemo(const Params& p)
      : ParticleDemo(p),
        fade_(p.real("fade")),
        g_(p.real("g")),
        spreadXZ_(p.integer("spread")),
        rise_(p.integer("rise")),
        rng_(std::uint64_t(p.integer("seed"))) {
    auto& ps = sim_.particles();
    // ps.setNumOfParticles(500); initialize(p) for each.
    for (int i = 0; i < p.integer("particles"); ++i) {
      ps.add({0, 0, 0});
      initialize(i);
    }
    // calculateForce: Force::constant(*p, gravity), gravity (0, -9, 0).
    sim_.forces().add<sim::Weight>(Eigen::Vector3d(0, -g_, 0));
  }

  // The fountain's height, which the camera frames: the apex rise^2 / 2g of the fastest
  // spark, or where its life ends.
  float height() const {
    const float top = float(rise_ * rise_ / (2 * std::max(g_, 1e-3)));
    return std::clamp(std::min(top, float(rise_ / fade_)), 10.0f, 1000.0f);
  }

  // Every spark against its exact path since its birth, x = v0 t - g t^2 / 2 from the
  // crater: the largest miss over the fountain's height.
  double ballisticError() const {
    const auto& ps = particles();
    double worst = 0;
    for (int i = 0; i < ps.size(); ++i) {
      const double age = time() - bornAt_[size_t(i)];
      const Eigen::Vector3d exact =
          bornVelocity_[size_t(i)] * age - Eigen::Vector3d(0, 0.5 * g_ * age * age, 0);
      worst = std::max(worst, (ps.position(i) - exact).norm());
    }
    return worst / height();
  }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const float height = this->height();
    const float azimuth = 30 + 5 * float(time());
    render::Light light;  // low and from the camera's side, so the cone's flanks shade
    const float side = (azimuth + 75) * 3.14159265f / 180;
    light.direction = -render::Vec3f(std::sin(side), 0.5f, std::cos(side)).normalized();
    light.ambient = 0.15f;
    r.beginFrame(render::Camera::orbit({0, 0.33f * height, 0}, 1.5f * height, azimuth, 9),
                 render::Background{{0.02f, 0.02f, 0.05f, 1}, {0.07f, 0.035f, 0.03f, 1}}, light);
    // The volcano: a dark truncated cone whose crater is the origin, on the ground.
    const float base = 0.15f * height;
    r.drawGround(-base, 3 * height, height / 8, {0.12f, 0.11f, 0.11f, 1});
    render::Material rock;
    rock.color = {0.3f, 0.24f, 0.21f, 1};
    rock.specular = 0.05f;
    r.drawMesh(cone(0.03f * height, 1.7f * base, base), rock);

    // Colour by remaining life: white-yellow when new, then orange, red, and out.
    const auto& ps = particles();
    std::vector<render::Color> colours(size_t(ps.size()));
    for (int i = 0; i < ps.size(); ++i) colours[size_t(i)] = lifeColour(float(ps.lifetime(i)));
    const auto x = toFloat(ps.positions());
    const render::Texture& spark = r.texture(c.assets.file("textures/spark.png"));
    r.drawSprites(x, colours, 0.047f * height, &spark, render::Blend::Additive);
    // The crater glows.
    const std::array<render::Vec3f, 1> mouth{render::Vec3f(0, 0.02f * height, 0)};
    const std::array<render::Color, 1> glow{render::Color(1, 0.55f, 0.18f, 0.9f)};
    r.drawSprites(mouth, glow, 0.16f * height, nullptr, render::Blend::Additive);
    drawParticleOverlays(r, sim_, c.overlays, 0.1f * height);
  }

 protected:
  // The listing's loop body after the solver: decrease the lifetime, re-initialise the dead.
  void afterStep(double dt) override {
    auto& ps = sim_.particles();
    for (int i = 0; i < ps.size(); ++i) {
      ps.setLifetime(i, ps.lifetime(i) - fade_ * dt);
      if (ps.lifetime(i) < 0) initialize(i);
    }
  }

  void saveExtra(StateWriter& out) const override {
    for (std::uint64_t word : rng_.state()) out.u64(word);
    out.vector(bornAt_);
    std::vector<double> born;
    for (const auto& v : bornVelocity_) born.insert(born.end(), {v.x(), v.y(), v.z()});
    out.vector(born);
  }
  void restoreExtra(StateReader& in) override {
    sim::Random::State s;
    for (auto& word : s) word = in.u64();
    rng_.setState(s);
    const size_t n = size_t(particles().size());
    bornAt_ = in.doubles(n, "fireworks birth times");
    const auto born = in.doubles(3 * n, "fireworks birth velocities");
    bornVelocity_.resize(n);
    for (size_t i = 0; i < n; ++i)
      bornVelocity_[i] = {born[3 * i], born[3 * i + 1], born[3 * i + 2]};
  }

 private:
  // initialize(p): speed (rand%10 - 5, rand%40, rand%10 - 5) (integers, as the thesis draws
  // them), position at the origin, lifetime rand()/RAND_MAX in [0, 1].
  void initialize(int i) {
    auto& ps = sim_.particles();
    const int half = spreadXZ_ / 2;  // integer, as in rand() % 10 - 5
    const auto vx = rng_.uniformInt(0, spreadXZ_ - 1) - half, vy = rng_.uniformInt(0, rise_ - 1),
               vz = rng_.uniformInt(0, spreadXZ_ - 1) - half;
    ps.setPosition(i, Eigen::Vector3d::Zero());
    ps.setVelocity(i, {double(vx), double(vy), double(vz)});
    ps.setLifetime(i, rng_.uniform());
    bornAt_.resize(size_t(ps.size()));
    bornVelocity_.resize(size_t(ps.size()));
    bornAt_[size_t(i)] = time();
    bornVelocity_[size_t(i)] = ps.velocity(i);
  }

  static render::Color lifeColour(float life) {
    const std::array<render::Color, 4> stops{
        render::Color(0.7f, 0.08f, 0.02f, 0.0f),  // dead: faded out
        render::Color(0.95f, 0.2f, 0.05f, 0.8f),  // red
        render::Color(1.0f, 0.55f, 0.12f, 1.0f),  // orange
        render::Color(1.0f, 0.95f, 0.7f, 1.0f)};  // white-yellow
    const float s = std::clamp(life, 0.0f, 1.0f) * 3;
    const int k = std::min(int(s), 2);
    return stops[size_t(k)] + (stops[size_t(k + 1)] - stops[size_t(k)]) * (s - float(k));
  }

  double fade_, g_;
  int spreadXZ_, rise_;
  sim::Random rng_;
  std::vector<double> bornAt_;  // each spark's last birth: time and velocity
  std::vector<Eigen::Vector3d> bornVelocity_;
};

}  // namespace

DemoInfo fireworksDemo() {
  DemoInfo d;
  d.name = "fireworks";
  d.title = "Fireworks (volcano)";
  d.description = "A fountain of 500 sparks with lifetimes: each starts again when it dies";
  d.section = "5.2.4";
  d.defaultSeconds = 10;
  d.stillTimes = {0.5, 4, 9};
  d.defaultOverlays = "";
  d.params = {
      integer("particles", 500, 1, 20000, "number of particles"),
      integer("spread", 10, 1, 100, "horizontal speeds: rand % spread - spread/2 (thesis 10)"),
      integer("rise", 40, 1, 400, "vertical speed: rand % rise (thesis 40)"),
      real("g", 9, 0, 100, "gravity (downwards)"),
      real("fade", 0.3, 0.01, 10,
           "lifetime lost per simulated second (thesis: 0.01 per frame; 0.3 = at 30 fps)"),
      integer("seed", 1, 0, 2147483647, "random seed (the same seed gives the same fountain)"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "fireworks heun x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::Heun),
      stepParam(1.0 / 30),
  };
  d.accuracy.what = "max distance of a spark from its exact parabola / the fountain's height";
  d.accuracy.needsReference = false;
  d.accuracy.atFrame = [](const Demo& run, const Eigen::Matrix3Xd*) {
    return static_cast<const FireworksDemo&>(run).ballisticError();
  };
  d.create = [](const Params& p, const Assets&) { return std::make_unique<FireworksDemo>(p); };
  return d;
}

}  // namespace opensim::demos
