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

// The signed distance from a plane along a path, d(t) = a0 + a1 t + a2 t^2 + a3 t^3.
struct Cubic {
  double a[4];
  double at(double t) const { return a[0] + t * (a[1] + t * (a[2] + t * a[3])); }
  double slope(double t) const { return a[1] + t * (2.0 * a[2] + 3.0 * t * a[3]); }
  double curvature(double t) const { return 2.0 * a[2] + 6.0 * t * a[3]; }
  Cubic flipped() const { return {{-a[0], -a[1], -a[2], -a[3]}}; }
  // The Bernstein coefficients on [0, h] bound d there (the convex hull property).
  double lowerBound(double h) const {
    const double b1 = a[0] + a[1] * h / 3.0, b2 = b1 + (a[1] * h + a[2] * h * h) / 3.0;
    return std::min({a[0], b1, b2, at(h)});
  }
  double upperBound(double h) const { return -flipped().lowerBound(h); }
};

Cubic distanceAlong(const StepPath& path, const Plane& plane) {
  return {{plane.n.dot(path.c[0]) - plane.k, plane.n.dot(path.c[1]), plane.n.dot(path.c[2]),
           plane.n.dot(path.c[3])}};
}

double pathTolerance(const Plane& plane, const StepPath& path) {
  return contactTolerance(plane, path.c[0], path.position(path.h));
}

// The first time in [from, h] at which d, starting at d(from) >= -tol, enters the negative
// side: on a piece where d decreases, to below -tol, or to <= tol with a slope into it at h.
// Exact to rounding: the pieces between d's turning points are monotone and bisected.
std::optional<double> firstEntry(const Cubic& d, double from, double h, double tol) {
  double points[4] = {from, h, h, h};
  int count = 1;
  // Turning points: 3 a3 t^2 + 2 a2 t + a1 = 0, in (from, h).
  const double A = 3.0 * d.a[3], B = 2.0 * d.a[2], C = d.a[1];
  double roots[2];
  int found = 0;
  if (std::abs(A) * h <= 1e-14 * (std::abs(B) + std::abs(C) / h)) {
    if (B != 0.0) roots[found++] = -C / B;
  } else {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      roots[found++] = q / A;
      if (q != 0.0) roots[found++] = C / q;
    }
  }
  std::sort(roots, roots + found);
  for (int r = 0; r < found; ++r)
    if (roots[r] > points[count - 1] && roots[r] < h) points[count++] = roots[r];
  points[count++] = h;
  for (int k = 0; k + 1 < count; ++k) {
    const double p = points[k], q = points[k + 1];
    const double dp = d.at(p), dq = d.at(q);
    if (!(dq < dp)) continue;  // not moving in
    // Arriving within tol of the surface at the step's end counts: the next step would start
    // on the plane moving in, and take the far side for the near one.
    if (!(dq < -tol || (q == h && dq <= tol && d.slope(q) < 0.0))) continue;
    if (dp <= 0.0) return p;
    if (dq >= 0.0) return q;
    double lo = p, hi = q;  // d(lo) > 0 > d(hi)
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (d.at(mid) > 0.0 ? lo : hi) = mid;
    }
    return lo;
  }
  return std::nullopt;
}

// The plane seen from the side x0 is on (or, on the plane, the side it moves away from).
Plane orientTowards(const Plane& plane, const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                    double tolerance) {
  const double d0 = plane.signedDistance(x0);
  const bool positive = d0 > tolerance || (d0 >= -tolerance && plane.signedDistance(x1) < d0);
  if (positive) return plane;
  return Plane(-plane.n, -plane.k);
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

StepPath StepPath::hermite(const Eigen::Vector3d& x0, const Eigen::Vector3d& u0,
                           const Eigen::Vector3d& x1, const Eigen::Vector3d& u1, double h) {
  const Eigen::Vector3d slope = (x1 - x0) / h;
  return {{x0, u0, (3.0 * slope - 2.0 * u0 - u1) / h, (u0 + u1 - 2.0 * slope) / (h * h)}, h};
}

void StepPath::kick(double t, const Eigen::Vector3d& dv) {
  c[0] -= t * dv;
  c[1] += dv;
}

void StepPath::constrain(const Plane& plane) {
  c[0] -= (plane.n.dot(c[0]) - plane.k) * plane.n;
  for (int i = 1; i < 4; ++i) c[i] -= plane.n.dot(c[i]) * plane.n;
}

Collider::Collider(double restitution, const char* where) : alpha(restitution) {
  checkAlpha(alpha, where);
}

PlaneCollider::PlaneCollider(const Plane& p, double restitution)
    : Collider(restitution, "PlaneCollider"), plane(p) {}

std::optional<SurfaceHit> PlaneCollider::firstContact(const StepPath& path, double from) const {
  const Cubic d = distanceAlong(path, plane);
  const double tol = pathTolerance(plane, path);
  if (d.lowerBound(path.h) > tol) return std::nullopt;
  if (d.at(from) < -tol) return std::nullopt;  // behind: one-sided
  const auto t = firstEntry(d, from, path.h, tol);
  if (!t) return std::nullopt;
  return SurfaceHit{*t, plane};
}

TriangleCollider::TriangleCollider(const Triangle& t, double restitution, double insideTolerance,
                                   InsideTest insideTest)
    : Collider(restitution, "TriangleCollider"),
      triangle(t),
      tolerance(insideTolerance),
      test(insideTest) {
  if (!(std::isfinite(tolerance) && tolerance >= 0.0))
    throw std::invalid_argument("TriangleCollider: tolerance must be finite and >= 0");
}

std::optional<SurfaceHit> TriangleCollider::firstContact(const StepPath& path, double from) const {
  const Plane& plane = triangle.plane();
  const Cubic d = distanceAlong(path, plane);
  const double tol = pathTolerance(plane, path);
  if (d.lowerBound(path.h) > tol || d.upperBound(path.h) < -tol) return std::nullopt;
  // A cubic crosses the plane at most three times: past a crossing outside the triangle,
  // look again from the other side.
  for (int crossing = 0; crossing < 3; ++crossing) {
    const double d0 = d.at(from);
    const double side = d0 > tol               ? 1.0
                        : d0 < -tol            ? -1.0
                        : d.slope(from) != 0.0 ? d.slope(from)
                                               : -d.curvature(from);
    if (side == 0.0) return std::nullopt;
    const Cubic oriented = side > 0.0 ? d : d.flipped();
    const auto t = firstEntry(oriented, from, path.h, tol);
    if (!t) return std::nullopt;
    const Eigen::Vector3d point = path.position(*t);
    const bool inside = test == InsideTest::EdgeFunctions
                            ? triangle.contains(point, tolerance)
                            : triangle.containsByArea(point, tolerance);
    if (inside) {
      if (side > 0.0) return SurfaceHit{*t, plane};
      return SurfaceHit{*t, Plane(-plane.n, -plane.k)};
    }
    from = *t;  // on the plane there, moving to the far side: the next search starts there
  }
  return std::nullopt;
}

MeshCollider::MeshCollider(const Mesh& mesh, double restitution)
    : Collider(restitution, "MeshCollider") {
  mesh.validate();
  for (const auto& t : mesh.triangles) {
    triangles_.emplace_back(Triangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]),
                            restitution);
    for (int c = 0; c < 3; ++c) bounds_.extend(mesh.vertices[t[c]]);
  }
}

std::optional<SurfaceHit> MeshCollider::firstContact(const StepPath& path, double from) const {
  // The path's Bezier control points bound it: skip meshes their box misses.
  const double h = path.h;
  Eigen::AlignedBox3d box(path.c[0]);
  box.extend(path.c[0] + path.c[1] * h / 3.0);
  box.extend(path.c[0] + (2.0 * path.c[1] * h + path.c[2] * h * h) / 3.0);
  box.extend(path.position(h));
  const double pad =
      1e-9 * (1.0 + box.max().cwiseAbs().maxCoeff() + box.min().cwiseAbs().maxCoeff());
  box.min().array() -= pad;
  box.max().array() += pad;
  if (!box.intersects(bounds_)) return std::nullopt;
  std::optional<SurfaceHit> first;
  for (const auto& triangle : triangles_) {
    auto hit = triangle.firstContact(path, from);
    if (hit && (!first || hit->t < first->t)) first = hit;
  }
  return first;
}

void ColliderList::setRestingLength(double length) {
  if (!(std::isfinite(length) && length >= 0.0)) {
    std::ostringstream msg;
    msg << "ColliderList::setRestingLength: the length must be finite and >= 0, got " << length;
    throw std::invalid_argument(msg.str());
  }
  restingLength_ = length;
}

int ColliderList::apply(ParticleSystem& system, const Eigen::Matrix3Xd& xBefore,
                        const Eigen::Matrix3Xd& vBefore, double h, double endVelocityWeight,
                        std::vector<Contact>* contacts) const {
  if (colliders_.empty()) return 0;
  Eigen::Matrix3Xd& xs = system.positions();
  Eigen::Matrix3Xd& vs = system.velocities();
  const auto& blocked = system.blockedFlags();
  // The path's velocity is the stored one plus `lag` times the step's velocity change: a
  // method that moves x with v at the start (Euler) or the end (symplectic Euler) of the
  // step stores velocities half a step off its path's.
  const double lag = endVelocityWeight - 0.5;
  int responses = 0;
  for (int i = 0; i < system.size(); ++i) {
    if (blocked[i]) continue;
    const Eigen::Vector3d x0 = xBefore.col(i), v0 = vBefore.col(i);
    const Eigen::Vector3d x1 = xs.col(i), v1 = vs.col(i);
    const Eigen::Vector3d shift = lag * (v1 - v0);
    StepPath path = StepPath::hermite(x0, v0 + shift, x1, v1 + shift, h);
    double from = 0.0;
    int count = 0;
    bool stopped = false;
    Eigen::Vector3d restedOn[kMaxContactsPerStep];
    int restedCount = 0;
    for (;;) {
      std::optional<SurfaceHit> hit;
      int which = -1;
      for (int c = 0; c < size(); ++c) {
        auto h2 = colliders_[c]->firstContact(path, from);
        if (h2 && (!hit || h2->t < hit->t)) hit = h2, which = c;
      }
      if (!hit) break;
      const Plane& surface = hit->surface;
      if (count == kMaxContactsPerStep) {  // a bounded number of contacts: stop here
        path = StepPath{{path.position(hit->t), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d::Zero()},
                        h};
        stopped = true;
        break;
      }
      const Collider& collider = *colliders_[which];
      const Eigen::Vector3d u = path.velocity(hit->t);
      const double vn = std::min(surface.n.dot(u), 0.0);
      const double gn = -surface.n.dot(path.acceleration(hit->t));
      const double out = -collider.alpha * vn;
      Eigen::Vector3d dv = -(1.0 + collider.alpha) * vn * surface.n;
      const Eigen::Vector3d vt = u - surface.n.dot(u) * surface.n;
      const double vtNorm = vt.norm();
      if (collider.friction > 0.0 && vtNorm > 0.0)
        dv -= std::min(vtNorm, collider.friction * (1.0 + collider.alpha) * -vn) / vtNorm * vt;
      const bool resting =
          gn > 0.0 && out <= std::sqrt(2.0 * gn * restingLength_) + std::abs(lag) * gn * h;
      if (resting) {
        path.kick(hit->t, dv - (dv.dot(surface.n)) * surface.n);  // friction only
        path.constrain(surface);
        restedOn[restedCount++] = surface.n;
      } else {
        path.kick(hit->t, dv);
      }
      if (contacts)
        contacts->push_back({i, which, hit->t, path.position(hit->t), surface.n, -vn,
                             resting ? 0.0 : out, resting});
      ++count;
      from = hit->t;
    }
    if (count == 0) continue;
    responses += count;
    xs.col(i) = path.position(h);
    Eigen::Vector3d v =
        stopped ? Eigen::Vector3d::Zero() : Eigen::Vector3d(path.velocity(h) - shift);
    for (int r = 0; r < restedCount && !stopped; ++r) v -= restedOn[r].dot(v) * restedOn[r];
    vs.col(i) = v;
  }
  return responses;
}

}  // namespace opensim::sim
