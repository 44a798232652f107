#include "image/golden_thresholds.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace opensim::image {
namespace fs = std::filesystem;

double parseConfigNumber(const std::string& value, const std::string& context) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw GoldenConfigError(context + "expected a finite number, got '" + value + "'");
  }
  return v;
}

std::vector<std::pair<int, std::vector<std::string>>> readConfigWords(const fs::path& path) {
  std::ifstream file(path);
  if (!file) throw GoldenConfigError(path.string() + ": cannot open");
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

namespace {

std::string where(const fs::path& path, int line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

std::vector<double> parseTimes(const std::string& value, const std::string& context) {
  std::vector<double> times;
  std::stringstream items(value);
  std::string item;
  while (std::getline(items, item, ',')) {
    const double t = parseConfigNumber(item, context);
    if (t < 0) throw GoldenConfigError(context + "a still time must be >= 0, got " + item);
    times.push_back(t);
  }
  if (times.empty()) throw GoldenConfigError(context + "times= needs at least one time");
  return times;
}

void apply(GoldenSettings& s, const std::string& key, const std::string& value,
           const std::string& context) {
  const std::string ctx = context + key + ": ";
  auto& c = s.compare;
  if (key == "fail")
    c.fail = parseConfigNumber(value, ctx);
  else if (key == "failpercent")
    c.failPercent = parseConfigNumber(value, ctx);
  else if (key == "hardfail")
    c.hardFail = parseConfigNumber(value, ctx);
  else if (key == "allowfailures")
    c.allowFailures = std::lround(parseConfigNumber(value, ctx));
  else if (key == "perceptual")
    c.perceptualThreshold = parseConfigNumber(value, ctx);
  else if (key == "metric") {
    try {
      c.metric = parseMetric(value);
    } catch (const std::invalid_argument& e) {
      throw GoldenConfigError(ctx + e.what());
    }
  } else if (key == "times")
    s.times = parseTimes(value, ctx);
  else if (key == "show")
    s.show = value;
  else if (key == "extra_show")
    s.extraShow = value;
  else if (key == "hash_frames") {
    const double n = parseConfigNumber(value, ctx);
    if (n < 1 || n != std::floor(n)) throw GoldenConfigError(ctx + "expected a whole number >= 1");
    s.hashFrames = int(n);
  } else {
    throw GoldenConfigError(context + "unknown key '" + key +
                            "'; valid: fail, failpercent, hardfail, allowfailures, metric, "
                            "perceptual, times, show, extra_show, hash_frames");
  }
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    throw GoldenConfigError(ctx + e.what());
  }
}

}  // namespace

ThresholdsFile ThresholdsFile::read(const fs::path& path) {
  ThresholdsFile t;
  t.path = path;
  bool sawDefault = false;
  for (const auto& [number, words] : readConfigWords(path)) {
    const std::string& name = words[0];
    const std::string context = where(path, number) + name + ": ";
    if (t.lineOf.count(name)) {
      throw GoldenConfigError(context + "repeated (first at line " +
                              std::to_string(t.lineOf[name]) + ")");
    }
    if (name == "default" && !t.demos.empty()) {
      throw GoldenConfigError(context + "the default line must come before the demos' lines");
    }
    GoldenSettings s = t.defaults;
    for (size_t i = 1; i < words.size(); ++i) {
      const auto eq = words[i].find('=');
      if (eq == std::string::npos || eq == 0) {
        throw GoldenConfigError(context + "expected key=value, got '" + words[i] + "'");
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
  if (!sawDefault) throw GoldenConfigError(path.string() + ": no 'default' line");
  return t;
}

const GoldenSettings& ThresholdsFile::settingsFor(const std::string& demo) const {
  auto it = demos.find(demo);
  return it != demos.end() ? it->second : defaults;
}

}  // namespace opensim::image
