// Orbit hard cases with exact answers: the Kepler ellipse, the Arenstorf orbit of the
// restricted three-body problem, and Rutherford (Coulomb) scattering.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "sim/force.h"
#include "sim/integrator.h"
#include "sim/simulation.h"

namespace opensim::analysis {

struct PhasePoint {
  Eigen::Vector3d x, v;
};

// ---- Kepler: a unit-mass planet about a blocked unit-mass sun at the origin, G = GM, so the
// planet's acceleration is -GM x / |x|^3. Starts at the pericentre on +x, moving along +y.
struct KeplerOrbit {
  double eccentricity = 0.9;
  double semiMajorAxis = 1.0;
  double GM = 1.0;
  double period() const;           // 2 pi sqrt(a^3 / GM)
  double energy() const;           // -GM / (2a), per unit mass
  double angularMomentum() const;  // sqrt(GM a (1 - e^2)), per unit mass, along +z
  PhasePoint initial() const;
  PhasePoint exact(double t) const;  // Kepler's equation E - e sin E = 2 pi t / T, by Newton
};
constexpr int kSun = 0, kPlanet = 1;
sim::Simulation keplerScene(const KeplerOrbit& orbit, sim::Integrator method);
// The plain-ODE form, y = (x, y, vx, vy).
sim::OdeRhs keplerRhs(double GM);
// The formula keplerRhs wraps: dy = (vx, vy, -GM x / |x|^3) for y = (x, y, vx, vy), for any
// indexable state (Eigen vectors, odeint's std::array and std::vector), so our solvers and
// the Boost.Odeint peer integrate exactly the same right-hand side.
template <class State>
inline void keplerDerivative(double GM, const State& y, State& dy) {
  const double r2 = y[0] * y[0] + y[1] * y[1];
  const double s = -GM / (r2 * std::sqrt(r2));
  dy[0] = y[2];
  dy[1] = y[3];
  dy[2] = s * y[0];
  dy[3] = s * y[1];
}
Eigen::VectorXd keplerOdeState(const PhasePoint& p);
// Per unit mass, of particle kPlanet of a keplerScene.
double orbitalEnergy(const sim::Simulation& sim, const KeplerOrbit& orbit);
double angularMomentum(const sim::Simulation& sim);

// ---- Arenstorf (Hairer, Norsett & Wanner I, II.0): the restricted three-body problem in the
// frame rotating with the Earth (mass 1 - mu) and the Moon (mu); the orbit returns to its
// start after one period.
struct ArenstorfOrbit {
  static constexpr double mu = 0.012277471;
  static constexpr double period = 17.0652165601579625588917206249;
  static Eigen::VectorXd initial();  // (x, y, vx, vy) = (0.994, 0, 0, -2.0015851063790825...)
};
sim::OdeRhs arenstorfRhs();
// The same as a force on unit-mass particles in the z = 0 plane: gravity of both bodies,
// centrifugal x and Coriolis -2 z x v. No analytic Jacobian (implicit Euler differentiates it
// numerically).
class ArenstorfForce : public sim::Force {
 public:
  void accumulate(const sim::ParticleSystem& system, const Eigen::Matrix3Xd& x,
                  const Eigen::Matrix3Xd& v, double t, Eigen::Matrix3Xd& f) const override;
  std::string name() const override { return "ArenstorfForce"; }
};
sim::Simulation arenstorfScene(sim::Integrator method);

// ---- Rutherford: a unit-mass charge q = 1 fired at speed `speed` with impact parameter b
// from `startDistance` at a blocked charge q = 1 at the origin, Coulomb constant C
// (repulsive, kappa = C q1 q2 / m). The deflection is measured between the asymptotes of
// the initial and the final state (exact for Coulomb motion, from the Laplace-Runge-Lenz
// vector), so a finite start and end distance adds no error.
struct RutherfordShot {
  double C = 200.0;
  double speed = 50.0;
  double impactParameter = 0.1;
  double startDistance = 10.0;
  double duration() const { return 2.0 * startDistance / speed; }
  PhasePoint initial() const;
  // 2 atan(kappa / (v_inf^2 b)), v_inf and b from the initial state's energy and angular
  // momentum.
  double exactAngle() const;
  double closestApproach() const;
};
constexpr int kNucleus = 0, kProjectile = 1;
sim::Simulation rutherfordScene(const RutherfordShot& shot, sim::Integrator method);
// The angle between the incoming asymptote of `before` and the outgoing one of `after`,
// for motion under x'' = kappa x / |x|^3.
double deflectionAngle(const PhasePoint& before, const PhasePoint& after, double kappa);

}  // namespace opensim::analysis
