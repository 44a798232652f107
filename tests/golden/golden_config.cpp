#include "tests/golden/golden_config.h"

#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace opensim::golden {
namespace fs = std::filesystem;

namespace {

std::string where(const fs::path& path, int line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

double parseNumber(const std::string& value, const std::string& context) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw ConfigError(context + "expected a finite number, got '" + value + "'");
  }
  return v;
}

std::vector<double> parseTimes(const std::string& value, const std::string& context) {
  std::vector<double> times;
  std::stringstream items(value);
  std::string item;
  while (std::getline(items, item, ',')) {
    const double t = parseNumber(item, context);
    if (t < 0) throw ConfigError(context + "a still time must be >= 0, got " + item);
    times.push_back(t);
  }
  if (times.empty()) throw ConfigError(context + "times= needs at least one time");
  return times;
}

void apply(GoldenSettings& s, const std::string& key, const std::string& value,
           const std::string& context) {
  const std::string ctx = context + key + ": ";
  auto& c = s.compare;
  if (key == "fail")
    c.fail = parseNumber(value, ctx);
  else if (key == "failpercent")
    c.failPercent = parseNumber(value, ctx);
  else if (key == "hardfail")
    c.hardFail = parseNumber(value, ctx);
  else if (key == "allowfailures")
    c.allowFailures = std::lround(parseNumber(value, ctx));
  else if (key == "perceptual")
    c.perceptualThreshold = parseNumber(value, ctx);
  else if (key == "metric") {
    try {
      c.metric = image::parseMetric(value);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(ctx + e.what());
    }
  } else if (key == "times")
    s.times = parseTimes(value, ctx);
  else if (key == "show")
    s.show = value;
  else if (key == "extra_show")
    s.extraShow = value;
  else if (key == "hash_frames") {
    const double n = parseNumber(value, ctx);
    if (n < 1 || n != std::floor(n)) throw ConfigError(ctx + "expected a whole number >= 1");
    s.hashFrames = int(n);
  } else {
    throw ConfigError(context + "unknown key '" + key +
                      "'; valid: fail, failpercent, hardfail, allowfailures, metric, "
                      "perceptual, times, show, extra_show, hash_frames");
  }
  try {
    image::validate(c);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(ctx + e.what());
  }
}

// Lines without comments, split into words, with their line numbers.
std::vector<std::pair<int, std::vector<std::string>>> readWords(const fs::path& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path.string() + ": cannot open");
  std::vector<std::pair<int, std::vector<std::string>>> lines;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::stringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (!w.empty()) lines.emplace_back(number, std::move(w));
  }
  return lines;
}

}  // namespace

ThresholdsFile ThresholdsFile::read(const fs::path& path) {
  ThresholdsFile t;
  t.path = path;
  bool sawDefault = false;
  for (const auto& [number, words] : readWords(path)) {
    const std::string& name = words[0];
    const std::string context = where(path, number) + name + ": ";
    if (t.lineOf.count(name)) {
      throw ConfigError(context + "repeated (first at line " + std::to_string(t.lineOf[name]) +
                        ")");
    }
    if (name == "default" && !t.demos.empty()) {
      throw ConfigError(context + "the default line must come before the demos' lines");
    }
    GoldenSettings s = t.defaults;
    for (size_t i = 1; i < words.size(); ++i) {
      const auto eq = words[i].find('=');
      if (eq == std::string::npos || eq == 0) {
        throw ConfigError(context + "expected key=value, got '" + words[i] + "'");
      }
      apply(s, words[i].substr(0, eq), words[i].substr(eq + 1), context);
    }
    t.lineOf[name] = number;
    if (name == "default") {
      t.defaults = s;
      sawDefault = true;
    } else {
      t.demos[name] = s;
    }
  }
  if (!sawDefault) throw ConfigError(path.string() + ": no 'default' line");
  return t;
}

const GoldenSettings& ThresholdsFile::settingsFor(const std::string& demo) const {
  auto it = demos.find(demo);
  return it != demos.end() ? it->second : defaults;
}

std::map<std::string, StateHash> readStateHashes(const fs::path& path) {
  std::map<std::string, StateHash> hashes;
  if (!fs::exists(path)) return hashes;
  for (const auto& [number, w] : readWords(path)) {
    const std::string context = where(path, number);
    if (w.size() != 7) {
      throw ConfigError(context + "expected 'NAME FRAMES PARTICLES 0xHASH CX CY CZ', got " +
                        std::to_string(w.size()) + " fields");
    }
    StateHash h;
    h.frames = int(parseNumber(w[1], context + "FRAMES: "));
    h.particles = int(parseNumber(w[2], context + "PARTICLES: "));
    char* end = nullptr;
    h.hash = std::strtoull(w[3].c_str(), &end, 16);
    if (w[3].rfind("0x", 0) != 0 || *end != '\0') {
      throw ConfigError(context + "HASH: expected 0x and hex digits, got '" + w[3] + "'");
    }
    for (int k = 0; k < 3; ++k) h.centroid[k] = parseNumber(w[4 + k], context + "centroid: ");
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
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream file(tmp);
    file << "# Simulation regression check: FNV-1a over each demo's particle positions then\n"
            "# velocities (the bytes of the doubles) after FRAMES frames at 30 fps, with the\n"
            "# particle count and mean position. Written by scripts/update-goldens.sh.\n"
            "# NAME FRAMES PARTICLES HASH CENTROID_X CENTROID_Y CENTROID_Z\n";
    for (const auto& [name, h] : hashes) file << formatStateHash(name, h) << "\n";
    if (!file) throw ConfigError(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, path);
}

}  // namespace opensim::golden
