// Look-at perspective camera, one directional light, and the background gradient.
#pragma once

#include <Eigen/Core>

namespace opensim::render {

using Vec3f = Eigen::Vector3f;
using Color = Eigen::Vector4f;  // RGBA, 0..1, sRGB-encoded like the pixels it becomes

struct Camera {
  Vec3f eye{0, 0, 100};
  Vec3f target{0, 0, 0};
  Vec3f up{0, 1, 0};
  float fovyDegrees = 45;
  float nearPlane = 0.5f;
  float farPlane = 5000;

  // Eye on a sphere around target: azimuth turns about +y starting from +z towards +x,
  // elevation lifts above the xz plane. Animate an orbit with azimuth = a0 + rate * t.
  static Camera orbit(const Vec3f& target, float distance, float azimuthDegrees,
                      float elevationDegrees);

  Eigen::Matrix4f view() const;                    // world -> eye (right-handed, looks down -z)
  Eigen::Matrix4f projection(float aspect) const;  // eye -> clip (OpenGL conventions)
};

// Directional light: direction is the way the light travels (towards the scene).
struct Light {
  Vec3f direction{-0.4f, -1.f, -0.3f};
  Vec3f color{1, 1, 1};
  float ambient = 0.25f;
};

// Vertical gradient from top to bottom of the frame; make both black for a black background.
struct Background {
  Color top{0.16f, 0.18f, 0.24f, 1};
  Color bottom{0.04f, 0.04f, 0.06f, 1};
};

}  // namespace opensim::render
