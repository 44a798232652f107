// The mesh loader (io/ through assimp) into a spring system (sim/spring_system), as the
// demos use it (demos/particle_demo.cpp), for one file type: mesh_ase_fuzz.cpp (the project's
// own ASE check, io/ase_structure.cpp, then assimp's ASE importer; fast) and mesh_obj_fuzz.cpp
// (assimp's OBJ importer; slow, README.md). Input: one byte choosing the vertex order
// ((byte >> 1) % 3: File, FirstUse, RowMajorZX; bit 0 chose the type when one target took
// both, so the corpora kept their files), then the file. Allowed outcomes: a mesh whose springs
// and particles build, MeshLoadError (bad file) or std::invalid_argument (a mesh the spring
// system rejects).
#pragma once

#include <cstdint>
#include <stdexcept>

#include "fuzz/fuzz_input.h"
#include "io/mesh_io.h"
#include "sim/particle_system.h"
#include "sim/spring_system.h"

namespace opensim::fuzz {

inline int loadMeshInput(const char* fileName, const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr io::VertexOrder kOrders[] = {io::VertexOrder::File, io::VertexOrder::FirstUse,
                                                io::VertexOrder::RowMajorZX};
  const auto path = writeInput(fileName, asText(data + 1, size - 1));
  try {
    sim::Mesh mesh = io::loadMesh(path, {kOrders[(data[0] >> 1) % 3]});
    sim::ParticleSystem particles;
    const sim::MeshBinding binding = sim::addParticlesFromMesh(particles, mesh, 1.0);
    const sim::SpringList springs =
        sim::springsFromMesh(mesh, sim::RestLength::edgeLength(), 10.0, 0.1);
    sim::updateMeshFromParticles(mesh, particles, binding);
    (void)springs;
  } catch (const io::MeshLoadError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace opensim::fuzz
