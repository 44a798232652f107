// ASE files through io::loadMesh (fuzz/mesh_fuzz.h).
#include "fuzz/mesh_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return opensim::fuzz::loadMeshInput("input.ase", data, size);
}
