#include "analysis/orbits.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/forces.h"

namespace opensim::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

// Outgoing (sign = +1) or incoming (-1) asymptote direction of the orbit through p under
// x'' = -mu x / |x|^3 (mu = -kappa for a repulsion). With h = x cross v, A = v cross h -
// mu x/|x| (conserved) and J w = w cross h/|h|: at t -> +inf, A = (a J - mu) w_out, at
// t -> -inf, A = (a J + mu) w_in, a = v_inf |h|; and (a J -+ mu)^-1 = -(a J +- mu)/(a^2 + mu^2).
Eigen::Vector3d asymptote(const PhasePoint& p, double mu, int sign) {
  const Eigen::Vector3d h = p.x.cross(p.v);
  const double energy = 0.5 * p.v.squaredNorm() - mu / p.x.norm();
  if (!(energy > 0.0) || h.norm() == 0.0)
    throw std::invalid_argument("deflectionAngle: the orbit is not a hyperbola (energy " +
                                std::to_string(energy) + ", angular momentum " +
                                std::to_string(h.norm()) + ")");
  const Eigen::Vector3d hHat = h.normalized();
  const Eigen::Vector3d A = p.v.cross(h) - mu * p.x.normalized();
  const double a = std::sqrt(2.0 * energy) * h.norm();
  const Eigen::Vector3d JA = A.cross(hHat);
  const Eigen::Vector3d w =
      sign > 0 ? Eigen::Vector3d(-(a * JA + mu * A)) : Eigen::Vector3d(mu * A - a * JA);
  return w.normalized();
}

}  // namespace

// ---- Kepler

double KeplerOrbit::period() const {
  return 2.0 * kPi * std::sqrt(std::pow(semiMajorAxis, 3) / GM);
}
double KeplerOrbit::energy() const {
  return -GM / (2.0 * semiMajorAxis);
}
double KeplerOrbit::angularMomentum() const {
  return std::sqrt(GM * semiMajorAxis * (1.0 - eccentricity * eccentricity));
}

PhasePoint KeplerOrbit::initial() const {
  return exact(0.0);
}

PhasePoint KeplerOrbit::exact(double t) const {
  const double e = eccentricity, a = semiMajorAxis;
  const double n = 2.0 * kPi / period();
  const double M = std::remainder(n * t, 2.0 * kPi);  // mean anomaly in [-pi, pi]
  // Newton on E - e sin E = M from E = pi sign(M) (or M), convergent for every e < 1.
  double E = e > 0.8 ? (M < 0 ? -kPi : kPi) : M;
  for (int k = 0; k < 60; ++k) {
    const double dE = (E - e * std::sin(E) - M) / (1.0 - e * std::cos(E));
    E -= dE;
    if (std::abs(dE) < 1e-16) break;
  }
  const double b = a * std::sqrt(1.0 - e * e);
  const double Edot = n / (1.0 - e * std::cos(E));
  return {{a * (std::cos(E) - e), b * std::sin(E), 0.0},
          {-a * std::sin(E) * Edot, b * std::cos(E) * Edot, 0.0}};
}

sim::Simulation keplerScene(const KeplerOrbit& orbit, sim::Integrator method) {
  sim::Simulation sim(method);
  const PhasePoint p = orbit.initial();
  sim.particles().add(Eigen::Vector3d::Zero());
  sim.particles().block(kSun);
  sim.particles().add(p.x, p.v);
  sim.forces().add<sim::PairwiseGravitation>(orbit.GM);
  return sim;
}

sim::OdeRhs keplerRhs(double GM) {
  return
      [GM](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { keplerDerivative(GM, y, dy); };
}

Eigen::VectorXd keplerOdeState(const PhasePoint& p) {
  Eigen::VectorXd y(4);
  y << p.x.x(), p.x.y(), p.v.x(), p.v.y();
  return y;
}

double orbitalEnergy(const sim::Simulation& sim, const KeplerOrbit& orbit) {
  const auto& s = sim.particles();
  return 0.5 * s.velocity(kPlanet).squaredNorm() -
         orbit.GM / (s.position(kPlanet) - s.position(kSun)).norm();
}

double angularMomentum(const sim::Simulation& sim) {
  const auto& s = sim.particles();
  return s.position(kPlanet).cross(s.velocity(kPlanet)).z();
}

// ---- Arenstorf

Eigen::VectorXd ArenstorfOrbit::initial() {
  Eigen::VectorXd y(4);
  y << 0.994, 0.0, 0.0, -2.00158510637908252240537862224;
  return y;
}

namespace {
// The acceleration in the rotating frame at (x, y) moving with (vx, vy).
Eigen::Vector2d arenstorfAcceleration(double x, double y, double vx, double vy) {
  const double mu = ArenstorfOrbit::mu, earth = 1.0 - mu;
  const double d1 = std::pow((x + mu) * (x + mu) + y * y, 1.5);
  const double d2 = std::pow((x - earth) * (x - earth) + y * y, 1.5);
  return {x + 2.0 * vy - earth * (x + mu) / d1 - mu * (x - earth) / d2,
          y - 2.0 * vx - earth * y / d1 - mu * y / d2};
}
}  // namespace

sim::OdeRhs arenstorfRhs() {
  return [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    const Eigen::Vector2d a = arenstorfAcceleration(y[0], y[1], y[2], y[3]);
    dy << y[2], y[3], a.x(), a.y();
  };
}

void ArenstorfForce::accumulate(const sim::ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                const Eigen::Matrix3Xd& v, double, Eigen::Matrix3Xd& f) const {
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector2d a = arenstorfAcceleration(x(0, i), x(1, i), v(0, i), v(1, i));
    f.col(i).head<2>() += system.mass(int(i)) * a;
  }
}

sim::Simulation arenstorfScene(sim::Integrator method) {
  sim::Simulation sim(method);
  const Eigen::VectorXd y = ArenstorfOrbit::initial();
  sim.particles().add({y[0], y[1], 0.0}, {y[2], y[3], 0.0});
  sim.forces().add<ArenstorfForce>();
  return sim;
}

// ---- Rutherford

PhasePoint RutherfordShot::initial() const {
  return {{-startDistance, impactParameter, 0.0}, {speed, 0.0, 0.0}};
}

double RutherfordShot::exactAngle() const {
  const PhasePoint p = initial();
  const double energy = 0.5 * p.v.squaredNorm() + C / p.x.norm();
  const double h = p.x.cross(p.v).norm();
  // tan(theta/2) = kappa / (v_inf^2 b) = kappa / (v_inf h)
  return 2.0 * std::atan(C / (std::sqrt(2.0 * energy) * h));
}

double RutherfordShot::closestApproach() const {
  const PhasePoint p = initial();
  const double v2 = 2.0 * (0.5 * p.v.squaredNorm() + C / p.x.norm());
  const double b = p.x.cross(p.v).norm() / std::sqrt(v2);
  return (C + std::sqrt(C * C + b * b * v2 * v2)) / v2;  // v^2 r^2 - 2 kappa r - b^2 v^2 = 0
}

sim::Simulation rutherfordScene(const RutherfordShot& shot, sim::Integrator method) {
  sim::Simulation sim(method);
  const PhasePoint p = shot.initial();
  sim.particles().add(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0, 1.0);
  sim.particles().block(kNucleus);
  sim.particles().add(p.x, p.v, 1.0, 1.0);
  sim.forces().add<sim::PairwiseCoulomb>(shot.C);
  return sim;
}

double deflectionAngle(const PhasePoint& before, const PhasePoint& after, double kappa) {
  const Eigen::Vector3d in = asymptote(before, -kappa, -1);
  const Eigen::Vector3d out = asymptote(after, -kappa, +1);
  return std::atan2(in.cross(out).norm(), in.dot(out));
}

}  // namespace opensim::analysis
