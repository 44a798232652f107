#include "analysis/springs.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include "sim/forces.h"
#include "sim/mesh.h"
#include "sim/spring_system.h"

namespace opensim::analysis {

Eigen::Vector2d Oscillator::exact(double t, double x0, double v0) const {
  if (!(zeta >= 0.0 && zeta < 1.0))
    throw std::invalid_argument("Oscillator: zeta must be in [0, 1)");
  const double wd = omega * std::sqrt(1.0 - zeta * zeta), decay = zeta * omega;
  const double A = x0, B = (v0 + decay * x0) / wd;
  const double e = std::exp(-decay * t), c = std::cos(wd * t), s = std::sin(wd * t);
  const double x = e * (A * c + B * s);
  return {x, -decay * x + e * wd * (-A * s + B * c)};
}

sim::Simulation oscillatorScene(const Oscillator& o, sim::Integrator method, double x0, double v0) {
  sim::Simulation sim(method);
  sim.particles().add(Eigen::Vector3d::Zero());
  sim.particles().block(kAnchor);
  sim.particles().add({x0, 0.0, 0.0}, {v0, 0.0, 0.0});
  sim::SpringList springs;
  springs.add(kAnchor, kBob, 0.0, o.omega * o.omega, 0.0);
  sim.forces().add<sim::SpringForce>(springs);
  if (o.zeta > 0.0) sim.forces().add<sim::Viscosity>(2.0 * o.zeta * o.omega);
  return sim;
}

Eigen::Matrix2d measuredStepMatrix(sim::Integrator method, double zeta, double omegaH) {
  // Images of s1 = (1, 0) and s2 = (1, 1): both start away from the anchor, where the
  // spring has a direction; A e2 = A s2 - A s1 by linearity.
  const auto image = [&](double x0, double v0) {
    sim::Simulation sim = oscillatorScene({1.0, zeta}, method, x0, v0);
    sim.solver().setAdaptive(false);
    sim.step(omegaH);
    return Eigen::Vector2d(sim.particles().position(kBob).x(), sim.particles().velocity(kBob).x());
  };
  const Eigen::Vector2d a1 = image(1.0, 0.0), a2 = image(1.0, 1.0);
  Eigen::Matrix2d m;
  m.col(0) = a1;
  m.col(1) = a2 - a1;
  return m;
}

double spectralRadius(const Eigen::Matrix2d& m) {
  const double tr = m.trace(), det = m.determinant();
  const double disc = tr * tr - 4.0 * det;
  if (disc < 0.0) return std::sqrt(det);  // a complex pair, |lambda|^2 = det
  const double root = std::sqrt(disc);
  return std::max(std::abs(0.5 * (tr + root)), std::abs(0.5 * (tr - root)));
}

double theoreticalAmplification(sim::Integrator method, double zeta, double omegaH) {
  using C = std::complex<double>;
  const double h = omegaH, c = 2.0 * zeta;  // omega = 1
  const C z = h * C(-zeta, std::sqrt(1.0 - zeta * zeta));
  const auto taylor = [&](int degree) {
    C sum = 1.0, term = 1.0;
    for (int k = 1; k <= degree; ++k) sum += (term *= z / double(k));
    return sum;
  };
  Eigen::Matrix2d m;
  switch (method) {
    case sim::Integrator::Euler:
      return std::abs(taylor(1));
    case sim::Integrator::Heun:
    case sim::Integrator::Midpoint:
      return std::abs(taylor(2));
    case sim::Integrator::RK4:
      return std::abs(taylor(4));
    case sim::Integrator::Dopri5:
      return std::abs(taylor(5) + std::pow(z, 6) / 600.0);
    case sim::Integrator::ImplicitEuler:
      return std::abs(1.0 / (1.0 - z));
    case sim::Integrator::SymplecticEuler:
      // v1 = v + h a(x, v); x1 = x + h v1, with a = -x - c v
      m << 1.0 - h * h, h * (1.0 - c * h), -h, 1.0 - c * h;
      return spectralRadius(m);
    case sim::Integrator::VelocityVerlet:
      // x1 = x + h v + h^2/2 a0; a1 = a(x1, v + h a0); v1 = v + h/2 (a0 + a1)
      m << 1.0 - 0.5 * h * h, h - 0.5 * c * h * h, 0.5 * h * (-2.0 + 0.5 * h * h + c * h),
          1.0 + 0.5 * h * (-2.0 * c - h + 0.5 * c * h * h + c * c * h);
      return spectralRadius(m);
  }
  return 0.0;
}

double stabilityLimit(const std::function<double(double)>& amplification, double maxOmegaH,
                      double probe, double scanStep, double slack) {
  const auto bounded = [&](double y) { return amplification(y) <= 1.0 + slack; };
  if (!bounded(probe)) return 0.0;
  double lo = probe;
  for (double y = probe + scanStep; y <= maxOmegaH; y += scanStep) {
    if (!bounded(y)) {
      double hi = y;
      for (int k = 0; k < 60 && hi - lo > 1e-12 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (bounded(mid) ? lo : hi) = mid;
      }
      return lo;
    }
    lo = y;
  }
  return maxOmegaH;
}

SpringScene ropeScene(double ks, sim::Integrator method) {
  SpringScene s{sim::Simulation(method), {}, 190.0};
  auto& ps = s.sim.particles();
  for (int i = 0; i < 20; ++i) ps.add({0.0, 100.0, 10.0 * i});
  for (int i = 0; i + 1 < 20; ++i) s.springs.add(i, i + 1, 10.0, ks, 2.0);
  s.sim.forces().add<sim::SpringForce>(s.springs);
  s.sim.forces().add<sim::Weight>(Eigen::Vector3d(0, -9, 0));
  ps.block(0);
  return s;
}

SpringScene clothScene(double ks, sim::Integrator method) {
  SpringScene s{sim::Simulation(method), {}, 100.0};
  sim::Mesh grid = sim::gridMesh(16, 16, 100.0 / 15.0);
  grid.transform(Eigen::Affine3d(Eigen::Translation3d(-50.0, 0.0, -50.0)));
  sim::addParticlesFromMesh(s.sim.particles(), grid, 1.0);
  s.springs = sim::springsFromMesh(grid, sim::RestLength::edgeLength(), ks, 2.0);
  s.sim.forces().add<sim::SpringForce>(s.springs);
  s.sim.forces().add<sim::Weight>(Eigen::Vector3d(0, -9, 0));
  s.sim.forces().add<sim::Viscosity>(0.1);
  for (int i = 1; i < 15; ++i) s.sim.particles().block(i);
  return s;
}

double maxStrain(const sim::ParticleSystem& system, const sim::SpringList& springs) {
  double worst = 0.0;
  for (const sim::Spring& s : springs.springs()) {
    const double length = (system.position(s.j) - system.position(s.i)).norm();
    const double strain = std::abs(length - s.rest) / s.rest;
    if (!std::isfinite(strain)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, strain);
  }
  return worst;
}

}  // namespace opensim::analysis
