// Water surface (thesis 5.2.1). The water is a surface, not a volume: a 16x16 grid mesh
// whose every edge is a spring of rest length = edge length. The border is pinned, so the
// surface rests flat; pulling one particle out of the plane starts the waves. No gravity,
// no damping: the energy stays (kinetic + spring) as RK4 keeps it.
#include <cmath>
#include <string>

#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/particle_demo.h"
#include "sim/forces.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

constexpr int kSide = 16;  // the thesis's plane.ase is a 16x16 grid

class WaterDemo : public ParticleDemo {
 public:
  WaterDemo(const Params& p, const Assets& assets) : ParticleDemo(p) {
    // Import::ASEFileToMesh("./Meshes/plane.ase", mesh): vertex 16*row + col (io reads the
    // file's own vertex order, which is the thesis's numbering).
    mesh_ = loadGrid(assets, "meshes/water_grid.ase", kSide);
    // ss.createFromMesh(mesh, SPRINGSYSTEM_USE_MESH_SIZE, 10, 0); mesh.assignToParticleSystem(ss)
    springs_ = addSpringMesh(mesh_, p.real("mass"), p.real("ks"), p.real("kd"));
    auto& ps = sim_.particles();
    side_ = largestSide(ps.positions());

    // Block every particle of the border.
    for (int i = 0; i < kSide; ++i) {
      ps.block(i);               // first row
      ps.block(i * kSide);       // first column
      ps.block(i * kSide + 15);  // last column
      ps.block(i + 240);         // last row
    }
    // Pull a particle of the centre out of the plane: getPosition().setValueAt(SIM_Y, 30).
    const int pulled = p.integer("particle");
    if (ps.isBlocked(pulled)) {
      throw ParamError("water: particle=" + std::to_string(pulled) +
                       " is on the pinned border; choose an inner particle (row and column 1..14)");
    }
    Eigen::Vector3d x = ps.position(pulled);
    x.y() = p.real("pull");
    ps.setPosition(pulled, x);
  }

  // The grid's side, as loaded: what the camera frames.
  double side() const { return side_; }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    // A slow orbit at an angle, with the sun low behind the water and turning with the camera:
    // its reflection (specular highlights) shows every slope the waves make.
    const float azimuth = 25.0f + 9.0f * float(time());
    const float sun = (azimuth + 8.0f) * 3.14159265f / 180.0f, sunElevation = 0.36f;
    const render::Vec3f towardsCamera(std::sin(sun), 0, std::cos(sun));
    const render::Vec3f sunTravel =
        std::cos(sunElevation) * towardsCamera - render::Vec3f(0, std::sin(sunElevation), 0);
    r.beginFrame(render::Camera::orbit({0, -4, 0}, 200, azimuth, 22),
                 render::Background{{0.10f, 0.16f, 0.24f, 1}, {0.01f, 0.03f, 0.06f, 1}},
                 render::Light{sunTravel, {1, 0.96f, 0.88f}, 0.35f});

    // openGLOutput.render(mesh, ...): the mesh follows its particles.
    sim::Mesh surface = mesh_;
    sim::updateMeshFromParticles(surface, particles());
    const render::MeshData data = toMeshData(surface);
    render::Material water;
    water.texture = &r.texture(c.assets.file("textures/water.png"));
    water.specular = 0.5f;
    water.shininess = 180;
    r.drawMesh(data, water);
    drawPool(r, r.texture(c.assets.file("textures/checker.png")));

    if (c.overlays.springs) {
      // Lifted along the normals so the lines are not buried in the surface they lie on.
      std::vector<render::Vec3f> ends;
      for (const auto& s : springs_.springs()) {
        ends.push_back(data.positions[size_t(s.i)] + 0.6f * data.normals[size_t(s.i)]);
        ends.push_back(data.positions[size_t(s.j)] + 0.6f * data.normals[size_t(s.j)]);
      }
      r.drawLines(ends, render::palette::spring, 1.5f);
    }
    drawParticleOverlays(r, sim_, c.overlays, 25.0f);
  }

 private:
  // The pool: the pinned border as a rim, and walls down from it (a ground plane would cost
  // far more to shade than these few pixels).
  void drawPool(render::Renderer& r, const render::Texture& tiles) const {
    const auto& x = particles().positions();
    const int corners[5] = {0, 15, 255, 240, 0};
    std::vector<render::Vec3f> rim;
    render::MeshData walls;
    for (int side = 0; side < 4; ++side) {
      const render::Vec3f a = x.col(corners[side]).cast<float>();
      const render::Vec3f b = x.col(corners[side + 1]).cast<float>();
      rim.push_back(a + render::Vec3f(0, 0.8f, 0));
      rim.push_back(b + render::Vec3f(0, 0.8f, 0));
      const render::Vec3f down(0, -kPoolDepth, 0);
      const render::Vec3f outward = (a + b).normalized();  // the pool is centred on the origin
      const auto first = static_cast<std::uint32_t>(walls.positions.size());
      const render::Vec3f quad[4] = {a, b, b + down, a + down};
      const Eigen::Vector2f uv[4] = {{0, 0.25f}, {2, 0.25f}, {2, 0}, {0, 0}};  // 16 x 2 tiles
      for (int k = 0; k < 4; ++k) {
        walls.positions.push_back(quad[k]);
        walls.normals.push_back(outward);
        walls.uvs.push_back(uv[k]);
      }
      for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) walls.indices.push_back(first + k);
    }
    render::Material stone;
    stone.texture = &tiles;
    stone.color = {0.62f, 0.7f, 0.78f, 1};
    stone.specular = 0.1f;
    r.drawMesh(walls, stone);
    r.drawLines(rim, {0.75f, 0.8f, 0.85f, 1}, 3);
  }

  static constexpr float kPoolDepth = 150.0f / 8;  // square tiles
  sim::Mesh mesh_;
  double side_ = 1;
  sim::SpringList springs_;
};

}  // namespace

DemoInfo waterDemo() {
  DemoInfo d;
  d.name = "water";
  d.title = "Water surface";
  d.description = "A spring grid pinned at its border; one particle pulled up starts the waves";
  d.section = "5.2.1";
  d.defaultSeconds = 10;
  d.stillTimes = {0, 1.2, 6};
  d.defaultOverlays = "";
  d.params = {
      real("ks", 10, 0.01, 1000, "spring stiffness of every edge"),
      real("kd", 0, 0, 100, "spring damping (the thesis uses none)"),
      real("mass", 1, 0.001, 1000, "mass of every particle"),
      real("pull", 30, -100, 100, "height y the pulled particle starts at"),
      integer("particle", 135, 17, 238, "index of the pulled particle (16*row + col)"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "water dopri5 x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::Dopri5),
      stepParam(1.0 / 30),
  };
  d.accuracy = deviationFromReference(
      "the grid's side", [](const Demo& run) { return static_cast<const WaterDemo&>(run).side(); });
  d.create = [](const Params& p, const Assets& a) { return std::make_unique<WaterDemo>(p, a); };
  return d;
}

}  // namespace opensim::demos
