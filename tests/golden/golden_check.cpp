#include "tests/golden/golden_check.h"

#include <algorithm>
#include <fstream>
#include <regex>

#include "image/report.h"
#include "tests/golden/golden_env.h"

namespace opensim::golden {
namespace fs = std::filesystem;

const char* toString(StillStatus status) {
  switch (status) {
    case StillStatus::Matched:
      return "matched";
    case StillStatus::Created:
      return "created";
    case StillStatus::Updated:
      return "updated";
    case StillStatus::Missing:
      return "missing golden";
    case StillStatus::Differs:
      return "differs";
    case StillStatus::Blank:
      return "blank render";
    case StillStatus::BadGolden:
      return "blank golden";
  }
  return "?";
}

StillCheck checkStill(RenderedStill still, const fs::path& demoDir,
                      const image::CompareOptions& options, bool update) {
  const fs::path golden = demoDir / still.spec.file;
  StillCheck c{std::move(still), golden, StillStatus::Differs, {}, {}};
  const image::Image& actual = c.still.image;
  const std::string name = c.golden.filename().string();
  if (image::isBlankOrUniform(actual)) {
    c.status = StillStatus::Blank;
    c.message = name + ": the render is blank or uniform (every channel within 2 levels); " +
                "it is never accepted as a golden";
    return c;
  }
  if (!fs::exists(c.golden)) {
    if (update) {
      fs::create_directories(demoDir);
      image::writePngAtomic(c.golden, actual);
      c.status = StillStatus::Created;
      c.message = name + ": created (there was no golden)";
    } else {
      c.status = StillStatus::Missing;
      c.message = name + ": no golden at " + c.golden.string() +
                  " (goldens are never written by a normal run: review the render in the "
                  "failure folder, then run scripts/update-goldens.sh)";
    }
    return c;
  }
  c.comparison = image::compareWithAlternates(actual, c.golden, options);
  const auto& cmp = *c.comparison;
  if (cmp.passed()) {
    const fs::path& matched = cmp.candidates[size_t(cmp.matched)].path;
    if (image::isBlankOrUniform(image::loadImage(matched))) {
      c.status = StillStatus::BadGolden;
      c.message = matched.string() + " is blank or uniform: not a valid golden; delete it";
      return c;
    }
    c.status = StillStatus::Matched;
    c.message = name + ": " + cmp.summary();
    return c;
  }
  if (update) {
    image::writePngAtomic(c.golden, actual);
    c.status = StillStatus::Updated;
    c.message = name + ": rewritten; it was: " + cmp.summary();
    if (cmp.candidates.size() > 1) {
      c.message += " (alternates " + name.substr(0, name.size() - 4) +
                   ".N.png kept: delete those that belong to the old rendering)";
    }
    return c;
  }
  c.status = StillStatus::Differs;
  c.message = name + ": " + cmp.summary();
  return c;
}

fs::path writeFailureReport(const std::string& demo, const std::vector<StillCheck>& checks,
                            const image::CompareOptions& options) {
  const fs::path dir = failuresDir() / demo;
  std::error_code ec;
  fs::remove_all(dir, ec);  // a previous run's report would mislead
  fs::create_directories(dir / "actual");
  std::vector<image::Image> expected(checks.size());
  std::vector<image::ReportItem> items;
  std::string figures = "golden test of " + demo + ": " + std::to_string(checks.size()) +
                        " stills, thresholds fail=" + std::to_string(options.fail) +
                        " failpercent=" + std::to_string(options.failPercent) +
                        " hardfail=" + std::to_string(options.hardFail) +
                        " metric=" + image::toString(options.metric) + "\n";
  for (size_t i = 0; i < checks.size(); ++i) {
    const StillCheck& c = checks[i];
    image::writePngAtomic(dir / "actual" / c.still.spec.file, c.still.image);
    image::ReportItem item;
    item.name = c.still.spec.file.substr(0, c.still.spec.file.size() - 4);
    item.actual = &c.still.image;
    item.note = std::string(toString(c.status)) + ": " + c.message;
    if (c.comparison && c.comparison->best()) {
      const auto& closest = c.comparison->candidates[size_t(c.comparison->closest)];
      expected[i] = image::loadImage(closest.path);
      item.expected = &expected[i];
      item.result = *c.comparison->best();
    }
    figures += item.note + "\n";
    items.push_back(std::move(item));
  }
  image::ReportOptions report;
  report.title = "Golden test of " + demo;
  image::writeReport(dir, items, report);
  const fs::path text = dir / "figures.txt", tmp = dir / "figures.txt.tmp";
  {
    std::ofstream file(tmp);
    file << figures;
  }
  fs::rename(tmp, text);
  return dir;
}

std::vector<fs::path> staleFiles(const fs::path& demoDir, const std::vector<StillSpec>& plan) {
  std::vector<fs::path> stale;
  std::error_code ec;
  if (!fs::is_directory(demoDir, ec)) return stale;
  for (const auto& entry : fs::directory_iterator(demoDir)) {
    const std::string f = entry.path().filename().string();
    const bool planned = std::any_of(plan.begin(), plan.end(), [&](const StillSpec& s) {
      const std::string stem = s.file.substr(0, s.file.size() - 4);
      static const std::regex alternate(R"(\.[1-9][0-9]*\.png)");
      return f == s.file ||
             (f.rfind(stem, 0) == 0 && std::regex_match(f.substr(stem.size()), alternate));
    });
    if (!planned) stale.push_back(entry.path());
  }
  std::sort(stale.begin(), stale.end());
  return stale;
}

}  // namespace opensim::golden
