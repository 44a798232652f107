#include "render/camera.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace opensim::render {
namespace {
float radians(float degrees) {
  return degrees * std::numbers::pi_v<float> / 180.0f;
}
}  // namespace

Camera Camera::orbit(const Vec3f& target, float distance, float azimuthDegrees,
                     float elevationDegrees) {
  const float az = radians(azimuthDegrees), el = radians(elevationDegrees);
  Camera c;
  c.target = target;
  c.eye = target +
          distance * Vec3f(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  return c;
}

Eigen::Matrix4f Camera::view() const {
  const Vec3f f = (target - eye).normalized();
  // Looking straight along up would make the basis degenerate: pick another up then.
  Vec3f upHint = up.normalized();
  if (std::abs(f.dot(upHint)) > 0.999f)
    upHint = std::abs(f.z()) < 0.9f ? Vec3f::UnitZ() : Vec3f::UnitX();
  const Vec3f s = f.cross(upHint).normalized();
  const Vec3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float t = 1.0f / std::tan(radians(fovyDegrees) / 2);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
  m(2, 3) = 2 * farPlane * nearPlane / (nearPlane - farPlane);
  m(3, 2) = -1;
  return m;
}

}  // namespace opensim::render
