// Cloth (thesis 5.2.5). The water's grid again, with other constants: springs on every edge
// (rest length = edge length, ks 30, kd 2), the weight (0, -9, 0) and air viscosity 0.1,
// which brakes a light, wide cloth in every direction. Held by one edge (particles 1..14),
// it starts horizontal, falls and hangs. The constants were found by trial in the thesis:
// with unit masses the cloth stretches a lot under its own weight, and that is its look.
#include <cmath>

#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/forces.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

class ClothDemo : public ParticleDemo {
 public:
  ClothDemo(const Params& p, const Assets& assets) : ParticleDemo(p) {
    // Import::ASEFileToMesh("../Meshes/planoRopa.ase", mesh)
    mesh_ = loadGrid(assets, "meshes/cloth_grid.ase", 16);
    // ss.createFromMesh(mesh, SPRINGSYSTEM_USE_MESH_SIZE, 30, 2); mesh.assignToParticleSystem(ss)
    springs_ = addSpringMesh(mesh_, p.real("mass"), p.real("ks"), p.real("kd"));
    auto& ps = sim_.particles();
    side_ = largestSide(ps.positions());
    // Force::constant(*ps, gravity); Force::viscosity(*ps, 0.1)
    sim_.forces().add<sim::Weight>(Eigen::Vector3d(0, -p.real("g"), 0));
    sim_.forces().add<sim::Viscosity>(p.real("viscosity"));

    // Block one edge of the cloth: for (i = 1; i < 15; i++) block(i)
    for (int i = 1; i < 15; ++i) ps.block(i);
  }

  // The grid's side, as loaded: what the camera frames.
  double side() const { return side_; }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    // Seen from the front, from above while it lies flat and lower as it falls, swinging
    // slowly from side to side.
    const double t = time();
    const float azimuth = 38.0f + 22.0f * float(std::sin(0.35 * t));
    const float elevation = 10.0f + 22.0f * float(std::exp(-t / 3.0));
    r.beginFrame(render::Camera::orbit({0, -55, -25}, 235, azimuth, elevation),
                 render::Background{{0.30f, 0.34f, 0.42f, 1}, {0.07f, 0.08f, 0.10f, 1}},
                 render::Light{{-0.45f, -0.8f, -0.6f}, {1, 0.98f, 0.94f}, 0.32f});

    // openGLOutput.render(mesh, ...): the textured mesh follows the particles, both sides lit.
    sim::Mesh cloth = mesh_;
    sim::updateMeshFromParticles(cloth, particles());
    render::Material fabric;
    fabric.texture = &r.texture(c.assets.file("textures/cloth.png"));
    fabric.specular = 0.08f;
    fabric.shininess = 12;
    fabric.doubleSided = true;
    r.drawMesh(toMeshData(cloth), fabric);
    drawRail(r);

    if (c.overlays.springs) drawSprings(r, particles(), springs_, 1.2f);
    drawParticleOverlays(r, sim_, c.overlays, 12.0f);
  }

 private:
  // The rail the pinned edge hangs from, and its 14 clips.
  void drawRail(render::Renderer& r) const {
    const auto& x = particles().positions();
    const render::Vec3f lift(0, 0.6f, 0), a = x.col(1).cast<float>(), b = x.col(14).cast<float>();
    const render::Vec3f along = (b - a).normalized();
    r.drawLines(std::vector<render::Vec3f>{a - 12 * along + lift, b + 12 * along + lift},
                {0.55f, 0.42f, 0.30f, 1}, 7);
    std::vector<render::Vec3f> clips;
    for (int i = 1; i < 15; ++i) clips.push_back(x.col(i).cast<float>() + lift);
    r.drawSpheres(clips, 1.2f, {0.8f, 0.8f, 0.85f, 1});
  }

  sim::Mesh mesh_;
  double side_ = 1;
  sim::SpringList springs_;
};

}  // namespace

DemoInfo clothDemo() {
  DemoInfo d;
  d.name = "cloth";
  d.title = "Cloth";
  d.description = "A spring grid held by one edge falls under its weight, braked by the air";
  d.section = "5.2.5";
  d.defaultSeconds = 10;
  d.stillTimes = {0, 3.5, 9};
  d.defaultOverlays = "";
  d.params = {
      real("ks", 30, 0.1, 1e4, "spring stiffness of every edge"),
      real("kd", 2, 0, 10, "spring damping along each spring"),
      real("g", 9, 0, 100, "gravity: the weight is (0, -g, 0) times the mass"),
      real("viscosity", 0.1, 0, 100, "air viscosity k (force -k v)"),
      real("mass", 1, 0.2, 1000, "mass of every particle"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "cloth rk4 x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::RK4),
      stepParam(1.0 / 30),
  };
  d.accuracy = deviationFromReference("the cloth's side", [](const Demo& run) {
    return static_cast<const ClothDemo&>(run).side();
  });
  d.create = [](const Params& p, const Assets& a) { return std::make_unique<ClothDemo>(p, a); };
  return d;
}

}  // namespace opensim::demos
