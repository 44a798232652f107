#include "sim/collision.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace opensim::sim {
namespace {

// Rounding-level distance: a particle this close to a surface is ON it (a particle put on
// the plane by a resting contact may land a few ulps on the wrong side).
double contactTolerance(const Plane& plane, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return 1e-12 * (1.0 + std::abs(plane.k) + a.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
}

void checkAlpha(double alpha, const char* where) {
  if (!(alpha >= 0.0 && alpha <= 1.0)) {
    std::ostringstream msg;
    msg << where << ": restitution alpha must be in [0, 1], got " << alpha;
    throw std::invalid_argument(msg.str());
  }
}

// How many times the normal speed one step's acceleration adds (g h) a bounce must exceed
// to be resolved. Reflecting the position lifts the particle by up to (1 + alpha)|v_n| h,
// worth g (1 + alpha)|v_n| h of energy, while the bounce dissipates (1 - alpha^2) v_n^2 / 2:
// below |v_n| = 2 g h / (1 - alpha) the discrete bounce need not lose energy (and Euler
// gains about 2 g h a flight), which ends in endless micro-bounces. 2.5 / (1 - alpha)
// clears both, capped so that nearly elastic particles keep bouncing visibly; an elastic
// one (alpha = 1) settles only when the step's own acceleration undoes the bounce.
double restingFactor(double alpha) {
  return alpha >= 1.0 ? 1.0 : std::min(2.5 / (1.0 - alpha), 25.0);
}

// The response shared by planes and triangles, `plane` oriented so the particle came from
// its positive side and d1 = plane.signedDistance(x) <= 0. A bounce too slow for the step
// to resolve is a resting contact: end on the plane with the normal velocity removed.
void respond(const Plane& plane, double alpha, const Eigen::Vector3d& v0, Eigen::Vector3d& x,
             Eigen::Vector3d& v) {
  const double d1 = plane.signedDistance(x);
  const double vn1 = plane.n.dot(v);
  const double gained = vn1 - plane.n.dot(v0);  // normal velocity this step added
  if (gained < 0.0 && std::abs(vn1) <= -restingFactor(alpha) * gained) {
    x -= d1 * plane.n;
    if (vn1 < 0.0) v -= vn1 * plane.n;
    return;
  }
  const State s = reflectDamped(plane, x, v, alpha);
  x = s.x;
  // Already moving out (it crossed while slowing down): reflecting v would send it back.
  if (vn1 < 0.0) v = s.v;
}

// The plane seen from the side x0 is on (or, on the plane, the side it moves away from).
Plane orientTowards(const Plane& plane, const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                    double tolerance) {
  const double d0 = plane.signedDistance(x0);
  const bool positive = d0 > tolerance || (d0 >= -tolerance && plane.signedDistance(x1) < d0);
  if (positive) return plane;
  Plane flipped = plane;
  flipped.n = -plane.n;
  flipped.k = -plane.k;
  return flipped;
}

}  // namespace

Plane::Plane(const Eigen::Vector3d& normal, double offset) : n(normal), k(offset) {
  const double length = normal.norm();
  if (!(std::isfinite(length) && length > 0.0) || !std::isfinite(offset)) {
    std::ostringstream msg;
    msg << "Plane: the normal must be finite and non-zero and k finite; got n = ("
        << normal.transpose() << "), k = " << offset;
    throw std::invalid_argument(msg.str());
  }
  n /= length;
  k /= length;  // n.x = k keeps describing the same plane
}

Plane Plane::throughPoint(const Eigen::Vector3d& normal, const Eigen::Vector3d& point) {
  return Plane(normal, normal.dot(point));
}

std::optional<SegmentHit> intersectSegment(const Plane& plane, const Eigen::Vector3d& x0,
                                           const Eigen::Vector3d& x1) {
  const double d0 = plane.signedDistance(x0);
  const double d1 = plane.signedDistance(x1);
  if (!(d0 >= 0.0 && d1 <= 0.0 && d0 > d1)) return std::nullopt;
  // t = (k - n.x0) / (n.(x1 - x0)), written with the distances already at hand.
  const double t = std::clamp(d0 / (d0 - d1), 0.0, 1.0);
  return SegmentHit{t, x0 + t * (x1 - x0)};
}

State reflectElastic(const Plane& plane, const Eigen::Vector3d& xAfter,
                     const Eigen::Vector3d& vAfter) {
  return reflectDamped(plane, xAfter, vAfter, 1.0);
}

State reflectDamped(const Plane& plane, const Eigen::Vector3d& xAfter,
                    const Eigen::Vector3d& vAfter, double alpha) {
  const double c = 1.0 + alpha;
  return {xAfter - c * plane.signedDistance(xAfter) * plane.n,
          vAfter - c * plane.n.dot(vAfter) * plane.n};
}

namespace {
Plane supportingPlane(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                      const Eigen::Vector3d& p3) {
  const Eigen::Vector3d normal = (p2 - p1).cross(p3 - p1);
  const double longest =
      std::max({(p2 - p1).squaredNorm(), (p3 - p2).squaredNorm(), (p1 - p3).squaredNorm()});
  if (!(p1.allFinite() && p2.allFinite() && p3.allFinite()) ||
      !(0.5 * normal.norm() > 1e-12 * longest)) {
    std::ostringstream msg;
    msg << "Triangle: degenerate or non-finite triangle (" << p1.transpose() << "), ("
        << p2.transpose() << "), (" << p3.transpose()
        << "): its corners must be finite and not collinear";
    throw std::invalid_argument(msg.str());
  }
  return Plane::throughPoint(normal, p1);
}
}  // namespace

Triangle::Triangle(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3)
    : p1_(p1), p2_(p2), p3_(p3), plane_(supportingPlane(p1, p2, p3)) {
  area_ = 0.5 * (p2 - p1).cross(p3 - p1).norm();
  const Eigen::Vector3d* corners[3] = {&p1_, &p2_, &p3_};
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector3d& a = *corners[e];
    const Eigen::Vector3d& b = *corners[(e + 1) % 3];
    // n x (b - a) points into the triangle for corners counter-clockwise about n.
    edgeNormal_[e] = plane_.n.cross(b - a).normalized();
    edgeOffset_[e] = edgeNormal_[e].dot(a);
  }
}

bool Triangle::contains(const Eigen::Vector3d& p, double tolerance) const {
  for (int e = 0; e < 3; ++e)
    if (!(edgeNormal_[e].dot(p) - edgeOffset_[e] >= -tolerance)) return false;
  return true;
}

Eigen::Vector3d Triangle::barycentric(const Eigen::Vector3d& p) const {
  // l1 is the distance from the edge p2p3 (edge 1) over p1's distance from it, etc.
  const Eigen::Vector3d* corners[3] = {&p1_, &p2_, &p3_};
  Eigen::Vector3d l;
  for (int c = 0; c < 3; ++c) {
    const int e = (c + 1) % 3;  // the edge opposite corner c
    l[c] = (edgeNormal_[e].dot(p) - edgeOffset_[e]) /
           (edgeNormal_[e].dot(*corners[c]) - edgeOffset_[e]);
  }
  return l;
}

bool Triangle::containsByArea(const Eigen::Vector3d& p, double tolerance) const {
  const auto A = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    return 0.5 * (a - b).cross(b - c).norm();
  };
  return std::abs(A(p, p1_, p2_) + A(p, p2_, p3_) + A(p, p3_, p1_) - A(p1_, p2_, p3_)) <= tolerance;
}

std::optional<SegmentHit> intersectSegment(const Triangle& triangle, const Eigen::Vector3d& x0,
                                           const Eigen::Vector3d& x1, double tolerance) {
  const Plane side = orientTowards(triangle.plane(), x0, x1, 0.0);
  auto hit = intersectSegment(side, x0, x1);
  if (hit && !triangle.contains(hit->point, tolerance)) return std::nullopt;
  return hit;
}

PlaneCollider::PlaneCollider(const Plane& p, double restitution) : plane(p), alpha(restitution) {
  checkAlpha(alpha, "PlaneCollider");
}

bool PlaneCollider::collide(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0,
                            Eigen::Vector3d& x, Eigen::Vector3d& v) const {
  const double tol = contactTolerance(plane, x0, x);
  const double d0 = plane.signedDistance(x0);
  const double d1 = plane.signedDistance(x);
  // One-sided: from the positive side (or on the plane) into or onto it, or ending on it
  // with a velocity into it (Euler's step from rest on the plane moves x by h v = 0).
  if (!(d0 >= -tol && d1 <= 0.0 && (d0 > d1 || (d1 >= -tol && plane.n.dot(v) < 0.0)))) return false;
  respond(plane, alpha, v0, x, v);
  return true;
}

TriangleCollider::TriangleCollider(const Triangle& t, double restitution, double insideTolerance,
                                   InsideTest insideTest)
    : triangle(t), alpha(restitution), tolerance(insideTolerance), test(insideTest) {
  checkAlpha(alpha, "TriangleCollider");
  if (!(std::isfinite(tolerance) && tolerance >= 0.0))
    throw std::invalid_argument("TriangleCollider: tolerance must be finite and >= 0");
}

bool TriangleCollider::collide(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0,
                               Eigen::Vector3d& x, Eigen::Vector3d& v) const {
  const double tol = contactTolerance(triangle.plane(), x0, x);
  const Plane side = orientTowards(triangle.plane(), x0, x, tol);
  const double d0 = side.signedDistance(x0);
  const double d1 = side.signedDistance(x);
  if (!(d0 >= -tol && d1 <= 0.0 && (d0 > d1 || (d1 >= -tol && side.n.dot(v) < 0.0)))) return false;
  const double t = d0 > d1 ? std::clamp(d0 / (d0 - d1), 0.0, 1.0) : 1.0;
  const Eigen::Vector3d point = x0 + t * (x - x0);
  const bool inside = test == InsideTest::EdgeFunctions ? triangle.contains(point, tolerance)
                                                        : triangle.containsByArea(point, tolerance);
  if (!inside) return false;
  respond(side, alpha, v0, x, v);
  return true;
}

int ColliderList::apply(ParticleSystem& system, const Eigen::Matrix3Xd& xBefore,
                        const Eigen::Matrix3Xd& vBefore) const {
  if (colliders_.empty()) return 0;
  Eigen::Matrix3Xd& xs = system.positions();
  Eigen::Matrix3Xd& vs = system.velocities();
  const auto& blocked = system.blockedFlags();
  int responses = 0;
  for (int i = 0; i < system.size(); ++i) {
    if (blocked[i]) continue;
    Eigen::Vector3d x = xs.col(i), v = vs.col(i);
    const Eigen::Vector3d x0 = xBefore.col(i), v0 = vBefore.col(i);
    bool changed = false;
    for (const auto& collider : colliders_) {
      if (collider->collide(x0, v0, x, v)) {
        ++responses;
        changed = true;
      }
    }
    if (changed) {
      xs.col(i) = x;
      vs.col(i) = v;
    }
  }
  return responses;
}

}  // namespace opensim::sim
