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

ErrorMeasure deviationFromReference(const std::string& sizeName, double size, double tolerance) {
  char name[128];
  std::snprintf(name, sizeof name, "%s (%g)", sizeName.c_str(), size);
  return deviationFromReference(
      name, [size](const Demo&) { return size; }, tolerance);
}

}  // namespace opensim::demos
