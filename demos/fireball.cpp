// Fireball (thesis 5.2.2). Particles at the vertices of a geosphere, inside a voxel grid
// whose every cell pushes towards the centre with the same magnitude: the particles keep
// falling through the centre and back, grouped in a ball. They do not interact; the look
// of fire comes only from drawing each one as an additively blended textured square.
#include <algorithm>
#include <cmath>
#include <memory>

#include "demos/drawing.h"
#include "demos/field_drawing.h"
#include "demos/particle_demo.h"
#include "io/mesh_io.h"
#include "sim/forces.h"
#include "sim/random.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

class FireballDemo : public ParticleDemo {
 public:
  FireballDemo(const Params& p, const Assets& assets)
      : ParticleDemo(p), size_(float(p.real("size"))), textured_(p.text("texture") == "on") {
    // Import::ASEFileToMesh("./Meshes/geoesfera.ase", mesh); ps.createFromMesh(mesh)
    const sim::Mesh mesh = io::loadMesh(assets.file("meshes/geosphere.ase"));
    auto& ps = sim_.particles();
    sim::addParticlesFromMesh(ps, mesh, p.real("mass"));
    // The listing starts them at rest: they would all fall through the centre at once and
    // the ball would only breathe. A random velocity each (uniform in a ball of radius
    // `speed`, seeded) puts them out of step, so the ball churns about its centre.
    sim::Random rng(std::uint64_t(p.integer("seed")));
    const double speed = p.real("speed");
    for (int i = 0; i < ps.size(); ++i) ps.setVelocity(i, speed * rng.inSphere());

    // voxel.setSize(10,10,10); setVoxelSize(20,20,20); setOrigen(-100,-100,-100);
    // voxel.createCentricVectors(10)
    sim::VectorField grid({-100, -100, -100}, {20, 20, 20}, {10, 10, 10});
    field_ =
        &sim_.forces()
             .add<sim::VoxelFieldForce>(sim::centrePointingField(std::move(grid), p.real("force")))
             .field;
  }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    r.beginFrame(render::Camera::orbit({0, 0, 0}, 320, 20.0f + 12.0f * float(time()), 14),
                 render::Background{{0.03f, 0.02f, 0.04f, 1}, {0, 0, 0, 1}});
    if (c.overlays.field) {
      drawFieldBox(r, *field_);
      drawFieldArrows(r, *field_, {1, -1, 0}, 9.0f);
    }
    drawParticleOverlays(r, sim_, c.overlays, 20.0f);

    // particleRender(): glBlendFunc(GL_SRC_ALPHA, GL_ONE), depth mask off, colour
    // (1, 0.8, 1, 1), a Size = 30 square with the fire texture, or plain without it.
    const auto centres = toFloat(particles().positions());
    const render::Color colour{1.0f, 0.8f, 1.0f, 1.0f};
    r.drawSprites(centres, {&colour, 1}, size_, &spriteTexture(c), render::Blend::Additive);
  }

 private:
  const render::Texture& spriteTexture(DrawContext& c) const {
    if (textured_) return c.renderer.texture(c.assets.file("textures/fire_sprite.png"));
    if (!plainSquare_) {  // an opaque white square: the untextured quads of the thesis
      image::Image white(4, 4);
      std::fill(white.rgba.begin(), white.rgba.end(), std::uint8_t(255));
      plainSquare_ = std::make_unique<render::Texture>(white);
    }
    return *plainSquare_;
  }

  const sim::VectorField* field_ = nullptr;
  float size_;
  bool textured_;
  mutable std::unique_ptr<render::Texture> plainSquare_;  // made on first draw (needs GL)
};

}  // namespace

DemoInfo fireballDemo() {
  DemoInfo d;
  d.name = "fireball";
  d.title = "Fireball";
  d.description = "Geosphere particles in a centre-pointing voxel field, drawn as fire sprites";
  d.section = "5.2.2";
  d.defaultSeconds = 10;
  d.stillTimes = {0, 2.5, 7};
  d.defaultOverlays = "";
  d.params = {
      real("force", 10, 0.01, 1000, "magnitude of every cell's force towards the centre"),
      real("mass", 1, 0.001, 1000, "mass of every particle"),
      real("speed", 16, 0, 100, "largest initial speed (uniform in a ball, seeded)"),
      integer("seed", 1, 0, 1000000000, "seed of the initial velocities"),
      real("size", 30, 1, 200, "side of each particle's square (world units)"),
      choice("texture", {"on", "off"}, "fire texture on the squares (off: plain squares)"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "fireball symplectic-euler x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::SymplecticEuler),
      stepParam(1.0 / 30),
  };
  // Error: the ball's size, the RMS distance of its particles from the centre, against a far
  // finer run. Each particle's own path is chaotic (the field jumps at every cell face), and
  // it is drawn as a 30-unit sprite, so what shows is the size of the whole cloud.
  d.accuracy.what = "|RMS radius - the reference's| / the reference's";
  d.accuracy.tolerance = 1e-2;
  d.accuracy.atFrame = [](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const double mine = std::sqrt(run.particles().positions().colwise().squaredNorm().mean());
    const double theirs = std::sqrt(reference->colwise().squaredNorm().mean());
    return std::abs(mine - theirs) / theirs;
  };
  d.create = [](const Params& p, const Assets& a) { return std::make_unique<FireballDemo>(p, a); };
  return d;
}

}  // namespace opensim::demos
