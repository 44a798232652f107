#include "app/plots.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "base/output_file.h"
#include "demos/particle_demo.h"

namespace opensim::demos {
namespace {

// Each plot and the series it draws, computed from the demo's simulation: one table.
struct PlotKind {
  const char* name;
  std::vector<const char*> series;
  std::vector<double> (*values)(const sim::Simulation&);
};
const PlotKind kPlots[] = {
    {"energy",
     {"kinetic", "potential", "total"},
     [](const sim::Simulation& s) {
       const double k = s.kineticEnergy(), u = s.potentialEnergy();
       return std::vector<double>{k, u, k + u};
     }},
};

const PlotKind& kind(const std::string& name) {
  for (const auto& p : kPlots) {
    if (name == p.name) return p;
  }
  std::string valid;
  for (const auto& p : kPlots) valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  throw ParamError("--plot: unknown plot '" + name + "' (valid: " + valid + ")");
}

}  // namespace

PlotRecorder::PlotRecorder(const std::string& list) {
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) continue;
    for (const char* s : kind(item).series) series_.push_back({item + "_" + s, {}});
    plots_.push_back(item);
  }
}

void PlotRecorder::record(const Demo& demo) {
  const auto& sim = static_cast<const ParticleDemo&>(demo).simulation();
  size_t at = 0;
  for (const auto& plot : plots_) {
    for (double v : kind(plot).values(sim)) series_[at++].values.emplace_back(demo.time(), v);
  }
}

void PlotRecorder::writeCsv(const std::filesystem::path& folder, const std::string& scene) const {
  size_t at = 0;
  for (const auto& plot : plots_) {
    const size_t count = kind(plot).series.size();
    std::ostringstream out;
    out << "t";
    for (size_t k = 0; k < count; ++k) out << ',' << series_[at + k].name;
    out << '\n';
    char buf[32];
    for (size_t row = 0; row < series_[at].values.size(); ++row) {
      std::snprintf(buf, sizeof buf, "%.17g", series_[at].values[row].first);
      out << buf;
      for (size_t k = 0; k < count; ++k) {
        std::snprintf(buf, sizeof buf, ",%.17g", series_[at + k].values[row].second);
        out << buf;
      }
      out << '\n';
    }
    base::writeFileAtomic(folder / (scene + "_" + plot + ".csv"), out.view());
    at += count;
  }
}

}  // namespace opensim::demos
