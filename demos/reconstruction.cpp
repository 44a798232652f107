// 3D reconstruction of a sphere (thesis 5.3). A force field stored in a voxel grid converges
// on the surface of a sphere of radius r; a cube of particles joined by springs, put at the
// centre, swells into that sphere. In real use the field would come from images (edges, a
// gradient vector flow); here it is made from f = (C - Cijk)/|C - Cijk| (|C - Cijk| - r) k.
// Viscosity keeps the particles from oscillating about the surface.
#include <cmath>
#include <cstdio>

#include "demos/drawing.h"
#include "demos/error_measures.h"
#include "demos/field_drawing.h"
#include "demos/particle_demo.h"
#include "io/mesh_io.h"
#include "sim/forces.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

class ReconstructionDemo : public ParticleDemo {
 public:
  ReconstructionDemo(const Params& p, const Assets& assets)
      : ParticleDemo(p), timelapse_(p.real("timelapse")), radius_(p.real("radius")) {
    // Import::ASEFileToMesh("./Meshes/cube.ase", mesh): a cube of edge 100 ...
    mesh_ = io::loadMesh(assets.file("meshes/cube.ase"));
    // ... scaled by 0.4 (matrix.set(0.4, ...); mesh *= matrix): edge 40.
    mesh_ *= Eigen::Affine3d(Eigen::Scaling(p.real("scale")));
    // ss.createFromMesh(mesh, 0, 0.002, 0.001); mesh.assignToParticleSystem(ss). Mode 0 is
    // the thesis's SPRINGSYSTEM_USE_MESH_SIZE: rest length = the edge's length in the mesh.
    springs_ = addSpringMesh(mesh_, p.real("mass"), p.real("ks"), p.real("kd"));

    // voxel.setOrigen(-100,-100,-100); setSize(100,100,100); setVoxelSize(2,2,2); every
    // cell (i, j, k) holds (C - Cijk).normalize() * ((C - Cijk).modul() - r) * 0.02, with C
    // the grid's centre and r a quarter of its side (50).
    sim::VectorField grid({-100, -100, -100}, {2, 2, 2}, {100, 100, 100});
    centre_ = grid.centre();
    const Eigen::Vector3d centre = centre_;
    field_ = &sim_.forces()
                  .add<sim::VoxelFieldForce>(sim::sphereSurfaceField(
                      std::move(grid), centre, p.real("radius"), p.real("gain")))
                  .field;
    // Force::viscosity(*ps, 0.2): no oscillation about the sphere's surface.
    sim_.forces().add<sim::Viscosity>(p.real("viscosity"));
  }

  // The swelling takes about a minute of simulated time (its rate is viscosity / 2m, see
  // docs/demos/reconstruction.md), so each video second shows `timelapse` of them.
  void step(double frameSeconds) override { ParticleDemo::step(frameSeconds * timelapse_); }

  std::string solverLabel() const override {
    char buf[64];
    std::snprintf(buf, sizeof buf, ", time-lapse x%g", timelapse_);
    return ParticleDemo::solverLabel() + buf;
  }

  // The mean distance of the vertices x from the centre: the swelling's progress.
  double meanRadius(const Eigen::Matrix3Xd& x) const {
    return (x.colwise() - centre_).colwise().norm().mean();
  }
  double radius() const { return radius_; }

  void draw(DrawContext& c) const override {
    auto& r = c.renderer;
    const float azimuth = 35.0f + 4.0f * float(time());  // about one turn per minute simulated
    r.beginFrame(render::Camera::orbit({0, 0, 0}, 235, azimuth, 22),
                 render::Background{{0.20f, 0.22f, 0.28f, 1}, {0.05f, 0.05f, 0.07f, 1}},
                 render::Light{{-0.5f, -0.9f, -0.4f}, {1, 1, 1}, 0.3f});
    sim::Mesh shape = mesh_;
    sim::updateMeshFromParticles(shape, particles());
    render::Material skin;
    skin.texture = &r.texture(c.assets.file("textures/checker.png"));
    skin.color = {0.95f, 0.85f, 0.7f, 1};
    skin.specular = 0.35f;
    r.drawMesh(toMeshData(shape), skin);
    if (c.overlays.field) {
      drawFieldBox(r, *field_);
      // The equatorial layer, within the sphere the grid inscribes: inside the sphere the
      // vectors point out, outside they point in.
      drawFieldArrows(r, *field_, {4, 1, 98}, 6.0f);
    }

    if (c.overlays.springs) drawSprings(r, particles(), springs_, 1.0f);
    drawParticleOverlays(r, sim_, c.overlays, 10.0f);
  }

 private:
  double timelapse_, radius_;
  Eigen::Vector3d centre_;
  sim::Mesh mesh_;
  sim::SpringList springs_;
  const sim::VectorField* field_ = nullptr;
};

}  // namespace

DemoInfo reconstructionDemo() {
  DemoInfo d;
  d.name = "reconstruction";
  d.title = "3D reconstruction of a sphere";
  d.description = "A spring cube in a voxel field converging on a sphere swells into the sphere";
  d.section = "5.3";
  d.defaultSeconds = 10;
  d.stillTimes = {0, 2, 9.9};
  d.defaultOverlays = "";
  d.params = {
      real("radius", 50, 1, 95, "radius r of the sphere the field converges on"),
      real("gain", 0.02, 1e-5, 10, "field amplitude k: force per unit distance from the sphere"),
      real("ks", 0.002, 0, 100, "spring stiffness of every mesh edge"),
      real("kd", 0.001, 0, 1, "spring damping"),
      real("viscosity", 0.2, 0, 100, "viscosity k (force -k v)"),
      real("mass", 1, 0.02, 1000, "mass of every particle"),
      real("scale", 0.4, 0.05, 1.1, "scale of the 100-unit cube mesh (0.4: edge 40)"),
      real("timelapse", 6, 0.1, 100, "simulated seconds shown per video second"),
      // The cheapest solver that meets d.accuracy below: docs/accuracy/demos.md, row
      // "reconstruction velocity-verlet x1" (`opensim bench demos`).
      integratorParam(sim::Integrator::VelocityVerlet),
      stepParam(0.2),
  };
  // Error: the swelling itself, the mesh's mean radius against a far finer run's at every
  // frame, over r. (Where it ends, within 1% of r, is set by the field's 2-unit cells whatever
  // the solver: tests/demos/reconstruction_test.cpp.)
  d.accuracy.what = "|mean radius - the reference's| / r";
  // A frame is 0.2 s here; the motion's rate is sqrt(gain) = 0.14/s, so RK4 at 32 steps a
  // frame (h = 6e-3) is already 32x finer than any step the sweep picks, at an eighth of the
  // cost of 256 (17 s).
  d.accuracy.referenceSubsteps = 32;
  d.accuracy.atFrame = [](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const auto& shape = static_cast<const ReconstructionDemo&>(run);
    return std::abs(shape.meanRadius(run.particles().positions()) - shape.meanRadius(*reference)) /
           shape.radius();
  };
  d.create = [](const Params& p, const Assets& a) {
    return std::make_unique<ReconstructionDemo>(p, a);
  };
  return d;
}

}  // namespace opensim::demos
