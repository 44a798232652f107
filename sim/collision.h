// Collisions with planes, triangles and meshes (thesis 3.6, SPEC 2.5), with the corrected
// damped velocity v = v' - (1 + alpha)(v'.n) n (SPEC 5, item 4), applied at the moment of
// impact found on the particle's path over the step (StepPath), not at its end.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "sim/mesh.h"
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

// A particle's path over one step, t in [0, h]: the cubic x(t) = c0 + c1 t + c2 t^2 + c3 t^3
// through the step's end positions with the path's velocities there (Hermite), so it is
// exact for constant acceleration and third order otherwise.
struct StepPath {
  Eigen::Vector3d c[4];
  double h;
  static StepPath hermite(const Eigen::Vector3d& x0, const Eigen::Vector3d& u0,
                          const Eigen::Vector3d& x1, const Eigen::Vector3d& u1, double h);
  Eigen::Vector3d position(double t) const { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); }
  Eigen::Vector3d velocity(double t) const { return c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]); }
  Eigen::Vector3d acceleration(double t) const { return 2.0 * c[2] + 6.0 * t * c[3]; }
  // A velocity change dv at time t: from t on the path moves dv (s - t) further.
  void kick(double t, const Eigen::Vector3d& dv);
  // Keeps the path in `plane` (its normal motion removed): a resting contact from now on.
  void constrain(const Plane& plane);
};

// Where a path enters a collider: the time and the surface there, oriented so that the
// particle came from its positive side.
struct SurfaceHit {
  double t;
  Plane surface;
};

// One response: which particle, which collider (its index in the list), when (from the
// step's start), where, the normal speeds into and out of the surface, and whether it
// became a resting contact.
struct Contact {
  int particle, collider;
  double time;
  Eigen::Vector3d point, normal;
  double speedIn, speedOut;
  bool resting;
};

// A surface particles bounce off: alpha is the restitution (1 elastic, 0 stops the normal
// motion), friction a Coulomb coefficient (the tangential velocity loses up to friction
// times the normal impulse per unit mass, never reversing).
class Collider {
 public:
  virtual ~Collider() = default;
  // The first time in [from, path.h] at which the path enters the surface, if any.
  virtual std::optional<SurfaceHit> firstContact(const StepPath& path, double from) const = 0;
  double alpha = 1.0;
  double friction = 0.0;

 protected:
  Collider(double restitution, const char* where);
};

// One-sided: particles coming from the positive side bounce; alpha = restitution.
class PlaneCollider : public Collider {
 public:
  // Throws std::invalid_argument for alpha outside [0, 1].
  PlaneCollider(const Plane& plane, double alpha = 1.0);
  Plane plane;
  std::optional<SurfaceHit> firstContact(const StepPath& path, double from) const override;
};

// Two-sided; the response is the plane's, seen from the side the particle came from (on
// the plane, the side it moves to).
class TriangleCollider : public Collider {
 public:
  enum class InsideTest { EdgeFunctions, ThesisArea };
  TriangleCollider(const Triangle& triangle, double alpha = 1.0, double tolerance = 0.0,
                   InsideTest test = InsideTest::EdgeFunctions);
  Triangle triangle;
  double tolerance;  // a distance for EdgeFunctions, an area for ThesisArea
  InsideTest test;
  std::optional<SurfaceHit> firstContact(const StepPath& path, double from) const override;
};

// Every triangle of a mesh, two-sided (a closed mesh is a solid shell), behind a bounding
// box test. Throws std::invalid_argument for an invalid mesh or a degenerate triangle.
class MeshCollider : public Collider {
 public:
  MeshCollider(const Mesh& mesh, double alpha = 1.0);
  std::optional<SurfaceHit> firstContact(const StepPath& path, double from) const override;

 private:
  std::vector<TriangleCollider> triangles_;
  Eigen::AlignedBox3d bounds_;
};

// The colliders of a scene, applied in order of time to every free particle after each
// step (Simulation::step): each particle's path over the step is followed to its first
// contact with any collider, the velocity there becomes v - (1 + alpha)(v.n) n (tangential
// part kept, less friction), and the rest of the step follows the kicked path, up to
// kMaxContactsPerStep contacts a step (past that the particle stops at the last contact
// point, so it never ends inside a collider).
//
// Resting contact: a rebound that would lift the particle less than restingLength() above
// the surface (v_out^2 / (2 g_n), g_n the acceleration into it) ends its normal motion
// there, and it slides on the surface for the rest of the step. For methods whose stored
// velocity is off the path's by a share of the step's velocity change (Euler,
// symplectic Euler: endVelocityWeight != 1/2), rebounds within that share of g_n h rest too.
class ColliderList {
 public:
  static constexpr int kMaxContactsPerStep = 16;
  static constexpr double kDefaultRestingLength = 1e-6;  // metres: far below a pixel

  template <class C, class... Args>
  C& add(Args&&... args) {
    auto collider = std::make_shared<C>(std::forward<Args>(args)...);
    C& ref = *collider;
    colliders_.push_back(std::move(collider));
    return ref;
  }
  int size() const { return static_cast<int>(colliders_.size()); }
  bool empty() const { return colliders_.empty(); }
  // Throws std::invalid_argument unless finite and >= 0.
  void setRestingLength(double length);
  double restingLength() const { return restingLength_; }

  // xBefore, vBefore: every particle's state before a step of h; the system holds the state
  // after it. endVelocityWeight: the integrator's (sim/integrator.h), which says how its
  // stored velocities relate to the path's. Appends every contact to *contacts when given;
  // returns how many there were.
  int apply(ParticleSystem& system, const Eigen::Matrix3Xd& xBefore,
            const Eigen::Matrix3Xd& vBefore, double h, double endVelocityWeight = 0.5,
            std::vector<Contact>* contacts = nullptr) const;

 private:
  std::vector<std::shared_ptr<Collider>> colliders_;
  double restingLength_ = kDefaultRestingLength;
};

}  // namespace opensim::sim
