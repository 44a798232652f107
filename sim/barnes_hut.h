// Barnes-Hut (1986) for the inverse-square pair forces: an octree over the particles, each
// cell summarised by its total source (mass or charge) at its centre; a cell of side s seen
// from distance d with s / d < theta acts as that one point (the monopole), nearer cells are
// opened. O(n log n) instead of the C(n, 2) pairs; theta = 0 opens everything (the direct
// sum, in another order). Each target walks the tree alone, targets split across the task
// pool: any thread count, same bits. No Newton's third law: momentum is conserved only to
// the approximation's error (the scaling bench reports it against the O(n^2) sum).
// For charges of both signs the centre of |q| is used; the monopole is then cruder.
#pragma once

#include <vector>

#include "sim/force.h"

namespace opensim::sim {

class BarnesHutForce : public Force {
 public:
  enum class Law { Gravitation, Coulomb };  // -G m_i m_j or C q_i q_j, over r^2
  BarnesHutForce(Law law, double constant, double theta, double softening = 0);
  Law law;
  double constant, theta, softening;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::string name() const override {
    return law == Law::Coulomb ? "BarnesHutCoulomb" : "BarnesHutGravitation";
  }

 private:
  struct Node {
    Eigen::Vector3d centre;  // of the cube
    double half;             // half its side
    Eigen::Vector3d at;      // centre of |source|
    double source = 0;       // total source
    int child[8];            // -1: none
    int first, count;        // its particles in order_
  };
  int build(const Eigen::Matrix3Xd& x, const double* s, const Eigen::Vector3d& centre, double half,
            int first, int count, int depth) const;
  mutable std::vector<Node> nodes_;  // scratch: accumulate is not reentrant
  mutable std::vector<int> order_;
};

}  // namespace opensim::sim
