#include "demos/error_measures.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "demos/particle_demo.h"

namespace opensim::demos {

const sim::Simulation& simulationOf(const Demo& demo, const char* /*who*/) {
  return demo.simulation();
}

double largestSide(const Eigen::Matrix3Xd& x) {
  return x.cols() == 0 ? 0.0 : (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).maxCoeff();
}

ErrorMeasure deviationFromReference(const std::string& sizeName, SceneSize size, double tolerance) {
  ErrorMeasure m;
  m.what = "max particle distance from the reference / " + sizeName;
  m.tolerance = tolerance;
  m.atFrame = [size = std::move(size)](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const auto& x = run.particles().positions();
    // A scene whose particle count depends on the step has no particle-by-particle match.
    if (x.cols() != reference->cols()) return std::numeric_limits<double>::infinity();
    return x.cols() == 0 ? 0.0 : (x - *reference).colwise().norm().maxCoeff() / size(run);
  };
  return m;
}

ErrorMeasure rmsRadiusFromReference(double tolerance) {
  ErrorMeasure m;
  m.what = "|RMS radius - the reference's| / the reference's";
  m.tolerance = tolerance;
  m.atFrame = [](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const double mine = std::sqrt(run.particles().positions().colwise().squaredNorm().mean());
    const double theirs = std::sqrt(reference->colwise().squaredNorm().mean());
    return std::abs(mine - theirs) / theirs;
  };
  return m;
}

double rmsExtent(const Eigen::Matrix3Xd& x) {
  if (x.cols() == 0) return 0;
  const Eigen::Vector3d centre = x.rowwise().mean();
  return std::sqrt((x.colwise() - centre).colwise().squaredNorm().mean());
}

ErrorMeasure extentAgainstReference(double tolerance) {
  ErrorMeasure m;
  m.what = "relative difference of the RMS extent from the reference's";
  m.tolerance = tolerance;
  m.atFrame = [](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const double expected = rmsExtent(*reference);
    const double got = rmsExtent(run.particles().positions());
    return expected > 0 ? std::abs(got - expected) / expected : std::abs(got);
  };
  return m;
}

ErrorMeasure energyAndDeviation(const std::string& sizeName,
                                std::function<double(const Demo&)> drift, SceneSize size,
                                double tolerance) {
  ErrorMeasure m;
  m.what =
      "max(energy drift |E - E0| / |E0|, max body distance from the reference / " + sizeName + ")";
  m.tolerance = tolerance;
  m.atFrame = [drift = std::move(drift), size = std::move(size)](
                  const Demo& run, const Eigen::Matrix3Xd* reference) {
    const auto& x = run.particles().positions();
    if (x.cols() != reference->cols()) return std::numeric_limits<double>::infinity();
    const double miss = x.cols() == 0 ? 0.0 : (x - *reference).colwise().norm().maxCoeff();
    return std::max(drift(run), miss / size(run));
  };
  return m;
}

ErrorMeasure meanRadiusFromReference(const std::string& sizeName, SceneSize size,
                                     double tolerance) {
  ErrorMeasure m;
  m.what = "|mean radius - the reference's| / " + sizeName;
  m.tolerance = tolerance;
  m.atFrame = [size = std::move(size)](const Demo& run, const Eigen::Matrix3Xd* reference) {
    const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    const auto meanRadius = [&](const Eigen::Matrix3Xd& x) {
      return (x.colwise() - centre).colwise().norm().mean();
    };
    return std::abs(meanRadius(run.particles().positions()) - meanRadius(*reference)) / size(run);
  };
  return m;
}

ErrorMeasure deviationFromReference(const std::string& sizeName, double size, double tolerance) {
  char name[128];
  std::snprintf(name, sizeof name, "%s (%g)", sizeName.c_str(), size);
  return deviationFromReference(
      name, [size](const Demo&) { return size; }, tolerance);
}

}  // namespace opensim::demos
