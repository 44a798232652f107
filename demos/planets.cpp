// Gravity between planets (thesis 5.1.2). A sun of mass 100 at rest and a planet of mass 1
// at distance 10 with a speed perpendicular to the line joining them; only their mutual
// gravitation acts. Depending on the speed the planet orbits on an ellipse, falls onto the
// sun or escapes (the thesis's figure 5.1.2): `--set speed=...`.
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

constexpr float kPi = 3.14159265f;
constexpr int kTrailFrames = 300;  // 10 s of the planet's past positions

// A latitude-longitude sphere whose seam column is doubled, so an equirectangular texture
// wraps without a smeared strip (u = longitude / 2 pi, v = 1 at the north pole).
render::MeshData uvSphere(float radius, int slices, int stacks) {
  render::MeshData m;
  for (int j = 0; j <= stacks; ++j) {
    const float lat = kPi * (0.5f - float(j) / float(stacks));
    for (int i = 0; i <= slices; ++i) {
      const float lon = 2 * kPi * float(i) / float(slices);
      const render::Vec3f n(std::cos(lat) * std::cos(lon), std::sin(lat),
                            -std::cos(lat) * std::sin(lon));
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(i) / float(slices), 1 - float(j) / float(stacks));
    }
  }
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = std::uint32_t(j * (slices + 1) + i),
                          b = a + std::uint32_t(slices) + 1;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

// The sphere turned by `angle` about y and moved to `centre` (bodies spin as they orbit).
render::MeshData placed(const render::MeshData& sphere, float angle, const render::Vec3f& centre) {
  render::MeshData m = sphere;
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(angle, render::Vec3f::UnitY()).toRotationMatrix();
  for (size_t k = 0; k < m.positions.size(); ++k) {
    m.positions[k] = turn * sphere.positions[k] + centre;
    m.normals[k] = turn * sphere.normals[k];
  }
  return m;
}

class PlanetsDemo : public ParticleDemo {
 public:
  PlanetsDemo(const Params& p)
      : ParticleDemo(p),
        impactDistance_(p.real("impact")),
        sunSphere_(uvSphere(float(p.real("impact")), 48, 24)),
        planetSphere_(uvSphere(0.55f, 32, 16)) {
    auto& ps = sim_.particles();
    // ps.setNumOfParticles(2); particle 0: mass 100 at the origin, at rest.
    ps.add({0, 0, 0}, {0, 0, 0}, p.real("m1"));
    // Particle 1: mass 1 at (10, 0, 0), speed (0, 0, -2.5): perpendicular to the line
    // joining the two.
    ps.add({p.real("distance"), 0, 0}, {0, 0, -p.real("speed")}, p.real("m2"));
    // calculateGravitationalForce: Force::gravitacional(*ps, 1). (The listing then passes
    // calculateElectricForce to the solver by mistake, SPEC 5 item 5.)
    sim_.forces().add<sim::PairwiseGravitation>(p.real("G"));
    describeOrbit(p.real("G"));
    initialEnergy_ = sim_.kineticEnergy() + sim_.potentialEnergy();
    startDistance_ = p.real("distance");
    sim::Random rng(7);  // the star field is decoration: a fixed seed
    for (auto& s : stars_) s = 600.0f * rng.onSphere().cast<float>();
    record();
  }

  void step(double frameSeconds) override {
    ParticleDemo::step(frameSeconds);
    record();
  }

  double startDistance() const { return startDistance_; }

  // |E - E0| / |E0| until the planet falls in (the merge then takes the energy away).
  double energyDrift() const {
    if (merged_) return 0;
    const double e = sim_.kineticEnergy() + sim_.potentialEnergy();
    return std::abs(e - initialEnergy_) / std::max(std::abs(initialEnergy_), 1e-300);
  }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const auto& ps = particles();
    const render::Vec3f sun = ps.position(0).cast<float>(), planet = ps.position(1).cast<float>();
    const float t = float(time());
    render::Light light;  // the sun lights the planet
    light.direction = (planet - sun).normalized();
    light.ambient = 0.2f;
    r.beginFrame(camera(), render::Background{{0.02f, 0.02f, 0.05f, 1}, {0, 0, 0.01f, 1}}, light);
    r.drawPoints({stars_.data(), 600}, 1.5f, {0.7f, 0.75f, 0.9f, 0.6f});
    r.drawPoints({stars_.data() + 600, 300}, 2.5f, {0.9f, 0.92f, 1.0f, 0.9f});

    if (bound_ && ecc_ < 0.999 && normal_.norm() > 0.5) drawPredictedOrbit(r);  // not radial
    trail_.draw(r, 10, {0.45f, 0.75f, 1.0f, 0.9f}, 2.5f);  // fading from the planet back
    render::Material sunLook;
    sunLook.texture = &r.texture(c.assets.file("textures/sun.png"));
    sunLook.lit = false;
    r.drawMesh(placed(sunSphere_, 0.15f * t, sun), sunLook);
    render::Material planetLook;
    planetLook.texture = &r.texture(c.assets.file("textures/planet.png"));
    planetLook.specular = 0.15f;
    if (!merged_) r.drawMesh(placed(planetSphere_, 0.8f * t, planet), planetLook);

    const std::array<render::Vec3f, 1> at{sun};
    const std::array<render::Color, 1> glow{render::Color(1.0f, 0.65f, 0.25f, 0.55f)};
    const float radius = float(impactDistance_);
    r.drawSprites(at, glow, 7 * radius, nullptr, render::Blend::Additive);
    if (merged_) {  // the impact: a flash that fades over two seconds
      const float fade = std::max(0.0f, 1 - float(time() - mergeTime_) / 2);
      const std::array<render::Color, 1> flash{render::Color(1, 0.9f, 0.7f, fade)};
      const std::array<render::Vec3f, 1> where{planet};
      if (fade > 0)
        r.drawSprites(where, flash, 12 * radius * (1.5f - fade), nullptr, render::Blend::Additive);
    }
    drawParticleOverlays(r, sim_, c.overlays, 3.5f);
  }

 protected:
  // A planet that reaches the sun's surface falls in: the two merge and stop.
  void afterStep(double) override {
    auto& ps = sim_.particles();
    if (merged_ || (ps.position(1) - ps.position(0)).norm() > impactDistance_) return;
    merged_ = true;
    mergeTime_ = time();
    ps.block(0);
    ps.block(1);
  }

  void saveExtra(StateWriter& out) const override {
    out.boolean(merged_);
    out.f64(mergeTime_);
    out.trail(trail_);
  }
  void restoreExtra(StateReader& in) override {
    merged_ = in.boolean();
    mergeTime_ = in.f64();
    trail_ = Trail(kTrailFrames);
    in.trail(trail_);
  }

 private:
  // The Kepler orbit of the relative motion r = x1 - x0 from the initial state: energy
  // e = v^2/2 - mu/r, semi-major axis a = -mu/(2e), eccentricity vector
  // ((v^2 - mu/r) r - (r.v) v) / mu; mu = G (m0 + m1). Used for the camera and the
  // predicted ellipse drawn under the trail.
  void describeOrbit(double G) {
    const auto& ps = particles();
    const double mu = G * (ps.mass(0) + ps.mass(1));
    const Eigen::Vector3d r = ps.position(1) - ps.position(0), v = ps.velocity(1) - ps.velocity(0);
    const double energy = v.squaredNorm() / 2 - mu / r.norm();
    bound_ = energy < 0;
    a_ = bound_ ? -mu / (2 * energy) : r.norm();
    const Eigen::Vector3d e = ((v.squaredNorm() - mu / r.norm()) * r - r.dot(v) * v) / mu;
    ecc_ = e.norm();
    axis_ = (ecc_ > 1e-9 ? e / ecc_ : r.normalized());
    normal_ = r.cross(v).normalized();
    share_ = ps.mass(0) / (ps.mass(0) + ps.mass(1));  // the planet's part of r about the COM
    comVelocity_ =
        (ps.mass(0) * ps.velocity(0) + ps.mass(1) * ps.velocity(1)) / (ps.mass(0) + ps.mass(1));
    com0_ = (ps.mass(0) * ps.position(0) + ps.mass(1) * ps.position(1)) / (ps.mass(0) + ps.mass(1));
  }

  Eigen::Vector3d centreOfMass() const { return com0_ + comVelocity_ * time(); }

  render::Camera camera() const {
    const float azimuth = 20 + 3 * float(time());  // a slow turn, from simulated time
    if (bound_ || merged_) {
      const Eigen::Vector3d centre = centreOfMass() - share_ * a_ * ecc_ * axis_;
      return render::Camera::orbit(centre.cast<float>(), float(2.5 * a_ * (1 + 0.3 * ecc_)),
                                   azimuth, 38);
    }
    const auto& ps = particles();  // escaping: keep both in view as they part
    const Eigen::Vector3d mid = 0.5 * (ps.position(0) + ps.position(1));
    const double gap = (ps.position(1) - ps.position(0)).norm();
    return render::Camera::orbit(mid.cast<float>(), float(std::max(30.0, 2.6 * gap)), azimuth, 38);
  }

  // The planet's ellipse about the centre of mass, r(th) = a (1 - e^2) / (1 + e cos th).
  void drawPredictedOrbit(render::Renderer& r) const {
    const Eigen::Vector3d side = normal_.cross(axis_), com = centreOfMass();
    std::vector<render::Vec3f> ends;
    const int n = 180;
    for (int k = 0; k < n; k += 2) {  // dashed: every other segment
      for (int end = 0; end < 2; ++end) {
        const double th = 2 * 3.141592653589793 * (k + end) / n;
        const double radius = a_ * (1 - ecc_ * ecc_) / (1 + ecc_ * std::cos(th));
        ends.push_back(
            (com + share_ * radius * (std::cos(th) * axis_ + std::sin(th) * side)).cast<float>());
      }
    }
    r.drawLines(ends, {0.55f, 0.6f, 0.7f, 0.35f}, 1.0f);
  }

  void record() { trail_.record(particles().position(1).cast<float>()); }

  double impactDistance_;
  double initialEnergy_ = 0, startDistance_ = 1;
  bool merged_ = false;
  double mergeTime_ = 0;
  bool bound_ = true;
  double a_ = 0, ecc_ = 0, share_ = 1;
  Eigen::Vector3d axis_, normal_, comVelocity_, com0_;
  render::MeshData sunSphere_, planetSphere_;
  std::array<render::Vec3f, 900> stars_;
  Trail trail_{kTrailFrames};
};

}  // namespace

DemoInfo planetsDemo() {
  DemoInfo d;
  d.name = "planets";
  d.title = "Gravity between planets";
  d.description = "A planet around a sun of 100 times its mass: ellipse, fall or escape (speed)";
  d.section = "5.1.2";
  d.defaultSeconds = 14;  // a little over one period (12.2 s at the default speed)
  d.stillTimes = {1, 6, 13};
  d.defaultOverlays = "velocities,forces";
  d.params = {
      real("G", 1, 1e-3, 1e3, "gravitational constant (the thesis uses 1, not SI)"),
      real("m1", 100, 1e-3, 1e6, "mass of the sun (particle 0, starts at rest)"),
      real("m2", 1, 1e-3, 1e6, "mass of the planet (particle 1)"),
      real("distance", 10, 1.5, 100, "start distance of the planet along x"),
      real("speed", 2.5, 0, 20,
           "start speed of the planet, along -z: below ~4.5 bound (ellipse), small: falls "
           "onto the sun, above ~4.5 escapes (for the default masses and distance)"),
      real("impact", 1, 0.05, 5, "radius of the sun: a planet that comes closer falls in"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "planets velocity-verlet x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::VelocityVerlet),
      stepParam(1.0 / 30),
  };
  // Error: the larger of the two-body energy drift (the orbit's size and period) and the
  // bodies' distance from a far finer run over the start distance (the phase along the orbit,
  // and a fall that comes early or late, which the energy alone would not show).
  d.accuracy.what =
      "max(energy drift |E - E0| / |E0|, max body distance from the reference / start distance)";
  d.accuracy.atFrame = [](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const auto& planets = static_cast<const PlanetsDemo&>(run);
    const double miss = (run.particles().positions() - *reference).colwise().norm().maxCoeff();
    return std::max(planets.energyDrift(), miss / planets.startDistance());
  };
  d.create = [](const Params& p, const Assets&) { return std::make_unique<PlanetsDemo>(p); };
  return d;
}

}  // namespace opensim::demos
