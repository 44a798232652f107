// The complete list of committed assets and the one call that regenerates them all.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace opensim::assets {

struct AssetFile {
  std::filesystem::path relativePath;  // e.g. "meshes/water_grid.ase"
  std::string description;
};

// Every file the generator writes, in the order it writes them.
const std::vector<AssetFile>& assetFiles();

// Writes every asset under `outputDir` (creating meshes/ and textures/), each file atomically.
// Same bytes on every run. Throws std::runtime_error naming the file that could not be written.
void writeAllAssets(const std::filesystem::path& outputDir);

// The command that regenerates the committed assets, for error messages.
inline constexpr const char* kRegenerateCommand =
    "cmake --build build/release --target opensim_make_assets && "
    "build/release/tools/opensim_make_assets assets";

}  // namespace opensim::assets
