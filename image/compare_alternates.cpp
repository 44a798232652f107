// Golden images with alternates: name.png, name.1.png, name.2.png, ...
#include <system_error>

#include "image/compare.h"

namespace opensim::image {

std::filesystem::path alternatePath(const std::filesystem::path& golden, int index) {
  if (index == 0) return golden;
  std::filesystem::path p = golden;
  p.replace_filename(golden.stem().string() + "." + std::to_string(index) +
                     golden.extension().string());
  return p;
}

const CompareResult* AlternateComparison::best() const {
  if (closest < 0) return nullptr;
  const auto& r = candidates[static_cast<size_t>(closest)].result;
  return r ? &*r : nullptr;
}

std::string AlternateComparison::summary() const {
  if (passed()) {
    const auto& c = candidates[static_cast<size_t>(matched)];
    return "matched " + c.path.filename().string() + ": " + c.result->summary();
  }
  std::string s = "no golden of " + std::to_string(candidates.size()) + " matched";
  if (const CompareResult* b = best()) {
    s += "; closest " + candidates[static_cast<size_t>(closest)].path.filename().string() + ": " +
         b->summary();
  }
  for (const auto& c : candidates) {
    if (!c.error.empty()) s += "; " + c.path.filename().string() + ": " + c.error;
  }
  return s;
}

AlternateComparison compareWithAlternates(const Image& actual, const std::filesystem::path& golden,
                                          const CompareOptions& options) {
  validate(options);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(golden, ec)) {
    throw ImageError(golden.string() +
                     ": golden image missing (goldens are never written by a comparison; "
                     "render it, review it and commit it)");
  }
  AlternateComparison out;
  // Ranks comparable candidates: fewer pixels failing every tier, then smaller max error.
  auto worse = [&](const CompareResult& a, const CompareResult& b) {
    const long fa = a.metric == Metric::Pixel ? a.pixelsOverFail : a.pixelsOverPerceptual;
    const long fb = b.metric == Metric::Pixel ? b.pixelsOverFail : b.pixelsOverPerceptual;
    return fa != fb ? fa > fb : a.maxError > b.maxError;
  };
  for (int i = 0;; ++i) {
    const std::filesystem::path path = alternatePath(golden, i);
    if (i > 0 && !std::filesystem::is_regular_file(path, ec)) break;
    AlternateCandidate c{path, std::nullopt, {}};
    try {
      c.result = compareImages(loadImage(path), actual, options);
    } catch (const ImageError& e) {
      c.error = e.what();
    } catch (const CompareError& e) {
      c.error = e.what();
    }
    out.candidates.push_back(c);
    const int index = static_cast<int>(out.candidates.size()) - 1;
    if (c.result) {
      const CompareResult* b = out.best();
      if (!b || worse(*b, *c.result)) out.closest = index;
      if (c.result->passed()) {
        out.matched = out.closest = index;
        break;
      }
    }
  }
  return out;
}

}  // namespace opensim::image
