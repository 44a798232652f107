#include "tests/golden/golden_config.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>

#include "base/output_file.h"

namespace opensim::golden {
namespace fs = std::filesystem;

namespace {

std::string where(const fs::path& path, int line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

}  // namespace

std::map<std::string, StateHash> readStateHashes(const fs::path& path) {
  std::map<std::string, StateHash> hashes;
  if (!fs::exists(path)) return hashes;
  for (const auto& [number, w] : image::readConfigWords(path)) {
    const std::string context = where(path, number);
    if (w.size() != 7) {
      throw ConfigError(context + "expected 'NAME FRAMES PARTICLES 0xHASH CX CY CZ', got " +
                        std::to_string(w.size()) + " fields");
    }
    StateHash h;
    h.frames = int(image::parseConfigNumber(w[1], context + "FRAMES: "));
    h.particles = int(image::parseConfigNumber(w[2], context + "PARTICLES: "));
    char* end = nullptr;
    h.hash = std::strtoull(w[3].c_str(), &end, 16);
    if (w[3].rfind("0x", 0) != 0 || *end != '\0') {
      throw ConfigError(context + "HASH: expected 0x and hex digits, got '" + w[3] + "'");
    }
    for (int k = 0; k < 3; ++k)
      h.centroid[k] = image::parseConfigNumber(w[4 + k], context + "centroid: ");
    if (!hashes.emplace(w[0], h).second) throw ConfigError(context + w[0] + ": repeated");
  }
  return hashes;
}

std::string formatStateHash(const std::string& name, const StateHash& h) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %d %d 0x%016" PRIx64 " %.17g %.17g %.17g", name.c_str(),
                h.frames, h.particles, h.hash, h.centroid[0], h.centroid[1], h.centroid[2]);
  return buf;
}

void writeStateHashes(const fs::path& path, const std::map<std::string, StateHash>& hashes) {
  std::string text =
      "# Simulation regression check: FNV-1a over each demo's particle positions then\n"
      "# velocities (the bytes of the doubles) after FRAMES frames at 30 fps, with the\n"
      "# particle count and mean position. Written by scripts/update-goldens.sh.\n"
      "# NAME FRAMES PARTICLES HASH CENTROID_X CENTROID_Y CENTROID_Z\n";
  for (const auto& [name, h] : hashes) text += formatStateHash(name, h) + "\n";
  base::writeFileAtomic(path, text);
}

}  // namespace opensim::golden
