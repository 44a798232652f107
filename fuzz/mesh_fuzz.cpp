// The mesh loader (io/ through assimp) into a spring system (sim/spring_system), as the
// demos use it (demos/particle_demo.cpp). Input: one byte choosing the file type and the
// vertex order, then the file. Allowed outcomes: a mesh whose springs and particles build,
// MeshLoadError (bad file) or std::invalid_argument (a mesh the spring system rejects).
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "fuzz/fuzz_input.h"
#include "io/mesh_io.h"
#include "sim/particle_system.h"
#include "sim/spring_system.h"

using namespace opensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t selector = data[0];
  static constexpr io::VertexOrder kOrders[] = {io::VertexOrder::File, io::VertexOrder::FirstUse,
                                                io::VertexOrder::RowMajorZX};
  const auto path = fuzz::writeInput((selector & 1) ? "input.obj" : "input.ase",
                                     fuzz::asText(data + 1, size - 1));
  try {
    sim::Mesh mesh = io::loadMesh(path, {kOrders[(selector >> 1) % 3]});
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
