// Collisions with planes and triangles (thesis 3.6, SPEC 2.5), with the corrected damped
// velocity v = v' - (1 + alpha)(v'.n) n (SPEC 5, item 4). A collider sees each particle's
// step as the segment from its position before the step to its position after.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "sim/particle_system.h"

namespace opensim::sim {

// n.x = k with n a unit vector (normalised by the constructor). The positive side
// (n.x > k) is "outside".
struct Plane {
  Eigen::Vector3d n;
  double k;
  // Throws std::invalid_argument for a zero or non-finite normal or a non-finite k.
  Plane(const Eigen::Vector3d& normal, double offset);
  static Plane throughPoint(const Eigen::Vector3d& normal, const Eigen::Vector3d& point);
  double signedDistance(const Eigen::Vector3d& x) const { return n.dot(x) - k; }
};

// Where a step's segment x0 -> x1 meets a plane: t in [0, 1] and x_c = x0 + t (x1 - x0).
struct SegmentHit {
  double t;
  Eigen::Vector3d point;
};

// The segment crosses or reaches the plane from its positive side: d0 >= 0 >= d1 with
// d0 > d1 (so a step ending exactly on the plane hits with t = 1, while motion parallel to
// the plane, on it or not, and motion away from it never hit).
std::optional<SegmentHit> intersectSegment(const Plane& plane, const Eigen::Vector3d& x0,
                                           const Eigen::Vector3d& x1);

// The responses to a collision, from the end-of-step values (x', v') without collision.
struct State {
  Eigen::Vector3d x, v;
};
// Elastic: x = x' - 2[(x'.n) - k] n, v = v' - 2 (v'.n) n.
State reflectElastic(const Plane& plane, const Eigen::Vector3d& xAfter,
                     const Eigen::Vector3d& vAfter);
// Damped in the normal with restitution alpha in [0, 1] (1 elastic, 0 stops on the plane):
// x = x' - (1 + alpha)[(x'.n) - k] n, v = v' - (1 + alpha)(v'.n) n.
State reflectDamped(const Plane& plane, const Eigen::Vector3d& xAfter,
                    const Eigen::Vector3d& vAfter, double alpha);

class Triangle {
 public:
  // Throws std::invalid_argument when the corners are not finite or (nearly) collinear:
  // area <= 1e-12 * (longest edge)^2.
  Triangle(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3);
  const Eigen::Vector3d& p1() const { return p1_; }
  const Eigen::Vector3d& p2() const { return p2_; }
  const Eigen::Vector3d& p3() const { return p3_; }
  // The supporting plane, n = (p2 - p1) x (p3 - p1) normalised.
  const Plane& plane() const { return plane_; }
  double area() const { return area_; }

  // Robust inside test on the projection of p into the plane: edge functions, each the
  // signed distance of p from an edge line. Inside when all >= -tolerance (a distance).
  bool contains(const Eigen::Vector3d& p, double tolerance = 0.0) const;
  // Barycentric coordinates (l1, l2, l3) of p's projection, summing to 1.
  Eigen::Vector3d barycentric(const Eigen::Vector3d& p) const;
  // The thesis's test, kept as a reference: |A(p,p1,p2) + A(p,p2,p3) + A(p,p3,p1) - A| <=
  // tolerance (an AREA, absolute; the demo passes 0.01), A(p,q,r) = |(p-q) x (q-r)|/2.
  bool containsByArea(const Eigen::Vector3d& p, double tolerance) const;

 private:
  Eigen::Vector3d p1_, p2_, p3_;
  Plane plane_;
  double area_;
  // Inward edge normals in the plane, unit length, and each edge's offset.
  Eigen::Vector3d edgeNormal_[3];
  double edgeOffset_[3];
};

// Segment against a triangle, from either side (a thin two-sided surface); the returned
// hit's point lies inside the triangle within `tolerance` (a distance).
std::optional<SegmentHit> intersectSegment(const Triangle& triangle, const Eigen::Vector3d& x0,
                                           const Eigen::Vector3d& x1, double tolerance = 0.0);

// Applied to one particle after an integrator step. x0, v0: the state before the step;
// x, v: after it, corrected in place. Returns true when it responded.
class Collider {
 public:
  virtual ~Collider() = default;
  virtual bool collide(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, Eigen::Vector3d& x,
                       Eigen::Vector3d& v) const = 0;
};

// Resting contact: a bounce too slow for the step to resolve, |v'.n| <= c(alpha) g_n h
// with g_n h = -(v'.n - v0.n) the normal speed the step's own acceleration added, ends ON
// the surface with its normal velocity removed, so bounces die out and a particle resting
// on a plane under gravity neither jitters nor sinks. c = min(2.5 / (1 - alpha), 25), and
// 1 for alpha = 1 (the reasoning is in collision.cpp). Tangential velocity is kept (no
// friction). A step ending on the surface with a velocity into it responds too.

// One-sided: particles coming from the positive side bounce; alpha = restitution.
class PlaneCollider : public Collider {
 public:
  // Throws std::invalid_argument for alpha outside [0, 1].
  PlaneCollider(const Plane& plane, double alpha = 1.0);
  Plane plane;
  double alpha;
  bool collide(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, Eigen::Vector3d& x,
               Eigen::Vector3d& v) const override;
};

// Two-sided; the response is the plane's, seen from the side the particle came from.
class TriangleCollider : public Collider {
 public:
  enum class InsideTest { EdgeFunctions, ThesisArea };
  TriangleCollider(const Triangle& triangle, double alpha = 1.0, double tolerance = 0.0,
                   InsideTest test = InsideTest::EdgeFunctions);
  Triangle triangle;
  double alpha;
  double tolerance;  // a distance for EdgeFunctions, an area for ThesisArea
  InsideTest test;
  bool collide(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, Eigen::Vector3d& x,
               Eigen::Vector3d& v) const override;
};

// The colliders of a scene, applied in order to every free particle after each step.
class ColliderList {
 public:
  template <class C, class... Args>
  C& add(Args&&... args) {
    auto collider = std::make_shared<C>(std::forward<Args>(args)...);
    C& ref = *collider;
    colliders_.push_back(std::move(collider));
    return ref;
  }
  int size() const { return static_cast<int>(colliders_.size()); }
  bool empty() const { return colliders_.empty(); }
  // xBefore, vBefore: every particle's state before the step. Returns how many
  // responses happened.
  int apply(ParticleSystem& system, const Eigen::Matrix3Xd& xBefore,
            const Eigen::Matrix3Xd& vBefore) const;

 private:
  std::vector<std::shared_ptr<Collider>> colliders_;
};

}  // namespace opensim::sim
