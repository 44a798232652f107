// The benchmark's baselines: the same scenes stepped by hand-written loops over flat
// arrays (x, y, z interleaved per particle), doing the library's arithmetic: RK4 with
// forces re-evaluated at every stage, a = f / m with inverse mass 0 for blocked particles.
#pragma once

#include <vector>

namespace opensim::bench {

struct FlatState {
  std::vector<double> x, v, inverseMass, mass, charge;  // x, v: 3 per particle
  int size() const { return static_cast<int>(inverseMass.size()); }
};

// Damped springs + weight m g + viscosity -k v, as flat arrays.
struct FlatCloth {
  std::vector<int> i, j;
  std::vector<double> rest, ks, kd;
  double gy = -9.0, viscosity = 0.1;
};

class PlainRk4 {
 public:
  // One RK4 step of a cloth (springs, weight, viscosity).
  void stepCloth(FlatState& s, const FlatCloth& cloth, double h);
  // One RK4 step of n charges under pairwise Coulomb.
  void stepCoulomb(FlatState& s, double C, double h);

 private:
  template <class Accel>
  void rk4(FlatState& s, double h, Accel accel);
  std::vector<double> xs_, vs_, a_, sumX_, sumV_;
};

}  // namespace opensim::bench
