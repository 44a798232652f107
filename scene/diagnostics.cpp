#include "scene/diagnostics.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace opensim::scene {

std::string Place::text() const {
  if (file.empty()) return "--set";
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Diagnostic::text() const {
  return place.text() + ": " + (key.empty() ? "" : key + ": ") + message;
}

void Diagnostics::error(Place place, std::string key, std::string message) {
  list_.push_back({std::move(place), std::move(key), std::move(message)});
}

std::string Diagnostics::text() const {
  auto sorted = list_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.place.file, a.place.line, a.place.column) <
           std::tie(b.place.file, b.place.line, b.place.column);
  });
  std::string out;
  for (const auto& d : sorted) out += (out.empty() ? "" : "\n") + d.text();
  return out;
}

void Diagnostics::throwIfAny() const {
  if (!list_.empty()) throw SceneError(list_);
}

namespace {
std::string joined(const std::vector<Diagnostic>& errors) {
  Diagnostics d;
  for (const auto& e : errors) d.error(e.place, e.key, e.message);
  return d.text();
}
}  // namespace

SceneError::SceneError(std::vector<Diagnostic> errors)
    : std::invalid_argument(joined(errors)), errors_(std::move(errors)) {}

namespace {
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), size_t(0));
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearest(const std::string& name, const std::vector<std::string>& valid) {
  std::string best;
  size_t bestDistance = std::max<size_t>(2, name.size() / 3) + 1;  // a plausible typo
  for (const auto& v : valid) {
    const size_t d = editDistance(name, v);
    if (d < bestDistance) bestDistance = d, best = v;
  }
  return best;
}

}  // namespace opensim::scene
