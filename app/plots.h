// Per-frame series of what the physics does (`--plot energy,momentum,error,strain`): recorded
// as the run goes, drawn live under the picture (demos/plot_strip.h), written as
// <scene>_<plot>.csv and .png beside the video and stored in the catalogue's series table.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "demos/demo.h"

namespace opensim::demos {

struct Series {
  std::string name;                               // e.g. "energy_total"
  std::vector<std::pair<double, double>> values;  // (time, value) a frame
};

// What a plot shows: its axis title, its series and the one a sweep compares across tiles.
struct PlotInfo {
  std::string name, title;
  std::vector<std::string> series;  // suffixes: energy_kinetic, ...; "" for a plot's only one
  size_t headline = 0;              // e.g. energy's total
};

class PlotRecorder {
 public:
  // `list`: comma-separated plot names; throws ParamError naming an unknown one.
  explicit PlotRecorder(const std::string& list);
  bool empty() const { return plots_.empty(); }
  const std::vector<std::string>& plots() const { return plots_; }
  // The table's entry for `plot` (a name PlotRecorder accepted).
  static const PlotInfo& info(const std::string& plot);

  // Throws ParamError naming every plot that does not apply to `demo` (a scene without
  // springs has no strain, one whose forces define no potential no energy) and why.
  void checkApplies(const DemoInfo& info, const Demo& demo) const;
  // The error plot measures against the demo's own reference (demo.h's ErrorMeasure): built
  // here from the same settings with RK4 at the measure's sub-steps, stepped by stepReference.
  void startReference(const DemoInfo& info, const std::vector<std::string>& settings,
                      const Assets& assets, int fps);
  // One video frame of the reference, if any (callable from the thread stepping the run).
  void stepReference(double frameSeconds);
  // Appends the current frame's values (the reference, if any, at the same frame).
  void record(const Demo& demo);

  const std::vector<Series>& series() const { return series_; }
  // The series of plots()[plot], in PlotInfo order.
  std::span<const Series> seriesOf(size_t plot) const;
  // Writes <folder>/<scene>_<plot>.csv, one column per series of the plot.
  void writeCsv(const std::filesystem::path& folder, const std::string& scene) const;

 private:
  std::vector<std::string> plots_;
  std::vector<Series> series_;
  const DemoInfo* info_ = nullptr;
  std::unique_ptr<Demo> reference_;
};

// A CSV of columns sharing their times: "t,<name>,..." then a row a frame, through the one
// output writer.
void writeSeriesCsv(const std::filesystem::path& file, std::span<const Series* const> columns);

}  // namespace opensim::demos
