#include "app/plots.h"

#include <cstdio>
#include <sstream>

#include "analysis/springs.h"
#include "base/output_file.h"
#include "sim/forces.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

// What a plot's values are computed from: the run and, for the error, its reference.
struct Sample {
  const Demo& demo;
  const DemoInfo& info;
  const Eigen::Matrix3Xd* reference;
};

// Every spring of the scene's spring forces, with the particles they join.
std::vector<const sim::SpringList*> springLists(const sim::Simulation& s) {
  std::vector<const sim::SpringList*> lists;
  for (int f = 0; f < s.forces().size(); ++f)
    if (const auto* springs = dynamic_cast<const sim::SpringForce*>(&s.forces()[f]))
      if (!springs->springs.empty()) lists.push_back(&springs->springs);
  return lists;
}

bool hasPotential(const sim::Simulation& s) {
  for (int f = 0; f < s.forces().size(); ++f)
    if (s.forces()[f].potentialEnergy(s.particles(), s.particles().positions())) return true;
  return false;
}

// Each plot, its series and how they are computed; `whyNot` says why a scene has none
// (empty when the plot applies). One table.
struct PlotKind {
  PlotInfo info;
  std::vector<double> (*values)(const Sample&);
  std::string (*whyNot)(const Demo&);
};
const PlotKind kPlots[] = {
    {{"energy", "energy (J)", {"kinetic", "potential", "total"}, 2},
     [](const Sample& s) {
       const auto& sim = s.demo.simulation();
       const double k = sim.kineticEnergy(), u = sim.potentialEnergy();
       return std::vector<double>{k, u, k + u};
     },
     [](const Demo& d) {
       return hasPotential(d.simulation()) ? std::string()
                                           : std::string("none of its forces has a potential");
     }},
    {{"momentum", "momentum (kg m/s)", {"x", "y", "z", "magnitude"}, 3},
     [](const Sample& s) {
       const auto& p = s.demo.particles();
       const Eigen::Vector3d m = p.velocities() * p.masses();
       return std::vector<double>{m.x(), m.y(), m.z(), m.norm()};
     },
     [](const Demo&) { return std::string(); }},
    {{"error", "error", {""}, 0},
     [](const Sample& s) {
       return std::vector<double>{s.info.accuracy.atFrame(s.demo, s.reference)};
     },
     [](const Demo&) { return std::string(); }},
    {{"strain", "largest spring strain", {""}, 0},
     [](const Sample& s) {
       double worst = 0;
       for (const auto* springs : springLists(s.demo.simulation()))
         worst = std::max(worst, analysis::maxStrain(s.demo.particles(), *springs));
       return std::vector<double>{worst};
     },
     [](const Demo& d) {
       return springLists(d.simulation()).empty() ? std::string("it has no springs")
                                                  : std::string();
     }},
};

const PlotKind& kind(const std::string& name) {
  for (const auto& p : kPlots) {
    if (name == p.info.name) return p;
  }
  std::string valid;
  for (const auto& p : kPlots) valid += (valid.empty() ? "" : ", ") + p.info.name;
  throw ParamError("--plot: unknown plot '" + name + "' (valid: " + valid + ")");
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

PlotRecorder::PlotRecorder(const std::string& list) {
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) continue;
    for (const auto& plot : plots_)
      if (plot == item) throw ParamError("--plot: '" + item + "' is listed twice");
    for (const auto& s : kind(item).info.series)
      series_.push_back({s.empty() ? item : item + "_" + s, {}});
    plots_.push_back(item);
  }
}

const PlotInfo& PlotRecorder::info(const std::string& plot) {
  return kind(plot).info;
}

void PlotRecorder::checkApplies(const DemoInfo& info, const Demo& demo) const {
  std::string missing;
  for (const auto& plot : plots_)
    if (const std::string why = kind(plot).whyNot(demo); !why.empty())
      missing += (missing.empty() ? "" : "; ") + plot + ": " + why;
  if (!missing.empty()) throw ParamError("--plot: not for " + info.name + " (" + missing + ")");
}

void PlotRecorder::startReference(const DemoInfo& info, const std::vector<std::string>& settings,
                                  const Assets& assets, int fps) {
  info_ = &info;
  const bool error = std::find(plots_.begin(), plots_.end(), "error") != plots_.end();
  if (!error || !info.accuracy.needsReference) return;
  // As `opensim bench demos` measures it: RK4 at referenceSubsteps steps of one simulated
  // frame (which a demo may make longer or shorter than the video's).
  auto probe = info.make(settings, assets);
  probe->step(1.0 / fps);
  auto withSolver = settings;
  withSolver.push_back("integrator=rk4");
  withSolver.push_back("dt=" + number(probe->time() / info.accuracy.referenceSubsteps));
  reference_ = info.make(withSolver, assets);
}

void PlotRecorder::stepReference(double frameSeconds) {
  if (reference_) reference_->step(frameSeconds);
}

void PlotRecorder::record(const Demo& demo) {
  if (!info_) throw std::logic_error("PlotRecorder::record before startReference");
  const Sample sample{demo, *info_, reference_ ? &reference_->particles().positions() : nullptr};
  size_t at = 0;
  for (const auto& plot : plots_) {
    for (double v : kind(plot).values(sample)) series_[at++].values.emplace_back(demo.time(), v);
  }
}

std::span<const Series> PlotRecorder::seriesOf(size_t plot) const {
  size_t at = 0;
  for (size_t p = 0; p < plot; ++p) at += kind(plots_[p]).info.series.size();
  return {series_.data() + at, kind(plots_.at(plot)).info.series.size()};
}

void PlotRecorder::writeCsv(const std::filesystem::path& folder, const std::string& scene) const {
  for (size_t p = 0; p < plots_.size(); ++p) {
    std::vector<const Series*> columns;
    for (const auto& s : seriesOf(p)) columns.push_back(&s);
    writeSeriesCsv(folder / (scene + "_" + plots_[p] + ".csv"), columns);
  }
}

void writeSeriesCsv(const std::filesystem::path& file, std::span<const Series* const> columns) {
  std::ostringstream out;
  out << "t";
  for (const Series* s : columns) out << ',' << s->name;
  out << '\n';
  const size_t rows = columns.empty() ? 0 : columns.front()->values.size();
  for (size_t row = 0; row < rows; ++row) {
    out << number(columns.front()->values[row].first);
    for (const Series* s : columns) out << ',' << number(s->values.at(row).second);
    out << '\n';
  }
  base::writeFileAtomic(file, out.view());
}

}  // namespace opensim::demos
