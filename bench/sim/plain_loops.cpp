#include "bench/sim/plain_loops.h"

#include <cmath>
#include <cstddef>

namespace opensim::bench {
namespace {

void clothAccelerations(const FlatState& s, const FlatCloth& c, const double* x, const double* v,
                        double* a) {
  const int n = s.size();
  for (int p = 0; p < n; ++p) {  // weight and viscosity
    a[3 * p] = -c.viscosity * v[3 * p];
    a[3 * p + 1] = s.mass[p] * c.gy - c.viscosity * v[3 * p + 1];
    a[3 * p + 2] = -c.viscosity * v[3 * p + 2];
  }
  const size_t springs = c.i.size();
  for (size_t k = 0; k < springs; ++k) {
    const int i = c.i[k], j = c.j[k];
    const double lx = x[3 * j] - x[3 * i], ly = x[3 * j + 1] - x[3 * i + 1],
                 lz = x[3 * j + 2] - x[3 * i + 2];
    const double length = std::sqrt(lx * lx + ly * ly + lz * lz);
    if (length == 0.0) continue;
    const double inv = 1.0 / length;
    const double ux = lx * inv, uy = ly * inv, uz = lz * inv;
    const double closing = (v[3 * j] - v[3 * i]) * ux + (v[3 * j + 1] - v[3 * i + 1]) * uy +
                           (v[3 * j + 2] - v[3 * i + 2]) * uz;
    const double m = c.ks[k] * (length - c.rest[k]) + c.kd[k] * closing;
    a[3 * j] -= m * ux;
    a[3 * j + 1] -= m * uy;
    a[3 * j + 2] -= m * uz;
    a[3 * i] += m * ux;
    a[3 * i + 1] += m * uy;
    a[3 * i + 2] += m * uz;
  }
  for (int p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d) a[3 * p + d] *= s.inverseMass[p];
}

void coulombAccelerations(const FlatState& s, double C, const double* x, double* a) {
  const int n = s.size();
  for (int k = 0; k < 3 * n; ++k) a[k] = 0.0;
  for (int i = 0; i < n; ++i) {
    const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
    double fx = 0, fy = 0, fz = 0;
    for (int j = i + 1; j < n; ++j) {
      const double dx = x[3 * j] - xi, dy = x[3 * j + 1] - yi, dz = x[3 * j + 2] - zi;
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double q = C * s.charge[i] * s.charge[j] / (r2 * std::sqrt(r2));
      a[3 * j] += q * dx;
      a[3 * j + 1] += q * dy;
      a[3 * j + 2] += q * dz;
      fx -= q * dx;
      fy -= q * dy;
      fz -= q * dz;
    }
    a[3 * i] += fx;
    a[3 * i + 1] += fy;
    a[3 * i + 2] += fz;
  }
  for (int p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d) a[3 * p + d] *= s.inverseMass[p];
}

}  // namespace

template <class Accel>
void PlainRk4::rk4(FlatState& s, double h, Accel accel) {
  const size_t m = s.x.size();
  xs_.resize(m);
  vs_.resize(m);
  a_.resize(m);
  sumX_.resize(m);
  sumV_.resize(m);
  double* x = s.x.data();
  double* v = s.v.data();
  accel(x, v, a_.data());
  for (size_t k = 0; k < m; ++k) {
    sumX_[k] = v[k];
    sumV_[k] = a_[k];
    xs_[k] = x[k] + 0.5 * h * v[k];
    vs_[k] = v[k] + 0.5 * h * a_[k];
  }
  accel(xs_.data(), vs_.data(), a_.data());
  for (size_t k = 0; k < m; ++k) {
    sumX_[k] += 2.0 * vs_[k];
    sumV_[k] += 2.0 * a_[k];
    xs_[k] = x[k] + 0.5 * h * vs_[k];
    vs_[k] = v[k] + 0.5 * h * a_[k];
  }
  accel(xs_.data(), vs_.data(), a_.data());
  for (size_t k = 0; k < m; ++k) {
    sumX_[k] += 2.0 * vs_[k];
    sumV_[k] += 2.0 * a_[k];
    xs_[k] = x[k] + h * vs_[k];
    vs_[k] = v[k] + h * a_[k];
  }
  accel(xs_.data(), vs_.data(), a_.data());
  for (size_t k = 0; k < m; ++k) {
    x[k] += h / 6.0 * (sumX_[k] + vs_[k]);
    v[k] += h / 6.0 * (sumV_[k] + a_[k]);
  }
}

void PlainRk4::stepCloth(FlatState& s, const FlatCloth& cloth, double h) {
  rk4(s, h,
      [&](const double* x, const double* v, double* a) { clothAccelerations(s, cloth, x, v, a); });
}

void PlainRk4::stepCoulomb(FlatState& s, double C, double h) {
  rk4(s, h, [&](const double* x, const double*, double* a) { coulombAccelerations(s, C, x, a); });
}

}  // namespace opensim::bench
