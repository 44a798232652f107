#include "sim/curl_noise.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "sim/random.h"

namespace opensim::sim {
namespace {

// Perlin's twelve edge directions (plus four repeats so a hash & 15 picks one).
constexpr double kGradients[16][3] = {
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {1, 1, 0}, {-1, 1, 0}, {0, -1, 1}, {0, -1, -1}};

double fade(double t) {
  return t * t * t * (t * (6 * t - 15) + 10);
}
double fadeDerivative(double t) {
  return 30 * t * t * (t * (t - 2) + 1);
}

}  // namespace

GradientNoise::GradientNoise(std::uint64_t seed) {
  Random rng(seed);
  std::iota(perm_.begin(), perm_.begin() + 256, 0);
  for (int i = 255; i > 0; --i) std::swap(perm_[size_t(i)], perm_[size_t(rng.uniformInt(0, i))]);
  std::copy(perm_.begin(), perm_.begin() + 256, perm_.begin() + 256);
}

double GradientNoise::value(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const {
  const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const int X = int(std::int64_t(fx) & 255), Y = int(std::int64_t(fy) & 255),
            Z = int(std::int64_t(fz) & 255);
  const double u[3] = {p.x() - fx, p.y() - fy, p.z() - fz};
  const double w[3] = {fade(u[0]), fade(u[1]), fade(u[2])};
  const double dw[3] = {fadeDerivative(u[0]), fadeDerivative(u[1]), fadeDerivative(u[2])};
  double value = 0;
  gradient.setZero();
  for (int corner = 0; corner < 8; ++corner) {
    const int c[3] = {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
    const int hash = perm_[size_t(perm_[size_t(perm_[size_t(X + c[0])] + Y + c[1])] + Z + c[2])];
    const double* g = kGradients[hash & 15];
    const double d[3] = {u[0] - c[0], u[1] - c[1], u[2] - c[2]};
    const double dot = g[0] * d[0] + g[1] * d[1] + g[2] * d[2];
    double weight[3], slope[3];  // the corner's weight along each axis and its derivative
    for (int a = 0; a < 3; ++a) {
      weight[a] = c[a] ? w[a] : 1 - w[a];
      slope[a] = c[a] ? dw[a] : -dw[a];
    }
    const double all = weight[0] * weight[1] * weight[2];
    value += all * dot;
    gradient.x() += all * g[0] + slope[0] * weight[1] * weight[2] * dot;
    gradient.y() += all * g[1] + weight[0] * slope[1] * weight[2] * dot;
    gradient.z() += all * g[2] + weight[0] * weight[1] * slope[2] * dot;
  }
  return value;
}

CurlNoiseField::CurlNoiseField(const CurlNoiseParams& p)
    : params_(p),
      psi_{GradientNoise(p.seed), GradientNoise(p.seed + 1), GradientNoise(p.seed + 2)} {
  if (!(p.scale > 0) || !std::isfinite(p.speed) || !std::isfinite(p.evolve))
    throw std::invalid_argument("CurlNoiseField: need scale > 0 and finite speed and evolve");
}

Eigen::Vector3d CurlNoiseField::velocity(const Eigen::Vector3d& x, double t) const {
  // Each component's potential sampled at its own offset; time shifts all three (a shift
  // does not change the curl's divergence, which is zero for any psi).
  const Eigen::Vector3d q = x / params_.scale;
  const double s = params_.evolve * t;
  Eigen::Vector3d g0, g1, g2;
  psi_[0].value(q + Eigen::Vector3d(s, 0, 31.4), g0);
  psi_[1].value(q + Eigen::Vector3d(17.9, s, -7.3), g1);
  psi_[2].value(q + Eigen::Vector3d(-4.1, 53.7, s), g2);
  // curl psi = (dpsi_z/dy - dpsi_y/dz, dpsi_x/dz - dpsi_z/dx, dpsi_y/dx - dpsi_x/dy).
  const Eigen::Vector3d curl(g2.y() - g1.z(), g0.z() - g2.x(), g1.x() - g0.y());
  return params_.speed * curl;
}

CurlNoiseForce::CurlNoiseForce(const CurlNoiseParams& params, double drag)
    : field(params), k(drag) {
  if (!(k >= 0) || !std::isfinite(k))
    throw std::invalid_argument("CurlNoiseForce: drag k must be finite and >= 0");
}

void CurlNoiseForce::accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                const Eigen::Matrix3Xd& v, double t, Eigen::Matrix3Xd& f) const {
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    f.col(i) += system.masses()[i] * k * (field.velocity(x.col(i), t) - v.col(i));
}

}  // namespace opensim::sim
