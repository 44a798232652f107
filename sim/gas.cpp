#include "sim/gas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace opensim::sim {

HardSpheres::HardSpheres(double radius, double restitution)
    : radius_(radius), restitution_(restitution) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("HardSpheres: radius must be finite and > 0");
  if (!(restitution >= 0 && restitution <= 1))
    throw std::invalid_argument("HardSpheres: restitution must be in [0, 1]");
}

GasBox::GasBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double radius)
    : lo_(lo), hi_(hi) {
  if (!lo.allFinite() || !hi.allFinite() || !((hi - lo).array() > 0).all())
    throw std::invalid_argument("GasBox: need finite corners with hi > lo on every axis");
  if (!(radius >= 0) || !std::isfinite(radius) || 4 * radius >= (hi - lo).minCoeff())
    throw std::invalid_argument("GasBox: radius must be >= 0 and well below the box size");
  if (radius > 0) spheres_.emplace(radius);
}

double GasBox::wallArea() const {
  const Eigen::Vector3d s = hi_ - lo_;
  return 2 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
}

double GasBox::pressure() const {
  return time_ > 0 ? impulse_ / (time_ * wallArea()) : 0;
}

void GasBox::resetPressure() {
  impulse_ = time_ = 0;
}

void GasBox::resolve(ParticleSystem& system, double dt) {
  if (spheres_) spheres_->resolve(system);
  Eigen::Matrix3Xd& x = system.positions();
  Eigen::Matrix3Xd& v = system.velocities();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (system.blockedFlags()[size_t(i)]) continue;
    const double m = system.masses()[i];
    for (int a = 0; a < 3; ++a) {
      if (x(a, i) < lo_[a]) {
        x(a, i) = 2 * lo_[a] - x(a, i);
        if (v(a, i) < 0) {
          impulse_ += 2 * m * -v(a, i);
          v(a, i) = -v(a, i);
        }
      } else if (x(a, i) > hi_[a]) {
        x(a, i) = 2 * hi_[a] - x(a, i);
        if (v(a, i) > 0) {
          impulse_ += 2 * m * v(a, i);
          v(a, i) = -v(a, i);
        }
      }
    }
  }
  time_ += dt;
}

void HardSpheres::resolve(ParticleSystem& system) {
  const Eigen::Matrix3Xd& x = system.positions();
  Eigen::Matrix3Xd& v = system.velocities();
  const double d = 2 * radius_;
  grid_.build(x, d);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    grid_.forEachNear(x.col(i), d, [&](int j, double d2) {
      if (j <= i || d2 == 0) return;
      const Eigen::Vector3d n = (x.col(j) - x.col(i)) / std::sqrt(d2);
      const double approach = (v.col(i) - v.col(j)).dot(n);
      if (approach <= 0) return;
      const double mi = system.masses()[i], mj = system.masses()[j];
      const double wi = system.blockedFlags()[size_t(i)] ? 0 : 1 / mi;
      const double wj = system.blockedFlags()[size_t(j)] ? 0 : 1 / mj;
      if (wi + wj == 0) return;
      const double jn = (1 + restitution_) * approach / (wi + wj);  // the impulse along n
      v.col(i) -= jn * wi * n;
      v.col(j) += jn * wj * n;
      ++contacts_;
    });
  }
}

double kineticTemperature(const ParticleSystem& system) {
  double sum = 0;
  for (int i = 0; i < system.size(); ++i)
    sum += system.mass(i) * system.velocities().col(i).squaredNorm();
  return system.size() == 0 ? 0 : sum / (3.0 * system.size());
}

double maxwellSpeedCdf(double v, double a) {
  const double z = v / a;
  return std::erf(z / std::sqrt(2.0)) - std::sqrt(2 / M_PI) * z * std::exp(-z * z / 2);
}

double maxwellDistance(const ParticleSystem& system) {
  if (system.size() == 0) return 0;
  std::vector<double> speeds(size_t(system.size()));
  for (int i = 0; i < system.size(); ++i) speeds[size_t(i)] = system.velocity(i).norm();
  std::sort(speeds.begin(), speeds.end());
  const double a = std::sqrt(kineticTemperature(system) / system.mass(0));
  const double n = double(speeds.size());
  double d = 0;
  for (size_t i = 0; i < speeds.size(); ++i) {
    const double f = maxwellSpeedCdf(speeds[i], a);
    d = std::max({d, std::abs(f - double(i) / n), std::abs(f - double(i + 1) / n)});
  }
  return d;
}

}  // namespace opensim::sim
