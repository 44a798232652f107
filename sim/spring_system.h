// Spring systems built from meshes, and meshes that follow a particle system (thesis
// SpringSystem::createFromMesh and Mesh::assignToParticleSystem).
#pragma once

#include "sim/mesh.h"
#include "sim/particle_system.h"
#include "sim/spring.h"

namespace opensim::sim {

// How createFromMesh chooses rest lengths: each edge's length in the mesh (the thesis's
// SPRINGSYSTEM_USE_MESH_SIZE), or one given length for all.
class RestLength {
 public:
  static RestLength edgeLength() { return RestLength(-1.0); }
  // Throws std::invalid_argument for a negative or non-finite length.
  static RestLength fixed(double length);
  bool usesEdgeLength() const { return length_ < 0.0; }
  double length() const { return length_; }

 private:
  explicit RestLength(double length) : length_(length) {}
  double length_;
};

// One spring per UNIQUE edge of the mesh, between particles firstParticle + a and
// firstParticle + b. Throws std::invalid_argument for an invalid mesh or constants.
SpringList springsFromMesh(const Mesh& mesh, RestLength rest, double ks, double kd,
                           int firstParticle = 0);

// Mesh vertex i follows particle first + i.
struct MeshBinding {
  int first = 0;
  int count = 0;
};

// One particle per mesh vertex, at rest, of mass `mass`, appended in vertex order.
MeshBinding addParticlesFromMesh(ParticleSystem& system, const Mesh& mesh, double mass = 1.0);
// Copies the particles' positions into the mesh's vertices. Throws std::invalid_argument
// if the binding does not fit the mesh and the system.
void updateMeshFromParticles(Mesh& mesh, const ParticleSystem& system, const MeshBinding& binding);
// Same, binding vertex i to particle i for all vertices.
void updateMeshFromParticles(Mesh& mesh, const ParticleSystem& system);

}  // namespace opensim::sim
