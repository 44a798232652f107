// A particle against a triangle and a plane (thesis 5.1.4). A particle falls under its
// weight onto a tilted triangle, bounces down it with restitution 0.4, leaves it over its
// lower edge and bounces on the plane y = 0 with restitution 0.8 (SPEC 2.5, with the
// corrected damped velocity of SPEC 5 item 4).
#include <cmath>

#include "demos/checkpoint.h"
#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/forces.h"

namespace opensim::demos {
namespace {

constexpr int kTrailFrames = 45;  // 1.5 s behind the particle

// A flat disc just above the plane: the particle's shadow, a cue to its height.
render::MeshData disc(const render::Vec3f& centre, float radius) {
  render::MeshData m;
  m.positions.push_back(centre);
  const int sides = 24;
  for (int k = 0; k < sides; ++k) {
    const float a = 2 * 3.14159265f * float(k) / float(sides);
    m.positions.push_back(centre + radius * render::Vec3f(std::cos(a), 0, std::sin(a)));
    m.indices.insert(m.indices.end(),
                     {0u, std::uint32_t(k + 1), std::uint32_t((k + 1) % sides + 1)});
  }
  m.normals.assign(m.positions.size(), render::Vec3f::UnitY());
  return m;
}

class CollisionDemo : public ParticleDemo {
 public:
  CollisionDemo(const Params& p)
      : ParticleDemo(p),
        triangle_({0, 60, -10}, {20, 55, 40}, {-20, 55, 40}) {  // tgl.set(p0, p1, p2)
    // p.getPosition().set(0, 130, 0): one particle, at rest.
    sim_.particles().add({0, p.real("height"), 0});
    startHeight_ = p.real("height");
    // calculateForce: Force::constant(*p, gravity), gravity (0, -9, 0).
    sim_.forces().add<sim::Weight>(Eigen::Vector3d(0, -p.real("g"), 0));
    // After each step: the triangle (damped 0.4, inside-tolerance 0.01), then the plane
    // y = 0 (plane.set(n, p4), damped 0.8), both against the segment old -> new position.
    const auto test = p.text("inside") == "area" ? sim::TriangleCollider::InsideTest::ThesisArea
                                                 : sim::TriangleCollider::InsideTest::EdgeFunctions;
    sim_.colliders().add<sim::TriangleCollider>(triangle_, p.real("triangleAlpha"),
                                                p.real("tolerance"), test);
    sim_.colliders().add<sim::PlaneCollider>(sim::Plane::throughPoint({0, 1, 0}, {0, 0, 0}),
                                             p.real("planeAlpha"));
    record();
  }

  void step(double frameSeconds) override {
    ParticleDemo::step(frameSeconds);
    record();
  }

  double startHeight() const { return startHeight_; }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const render::Vec3f x = particles().position(0).cast<float>();
    // Frame the triangle and the fall, follow the particle as it travels along +z, sway.
    const render::Vec3f target(0, 0.55f * 50 + 0.45f * std::min(x.y(), 70.0f),
                               0.5f * 20 + 0.5f * std::max(x.z(), 0.0f));
    const float azimuth = 60 + 20 * std::sin(0.12f * float(time()));
    r.beginFrame(render::Camera::orbit(target, 165, azimuth, 20));
    r.drawGround(0, 220, 10);
    // The plane's axes in red, as the thesis's figure 6.4 draws the plane y = 0.
    r.drawLines(
        std::vector<render::Vec3f>{
            {-200, 0.05f, 0}, {200, 0.05f, 0}, {0, 0.05f, -200}, {0, 0.05f, 200}},
        {0.9f, 0.15f, 0.1f, 0.9f}, 2);
    render::Material shadow;
    shadow.color = {0, 0, 0, 0.45f};
    shadow.lit = false;
    r.drawMesh(disc({x.x(), 0.08f, x.z()}, 2.2f), shadow);

    r.drawSpheres({&x, 1}, 1.3f, {1.0f, 0.72f, 0.2f, 1});
    trail_.draw(r, 5, {1.0f, 0.8f, 0.4f, 0.8f}, 3);
    drawParticleOverlays(r, sim_, c.overlays, 14);

    // The triangle last: translucent, so the particle shows through it.
    render::MeshData tri;
    tri.positions = {triangle_.p1().cast<float>(), triangle_.p2().cast<float>(),
                     triangle_.p3().cast<float>()};
    tri.normals.assign(3, triangle_.plane().n.cast<float>());
    tri.indices = {0, 1, 2};
    render::Material glass;
    glass.color = {0.35f, 0.7f, 1.0f, 0.5f};
    glass.specular = 0.5f;
    r.drawMesh(tri, glass);
    // Thin posts under the corners show how high the triangle floats.
    std::vector<render::Vec3f> posts;
    for (const auto& corner : tri.positions)
      posts.insert(posts.end(), {corner, {corner.x(), 0, corner.z()}});
    r.drawLines(posts, {0.6f, 0.65f, 0.7f, 0.5f}, 1.5f);
    r.drawLines(std::vector<render::Vec3f>{tri.positions[0], tri.positions[1], tri.positions[1],
                                           tri.positions[2], tri.positions[2], tri.positions[0]},
                {0.75f, 0.9f, 1.0f, 0.9f}, 2);
  }

 private:
  void saveExtra(StateWriter& out) const override { out.trail(trail_); }
  void restoreExtra(StateReader& in) override {
    trail_ = Trail(kTrailFrames);
    in.trail(trail_);
  }
  void record() { trail_.record(particles().position(0).cast<float>()); }

  double startHeight_ = 0;
  sim::Triangle triangle_;
  Trail trail_{kTrailFrames};
};

}  // namespace

DemoInfo collisionDemo() {
  DemoInfo d;
  d.name = "collision";
  d.title = "Particle against a triangle and a plane";
  d.description =
      "A falling particle bounces off a tilted triangle (0.4), then on the ground (0.8)";
  d.section = "5.1.4";
  d.defaultSeconds = 24;
  d.stillTimes = {2, 6, 16};
  d.defaultOverlays = "";
  d.params = {
      real("height", 130, 61, 1000, "start height of the particle, above the triangle"),
      real("g", 9, 0.1, 100, "gravity (downwards; the thesis uses 9)"),
      real("triangleAlpha", 0.4, 0, 1, "restitution of the triangle (1 elastic, 0 stops)"),
      real("planeAlpha", 0.8, 0, 1, "restitution of the plane y = 0"),
      real("tolerance", 0.01, 0, 10,
           "inside-triangle tolerance: a distance for 'edges', an area for 'area'"),
      choice("inside", {"edges", "area"},
             "inside-triangle test: robust edge functions, or the thesis's sum of areas"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "collision heun x3" (`opensim bench demos`; impacts at the moment of contact).
      integratorParam(sim::Integrator::Heun),
      stepParam(1.0 / 90),
  };
  // Error: distance from a far finer run (the bounces' timing and height), over the height
  // the particle falls from. Each contact is resolved to a sub-step, so every method's error
  // is first order in the step (the report shows the RK2s and RK4 equal at equal steps).
  d.accuracy = deviationFromReference("the start height", [](const Demo& run) {
    return static_cast<const CollisionDemo&>(run).startHeight();
  });
  d.create = [](const Params& p, const Assets&) { return std::make_unique<CollisionDemo>(p); };
  return d;
}

}  // namespace opensim::demos
