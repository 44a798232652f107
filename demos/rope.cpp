// Elastic rope (thesis 5.1.3). Twenty particles joined by nineteen damped springs start on a
// horizontal line; the first is pinned and the rope falls under its own weight, swinging and
// stretching. The springs' damping acts only along them, so the swing lasts: `--set drag=...`
// adds air drag (not in the thesis) to let it settle hanging straight down.
#include <cmath>

#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/forces.h"

namespace opensim::demos {
namespace {

// Catmull-Rom points through the particles (`perSegment` per spring), so the tube bends
// smoothly at the particles instead of kinking.
std::vector<render::Vec3f> smoothPath(const std::vector<render::Vec3f>& p, int perSegment) {
  std::vector<render::Vec3f> out;
  const int n = int(p.size());
  for (int i = 0; i + 1 < n; ++i) {
    const render::Vec3f &p0 = p[size_t(std::max(i - 1, 0))], &p1 = p[size_t(i)],
                        &p2 = p[size_t(i + 1)], &p3 = p[size_t(std::min(i + 2, n - 1))];
    for (int s = 0; s < perSegment; ++s) {
      const float t = float(s) / float(perSegment), t2 = t * t, t3 = t2 * t;
      out.push_back(0.5f *
                    (2.0f * p1 + (p2 - p0) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t2 +
                     (3.0f * p1 - p0 - 3.0f * p2 + p3) * t3));
    }
  }
  out.push_back(p.back());
  return out;
}

// A tube of `radius` along `path`; its rings are kept from twisting by carrying the
// previous ring's normal along (parallel transport).
render::MeshData tube(const std::vector<render::Vec3f>& path, float radius, int sides) {
  render::MeshData m;
  render::Vec3f normal = render::Vec3f::UnitX();
  for (size_t k = 0; k < path.size(); ++k) {
    const render::Vec3f along =
        (path[std::min(k + 1, path.size() - 1)] - path[k > 0 ? k - 1 : 0]).normalized();
    normal = (normal - normal.dot(along) * along);
    if (normal.norm() < 1e-4f) normal = along.unitOrthogonal();
    normal.normalize();
    const render::Vec3f binormal = along.cross(normal);
    for (int s = 0; s < sides; ++s) {
      const float a = 2 * 3.14159265f * float(s) / float(sides);
      const render::Vec3f n = std::cos(a) * normal + std::sin(a) * binormal;
      m.positions.push_back(path[k] + radius * n);
      m.normals.push_back(n);
    }
  }
  const auto ring = std::uint32_t(sides);
  for (std::uint32_t k = 0; k + 1 < path.size(); ++k) {
    for (std::uint32_t s = 0; s < ring; ++s) {
      const std::uint32_t a = k * ring + s, b = k * ring + (s + 1) % ring;
      m.indices.insert(m.indices.end(), {a, a + ring, b, b, a + ring, b + ring});
    }
  }
  return m;
}

class RopeDemo : public ParticleDemo {
 public:
  RopeDemo(const Params& p) : ParticleDemo(p), spacing_(p.real("spacing")) {
    auto& ps = sim_.particles();
    const int n = p.integer("particles");
    // ss.setNumParticles(20); particle i at (0, 100, i*10).
    for (int i = 0; i < n; ++i) ps.add({0, 100, spacing_ * i}, {0, 0, 0}, p.real("mass"));
    // ss.setNumSprings(19); spring i joins particles i and i+1, setConstants(10, 20, 2):
    // rest length 10, ks 20, kd 2.
    sim::SpringList springs;
    for (int i = 0; i + 1 < n; ++i)
      springs.add(i, i + 1, p.real("rest"), p.real("ks"), p.real("kd"));
    ps.block(0);  // the first particle is pinned
    // calculateForce: ((SpringSystem*)ps)->calculateForce(); Force::constant(*ps, gravity).
    springs_ = &sim_.forces().add<sim::SpringForce>(springs).springs;
    sim_.forces().add<sim::Weight>(Eigen::Vector3d(0, -p.real("g"), 0));
    if (p.real("drag") > 0) sim_.forces().add<sim::Viscosity>(p.real("drag"));
    // Where the rope ends up (see the docs): spring k carries the n-1-k particles below it.
    hangingLength_ =
        (n - 1) * p.real("rest") + p.real("mass") * p.real("g") / p.real("ks") * (n - 1) * n / 2.0;
  }

  // The rope's longest extent: laid out at the start, or hanging at the end.
  double reach() const { return std::max(hangingLength_, (particles().size() - 1) * spacing_); }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const auto& ps = particles();
    const render::Vec3f top = ps.position(0).cast<float>();
    const float reach = float(this->reach());
    // Side view of the swing (the yz plane), turning slowly with simulated time.
    const float azimuth = 55 + 12 * std::sin(0.15f * float(time()));
    const render::Vec3f target = top + render::Vec3f(0, -0.42f * reach, 0);
    render::Light light;
    light.direction = render::Vec3f(-0.6f, -0.9f, -0.35f).normalized();
    r.beginFrame(render::Camera::orbit(target, 1.55f * reach, azimuth, 10), {}, light);
    r.drawGround(top.y() - 1.15f * reach, 2.2f * reach, reach / 8);

    const auto x = toFloat(ps.positions());
    render::Material ropeLook;
    ropeLook.color = {0.78f, 0.62f, 0.4f, 1};
    ropeLook.specular = 0.1f;
    const float thickness = 0.012f * reach;
    r.drawMesh(tube(smoothPath(x, 4), thickness, 12), ropeLook);
    r.drawSpheres({x.data() + 1, x.size() - 1}, 1.35f * thickness, {0.45f, 0.3f, 0.18f, 1});
    // The support: a beam across the swing plane that the pinned particle hangs from.
    render::Material steel;
    steel.color = {0.55f, 0.6f, 0.68f, 1};
    steel.specular = 0.6f;
    const render::Vec3f beam(0.12f * reach, 0, 0), up(0, 2.2f * thickness, 0);
    r.drawMesh(tube({top + up - beam, top + up + beam}, 1.6f * thickness, 16), steel);
    r.drawSpheres({x.data(), 1}, 2.0f * thickness, {0.55f, 0.6f, 0.68f, 1});
    if (c.overlays.springs) drawSprings(r, ps, *springs_, 2.0f);
    drawParticleOverlays(r, sim_, c.overlays, 0.12f * reach);
  }

 private:
  double spacing_;
  const sim::SpringList* springs_ = nullptr;
  double hangingLength_ = 0;
};

}  // namespace

DemoInfo ropeDemo() {
  DemoInfo d;
  d.name = "rope";
  d.title = "Elastic rope";
  d.description = "20 particles, 19 damped springs, one end pinned: the rope falls and swings";
  d.section = "5.1.3";
  d.defaultSeconds = 12;
  d.stillTimes = {0, 2.5, 7};
  d.defaultOverlays = "velocities";
  d.params = {
      integer("particles", 20, 2, 200, "number of particles (springs = particles - 1)"),
      real("spacing", 10, 0.1, 100, "start distance between neighbours (the rope is horizontal)"),
      real("rest", 10, 0, 100, "rest length of each spring (setConstants' first value)"),
      real("ks", 20, 0.01, 1e4, "spring stiffness"),
      real("kd", 2, 0, 10, "spring damping (along the spring only)"),
      real("mass", 1, 0.2, 1e3, "mass of every particle"),
      real("g", 9, 0, 100, "gravity (downwards; the thesis uses 9)"),
      real("drag", 0, 0, 100, "air drag k in f = -k v (0 in the thesis)"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "rope velocity-verlet x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::VelocityVerlet),
      stepParam(1.0 / 30),
  };
  d.accuracy = deviationFromReference("the rope's length", [](const Demo& run) {
    return static_cast<const RopeDemo&>(run).reach();
  });
  d.create = [](const Params& p, const Assets&) { return std::make_unique<RopeDemo>(p); };
  return d;
}

}  // namespace opensim::demos
