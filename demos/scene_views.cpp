// The views a scene's [look] may name: the generic orbit, and the named components for what
// the format's generic pieces do not say (the rope's tube and support, thesis 5.1.3; the charges'
// axis, 5.1.1). Adding one: a function here, an entry in kViews, and its name in the schema's
// look.view choices.
#include <algorithm>
#include <array>
#include <cmath>

#include "demos/drawing.h"
#include "demos/scene_demo.h"

namespace opensim::demos {
namespace {

render::Color colour(const Eigen::Vector4d& c) {
  return c.cast<float>();
}

void drawSpringOverlay(render::Renderer& r, const SceneDemo& demo, const DrawContext& c) {
  if (!c.overlays.springs) return;
  for (const auto* springs : demo.scene().springs) drawSprings(r, demo.particles(), *springs, 2.0f);
}

// Box colliders as their twelve edges, mesh colliders as a grey surface.
void drawColliderShapes(render::Renderer& r, const scene::Scene& scene) {
  for (const auto& shape : scene.colliderShapes) {
    if (shape.mesh) {
      render::Material stone;
      stone.color = {0.42f, 0.45f, 0.5f, 1};
      stone.specular = 0.3f;
      r.drawMesh(toMeshData(*shape.mesh), stone);
      continue;
    }
    std::vector<render::Vec3f> edges;
    const render::Vec3f lo = shape.lo.cast<float>(), hi = shape.hi.cast<float>();
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 4; ++k) {  // the four edges along axis a
        render::Vec3f p = lo;
        p[(a + 1) % 3] = (k & 1) ? hi[(a + 1) % 3] : lo[(a + 1) % 3];
        p[(a + 2) % 3] = (k & 2) ? hi[(a + 2) % 3] : lo[(a + 2) % 3];
        render::Vec3f q = p;
        q[a] = hi[a];
        edges.insert(edges.end(), {p, q});
      }
    r.drawLines(edges, {0.6f, 0.7f, 0.85f, 0.7f}, 1.5f);
  }
}

// Any scene: a camera orbiting look.target, the ground, each set by its style, the overlays.
void orbitView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const auto& look = demo.scene().look;
  const float size = float(look.size);
  const float azimuth = float(look.azimuth + look.spin * demo.time());
  render::Background background;
  background.top = background.bottom = colour(look.background);
  r.beginFrame(render::Camera::orbit(look.target.cast<float>(), float(look.distance) * size,
                                     azimuth, float(look.elevation)),
               background);
  if (look.ground) r.drawGround(float(look.groundY), 1.5f * size, size / 10);
  drawColliderShapes(r, demo.scene());
  const auto x = toFloat(demo.particles().positions());
  for (const auto& set : demo.scene().sets) {
    if (set.style != "spheres" || set.count == 0) continue;
    r.drawSpheres({x.data() + set.first, size_t(set.count)}, float(set.radius), colour(set.color));
  }
  drawSpringOverlay(r, demo, c);
  drawParticleOverlays(r, demo.simulation(), c.overlays, 0.12f * size);
}

// Catmull-Rom points through the particles (`perSegment` per spring), so the tube bends
// smoothly at the particles instead of kinking.
std::vector<render::Vec3f> smoothPath(const std::vector<render::Vec3f>& p, int perSegment) {
  std::vector<render::Vec3f> out;
  const int n = int(p.size());
  for (int i = 0; i + 1 < n; ++i) {
    const render::Vec3f &p0 = p[size_t(std::max(i - 1, 0))], &p1 = p[size_t(i)],
                        &p2 = p[size_t(i + 1)], &p3 = p[size_t(std::min(i + 2, n - 1))];
    for (int s = 0; s < perSegment; ++s) {
      const float t = float(s) / float(perSegment), t2 = t * t, t3 = t2 * t;
      out.push_back(0.5f *
                    (2.0f * p1 + (p2 - p0) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t2 +
                     (3.0f * p1 - p0 - 3.0f * p2 + p3) * t3));
    }
  }
  out.push_back(p.back());
  return out;
}

// A tube of `radius` along `path`; its rings are kept from twisting by carrying the
// previous ring's normal along (parallel transport).
render::MeshData tube(const std::vector<render::Vec3f>& path, float radius, int sides) {
  render::MeshData m;
  render::Vec3f normal = render::Vec3f::UnitX();
  for (size_t k = 0; k < path.size(); ++k) {
    const render::Vec3f along =
        (path[std::min(k + 1, path.size() - 1)] - path[k > 0 ? k - 1 : 0]).normalized();
    normal = (normal - normal.dot(along) * along);
    if (normal.norm() < 1e-4f) normal = along.unitOrthogonal();
    normal.normalize();
    const render::Vec3f binormal = along.cross(normal);
    for (int s = 0; s < sides; ++s) {
      const float a = 2 * 3.14159265f * float(s) / float(sides);
      const render::Vec3f n = std::cos(a) * normal + std::sin(a) * binormal;
      m.positions.push_back(path[k] + radius * n);
      m.normals.push_back(n);
    }
  }
  const auto ring = std::uint32_t(sides);
  for (std::uint32_t k = 0; k + 1 < path.size(); ++k) {
    for (std::uint32_t s = 0; s < ring; ++s) {
      const std::uint32_t a = k * ring + s, b = k * ring + (s + 1) % ring;
      m.indices.insert(m.indices.end(), {a, a + ring, b, b, a + ring, b + ring});
    }
  }
  return m;
}

// The rope (thesis 5.1.3): every particle on one smooth tube hanging from a steel beam at
// particle 0, seen from the side of its swing plane (yz) turning slowly with time; look.size
// is the rope's reach.
void ropeSwingView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const auto& ps = demo.particles();
  const render::Vec3f top = ps.position(0).cast<float>();
  const float reach = float(demo.scene().look.size);
  const float azimuth = 55 + 12 * std::sin(0.15f * float(demo.time()));
  const render::Vec3f target = top + render::Vec3f(0, -0.42f * reach, 0);
  render::Light light;
  light.direction = render::Vec3f(-0.6f, -0.9f, -0.35f).normalized();
  r.beginFrame(render::Camera::orbit(target, 1.55f * reach, azimuth, 10), {}, light);
  r.drawGround(top.y() - 1.15f * reach, 2.2f * reach, reach / 8);

  const auto x = toFloat(ps.positions());
  render::Material ropeLook;
  ropeLook.color = {0.78f, 0.62f, 0.4f, 1};
  ropeLook.specular = 0.1f;
  const float thickness = 0.012f * reach;
  r.drawMesh(tube(smoothPath(x, 4), thickness, 12), ropeLook);
  r.drawSpheres({x.data() + 1, x.size() - 1}, 1.35f * thickness, {0.45f, 0.3f, 0.18f, 1});
  // The support: a beam across the swing plane that the pinned particle hangs from.
  render::Material steel;
  steel.color = {0.55f, 0.6f, 0.68f, 1};
  steel.specular = 0.6f;
  const render::Vec3f beam(0.12f * reach, 0, 0), up(0, 2.2f * thickness, 0);
  r.drawMesh(tube({top + up - beam, top + up + beam}, 1.6f * thickness, 16), steel);
  r.drawSpheres({x.data(), 1}, 2.0f * thickness, {0.55f, 0.6f, 0.68f, 1});
  drawSpringOverlay(r, demo, c);
  drawParticleOverlays(r, demo.simulation(), c.overlays, 0.12f * reach);
}

// Where the inner pair of charges rests: 1/(10-x)^2 = 1/(2x)^2 + 1/(10+x)^2 (equal charges,
// the fixed ones at -10 and 10), by bisection; the net force falls from +inf at 0 to -inf at 10.
double chargesEquilibrium() {
  double lo = 0.01, hi = 9.99;
  for (int i = 0; i < 100; ++i) {
    const double x = 0.5 * (lo + hi);
    const double net = 1 / (4 * x * x) + 1 / ((10 + x) * (10 + x)) - 1 / ((10 - x) * (10 - x));
    (net > 0 ? lo : hi) = x;
  }
  return 0.5 * (lo + hi);
}

// The charges (thesis 5.1.1): the x axis from a slow sway, the free inner pair glowing, the
// fixed outer ones grey, ticks at the equilibrium the inner pair swings about.
void chargesAxisView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const float sway = 12 * std::sin(0.2f * float(demo.time()));  // a slow sway, from simulated time
  r.beginFrame(render::Camera::orbit({0, 0, 0}, 25, sway, 14));
  r.drawGround(-4, 40, 2);
  const auto x = toFloat(demo.particles().positions());
  r.drawSpheres({x.data() + 1, 2}, 0.7f, {1.0f, 0.85f, 0.3f, 1});  // free charges
  r.drawSpheres({x.data(), 1}, 0.9f, {0.55f, 0.6f, 0.7f, 1});      // blocked
  r.drawSpheres({x.data() + 3, 1}, 0.9f, {0.55f, 0.6f, 0.7f, 1});
  r.drawLines(std::vector<render::Vec3f>{{-12, 0, 0}, {12, 0, 0}}, {0.5f, 0.5f, 0.55f, 0.6f}, 1);
  static const float e = float(chargesEquilibrium());
  r.drawLines(
      std::vector<render::Vec3f>{{-e, -1.2f, 0}, {-e, 1.2f, 0}, {e, -1.2f, 0}, {e, 1.2f, 0}},
      {0.45f, 0.9f, 0.55f, 0.8f}, 2);
  const std::array<render::Color, 1> glow{render::Color(1.0f, 0.75f, 0.3f, 0.35f)};
  r.drawSprites({x.data() + 1, 2}, glow, 3.2f, nullptr, render::Blend::Additive);
  drawParticleOverlays(r, demo.simulation(), c.overlays, 4.0f);
}

struct NamedView {
  const char* name;
  View view;
};
constexpr NamedView kViews[] = {
    {"orbit", orbitView},
    {"rope-swing", ropeSwingView},
    {"charges-axis", chargesAxisView},
};

}  // namespace

View findView(const std::string& name) {
  for (const auto& v : kViews)
    if (name == v.name) return v.view;
  return nullptr;
}

}  // namespace opensim::demos
