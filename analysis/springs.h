// Spring hard cases: the undamped and damped oscillator with their exact solutions, the
// stability limit of every method on it (measured from the integrator and derived from its
// stability polynomial), and the thesis's rope and cloth made stiff.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "sim/integrator.h"
#include "sim/simulation.h"
#include "sim/spring.h"

namespace opensim::analysis {

// x'' + 2 zeta omega x' + omega^2 x = 0 per axis (unit mass), underdamped (zeta < 1).
struct Oscillator {
  double omega = 1.0;
  double zeta = 0.0;
  // Exact (x, v) at time t from (x0, v0).
  Eigen::Vector2d exact(double t, double x0, double v0) const;
};
// A zero-rest-length spring from a blocked anchor at the origin to particle 1 (its force,
// -ks x, is linear in 3-D) plus viscosity 2 zeta omega for the damping (linear too); the
// particle starts at (x0, 0, 0) with velocity (v0, 0, 0).
constexpr int kAnchor = 0, kBob = 1;
sim::Simulation oscillatorScene(const Oscillator& o, sim::Integrator method, double x0, double v0);

// ---- Stability on the oscillator, as a function of y = omega h.
// The one-step map of `method` on the oscillator (omega = 1, h = y) in (x, v), measured by
// stepping oscillatorScene from two states (the methods are linear on a linear problem; the
// adaptive method is taken at its fixed step).
Eigen::Matrix2d measuredStepMatrix(sim::Integrator method, double zeta, double omegaH);
// Spectral radius of a one-step map.
double spectralRadius(const Eigen::Matrix2d& m);
// The same radius from theory: |R(z)| at z = omega h (-zeta +- i sqrt(1 - zeta^2)) for the
// Runge-Kutta methods (R the stability polynomial: 1 + z for Euler, 1 + z + z^2/2 for both
// RK2s, the degree-4 Taylor polynomial for RK4, that plus z^6/600 for Dopri5, 1/(1 - z) for
// implicit Euler), and the hand-derived 2 x 2 step matrices of symplectic Euler and
// velocity Verlet.
double theoreticalAmplification(sim::Integrator method, double zeta, double omegaH);
// The largest omega h up to `maxOmegaH` with amplification <= 1 + slack on all of
// (probe, omega h]: scanned in steps of `scanStep` from `probe`, then bisected. 0 when the
// method is already unstable at `probe` (it grows for any step), maxOmegaH when never.
double stabilityLimit(const std::function<double(double omegaH)>& amplification,
                      double maxOmegaH = 10.0, double probe = 0.01, double scanStep = 1e-3,
                      double slack = 1e-12);

// ---- Stiff springs: the thesis's rope (5.1.3: 20 particles at (0, 100, 10 i), 19 springs of
// rest length 10, damping 2, gravity (0, -9, 0), particle 0 blocked) with stiffness ks, and
// its cloth (5.2.5: a 16 x 16 grid of spacing 100/15, springs on every edge, damping 2,
// gravity, viscosity 0.1, particles 1..14 blocked) with stiffness ks.
struct SpringScene {
  sim::Simulation sim;
  sim::SpringList springs;
  double size = 0.0;  // the rope's length, the cloth's width: the scale of position errors
};
SpringScene ropeScene(double ks, sim::Integrator method);
SpringScene clothScene(double ks, sim::Integrator method);
// max over springs of | |x_j - x_i| - r | / r.
double maxStrain(const sim::ParticleSystem& system, const sim::SpringList& springs);

}  // namespace opensim::analysis
