// opensim_make_assets [OUTPUT_DIR]: writes the demos' meshes and textures (default: the source
// tree's assets/). Deterministic: the committed assets are exactly what it writes.
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>

#include "tools/make_assets/asset_set.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc > 2 ||
      (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0))) {
    const bool help = argc == 2;
    (help ? std::cout : std::cerr)
        << "usage: opensim_make_assets [OUTPUT_DIR]\n"
           "Writes OpenSIM's meshes (ASE, OBJ) and textures (PNG) into OUTPUT_DIR\n"
           "(default: "
        << OPENSIM_DEFAULT_ASSETS_DIR << "). The same bytes every run.\n";
    return help ? 0 : 2;
  }
  const fs::path out = argc == 2 ? fs::path(argv[1]) : fs::path(OPENSIM_DEFAULT_ASSETS_DIR);
  try {
    opensim::assets::writeAllAssets(out);
    for (const auto& file : opensim::assets::assetFiles()) {
      const fs::path p = out / file.relativePath;
      std::cout << p.string() << "  (" << fs::file_size(p) << " bytes)  " << file.description
                << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "opensim_make_assets: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
