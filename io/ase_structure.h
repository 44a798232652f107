// The structure of an ASE file, checked by the project's own reader before assimp sees it:
// assimp 5.2's ASE importer trusts the file's counts and indices (a *MESH_NUMFACES larger
// than the faces listed crashes it, fuzz/corpus/mesh/assimp_segv_missing_face). Every
// list must hold exactly the entries its count declares (each index once), and every
// reference (a face's vertices, a texture face's texture vertices, a material reference)
// must be in range; braces must balance.
#pragma once

#include <filesystem>
#include <istream>

namespace opensim::io::detail {

// Throws MeshLoadError naming the file and line of the first problem.
void checkAseStructure(std::istream& in, const std::filesystem::path& path);

}  // namespace opensim::io::detail
