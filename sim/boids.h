// Reynolds's boids (1987) as a force: each boid steers by the boids within `radius` (found
// with a NeighbourGrid): separation from those nearer than `separation`, alignment with their
// mean velocity, cohesion towards their centre, and a pull of its speed towards `cruise`.
// All terms are accelerations times the boid's mass. Each boid's sum runs over its neighbours
// in the grid's fixed order, boids split across the task pool: any thread count, same bits.
#pragma once

#include <Eigen/Core>

#include "sim/force.h"
#include "sim/neighbour_grid.h"

namespace opensim::sim {

struct BoidRules {
  double radius = 2.0;      // the neighbourhood a boid sees (length)
  double separation = 0.7;  // nearer than this, push apart (length)
  double separate = 1.5;    // a = w sum (x_i - x_j) separation / d^2 (w: length/s^2)
  double align = 1.0;       // alignment rate (1/s): a = w (mean v_j - v_i)
  double cohere = 0.4;      // cohesion rate (1/s^2): a = w (centre_j - x_i)
  double cruise = 1.0;      // preferred speed (length/s)
  double speedRate = 0.5;   // rate of the pull to cruise speed (1/s)
  // Stay in bounds: beyond `reach` from `home`, a = -homeRate (x - home)(1 - reach / |x - home|)
  // turns a boid back (homeRate 0: none).
  Eigen::Vector3d home = Eigen::Vector3d::Zero();
  double reach = 0;     // length
  double homeRate = 0;  // 1/s^2
};

class BoidsForce : public Force {
 public:
  explicit BoidsForce(const BoidRules& rules);
  BoidRules rules;
  void accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                  double t, Eigen::Matrix3Xd& f) const override;
  std::string name() const override { return "Boids"; }

 private:
  // Scratch rebuilt at each call (accumulate is not reentrant): the grid, and the velocities
  // in its order.
  mutable NeighbourGrid grid_;
  mutable Eigen::Matrix3Xd sortedVelocities_;
};

// The flock's order parameter |sum v_i / |v_i|| / n: 1 when every boid flies the same way,
// about 1/sqrt(n) for random headings.
double flockOrder(const Eigen::Matrix3Xd& v);

}  // namespace opensim::sim
