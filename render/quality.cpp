#include "render/quality.h"

#include "render/error.h"

namespace opensim::render {
namespace {

constexpr QualityFacts kQualities[] = {
    {Quality::Draft, "draft", 1, true, "ultrafast"},
    {Quality::Final, "final", 4, false, "veryfast"},
};

}  // namespace

const QualityFacts& qualityFacts(Quality quality) {
  for (const auto& q : kQualities)
    if (q.quality == quality) return q;
  return kQualities[1];
}

Quality parseQuality(std::string_view name) {
  std::string valid;
  for (const auto& q : kQualities) {
    if (q.name == name) return q.quality;
    valid += (valid.empty() ? "" : ", ") + std::string(q.name);
  }
  throw RenderError("--quality: unknown quality '" + std::string(name) + "'; valid: " + valid);
}

}  // namespace opensim::render
