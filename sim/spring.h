// Damped springs between particle pairs (thesis 3.4.5, SPEC 2.3), kept as a flat list so
// that evaluating every spring is one loop.
#pragma once

#include <vector>

namespace opensim::sim {

struct Spring {
  int i = 0, j = 0;   // particle indices, i != j
  double rest = 0.0;  // rest length r >= 0
  double ks = 0.0;    // stiffness >= 0
  double kd = 0.0;    // damping along the spring >= 0
};

class SpringList {
 public:
  // Appends a spring and returns its index. Throws std::invalid_argument for i == j (a
  // spring joining a particle to itself), a negative index, or a negative or non-finite
  // rest length, stiffness or damping.
  int add(int i, int j, double rest, double ks, double kd);
  // Thesis's setConstants(rest, ks, kd) for every spring.
  void setConstants(double rest, double ks, double kd);

  int size() const { return static_cast<int>(springs_.size()); }
  bool empty() const { return springs_.empty(); }
  const Spring& operator[](int s) const { return springs_[s]; }
  const std::vector<Spring>& springs() const { return springs_; }
  // Edit one spring's constants (indices stay fixed); validated like add().
  void set(int s, double rest, double ks, double kd);

 private:
  std::vector<Spring> springs_;
};

}  // namespace opensim::sim
