// Per-frame series of what the physics does (`--plot energy`): recorded as the run goes,
// written as <scene>_<plot>.csv beside the video and stored in the catalogue's series table.
// Only energy so far (kinetic, potential where the forces have one, total).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "demos/demo.h"

namespace opensim::demos {

struct Series {
  std::string name;                               // e.g. "energy_total"
  std::vector<std::pair<double, double>> values;  // (time, value) a frame
};

class PlotRecorder {
 public:
  // `list`: comma-separated plot names; throws ParamError naming an unknown one.
  explicit PlotRecorder(const std::string& list);
  bool empty() const { return plots_.empty(); }
  void record(const Demo& demo);
  // Writes <folder>/<scene>_<plot>.csv, one column per series of the plot.
  void writeCsv(const std::filesystem::path& folder, const std::string& scene) const;
  const std::vector<Series>& series() const { return series_; }

 private:
  std::vector<std::string> plots_;
  std::vector<Series> series_;
};

}  // namespace opensim::demos
