// `--quality draft|final`: what each costs. Final is the look the goldens pin; draft is for
// iterating on a scene (the same simulation, so the same motion): no MSAA, sprites as GL
// points, x264's fastest preset.
#pragma once

#include <string>
#include <string_view>

namespace opensim::render {

enum class Quality { Draft, Final };

struct QualityFacts {
  Quality quality;
  std::string_view name;
  int samples;              // MSAA samples
  bool pointSprites;        // Renderer::drawSprites as GL points
  std::string_view preset;  // x264 preset
};

const QualityFacts& qualityFacts(Quality quality);
// "draft" or "final"; throws RenderError naming the text and the valid names.
Quality parseQuality(std::string_view name);

}  // namespace opensim::render
