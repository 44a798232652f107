#include "tools/make_assets/asset_set.h"

#include <functional>
#include <stdexcept>
#include <system_error>

#include "image/image.h"
#include "tools/make_assets/mesh_files.h"
#include "tools/make_assets/meshes.h"
#include "tools/make_assets/textures.h"

namespace opensim::assets {
namespace {

// The thesis's sizes: plane.ase is 16x16 vertices; planoRopa.ase is the same grid (5.2.5 says
// the cloth reuses the water's mesh) at 100 x 100 units; geoesfera.ase sits inside the
// fireball's -100..100 voxel field; cube.ase has edge 100 and is scaled by 0.4 in 5.3.
constexpr int kGridSide = 16;
constexpr double kWaterSpacing = 10.0;          // 150 x 150 units
constexpr double kClothSpacing = 100.0 / 15.0;  // 100 x 100 units
constexpr int kGeosphereSubdivisions = 2;       // 162 vertices, as 3ds Max's default geosphere
constexpr double kGeosphereRadius = 50.0;
constexpr int kCubeCells = 16;  // per face edge: 1538 vertices, fine enough to round into a sphere
constexpr double kCubeEdge = 100.0;

const char* kComment = "OpenSIM assets, made by tools/make_assets (do not edit by hand)";

struct Producer {
  AssetFile file;
  std::function<void(const std::filesystem::path&)> write;
};

std::function<void(const std::filesystem::path&)> ase(std::function<TriMesh()> make,
                                                      std::string texture) {
  return [make = std::move(make), texture = std::move(texture)](const std::filesystem::path& p) {
    const TriMesh mesh = make();
    writeTextAtomic(p, toAse(mesh, {mesh.name, texture}, kComment));
  };
}

std::function<void(const std::filesystem::path&)> png(std::function<image::Image()> make) {
  return [make = std::move(make)](const std::filesystem::path& p) {
    image::writePngAtomic(p, make());
  };
}

const std::vector<Producer>& producers() {
  static const std::vector<Producer> list = {
      {{"meshes/water_grid.ase", "16x16 grid, spacing 10, y = 0 (thesis plane.ase)"},
       ase([] { return makeGrid("water_grid", kGridSide, kWaterSpacing); },
           "../textures/water.png")},
      {{"meshes/water_grid.obj", "the water grid as OBJ"},
       [](const std::filesystem::path& p) {
         writeTextAtomic(p, toObj(makeGrid("water_grid", kGridSide, kWaterSpacing), kComment));
       }},
      {{"meshes/cloth_grid.ase", "16x16 grid, 100 x 100 units, y = 0 (thesis planoRopa.ase)"},
       ase([] { return makeGrid("cloth_grid", kGridSide, kClothSpacing); },
           "../textures/cloth.png")},
      {{"meshes/geosphere.ase", "icosphere, 162 vertices, radius 50 (thesis geoesfera.ase)"},
       ase([] { return makeGeosphere(kGeosphereSubdivisions, kGeosphereRadius); },
           "../textures/fire_sprite.png")},
      {{"meshes/cube.ase", "welded cube, edge 100, 16x16 cells a face (thesis cube.ase)"},
       ase([] { return makeSubdividedCube(kCubeCells, kCubeEdge); }, "../textures/checker.png")},
      {{"textures/water.png", "512x512 tileable water with caustics"}, png(makeWaterTexture)},
      {{"textures/fire_sprite.png", "128x128 RGBA fire puff for additive blending"},
       png(makeFireSprite)},
      {{"textures/spark.png", "64x64 RGBA spark glow"}, png(makeSparkSprite)},
      {{"textures/cloth.png", "512x512 tileable tartan twill"}, png(makeClothTexture)},
      {{"textures/checker.png", "256x256 tileable subtle checker"}, png(makeCheckerTexture)},
      {{"textures/planet.png", "256x128 equirectangular banded planet"}, png(makePlanetTexture)},
      {{"textures/sun.png", "256x128 equirectangular mottled sun"}, png(makeSunTexture)},
  };
  return list;
}

}  // namespace

const std::vector<AssetFile>& assetFiles() {
  static const std::vector<AssetFile> files = [] {
    std::vector<AssetFile> out;
    for (const Producer& p : producers()) out.push_back(p.file);
    return out;
  }();
  return files;
}

void writeAllAssets(const std::filesystem::path& outputDir) {
  for (const Producer& p : producers()) {
    const std::filesystem::path target = outputDir / p.file.relativePath;
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) {
      throw std::runtime_error(target.parent_path().string() +
                               ": cannot create the folder: " + ec.message());
    }
    p.write(target);
  }
}

}  // namespace opensim::assets
