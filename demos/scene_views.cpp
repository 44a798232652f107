// The views a scene's [look] may name: the generic orbit, and the named components for what
// the format's generic pieces do not say (the rope's tube and support, thesis 5.1.3; the charges'
// axis, 5.1.1; the cloth's rail, 5.2.5). Adding one: a function here, an entry in kViews, and its
// name in the schema's look.view choices.
#include <algorithm>
#include <array>
#include <cmath>

#include "demos/body_views.h"
#include "demos/drawing.h"
#include "demos/field_drawing.h"
#include "demos/scene_demo.h"
#include "demos/water_fire_views.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

render::Color colour(const Eigen::Vector4d& c) {
  return c.cast<float>();
}

void drawSpringOverlay(render::Renderer& r, const SceneDemo& demo, const DrawContext& c) {
  if (!c.overlays.springs) return;
  for (const auto* springs : demo.scene().springs) drawSprings(r, demo.particles(), *springs, 2.0f);
}

// `stops` evenly spaced over [0, 1], joined linearly, at s.
template <class T>
T overLife(const std::vector<T>& stops, double s) {
  if (stops.size() == 1) return stops.front();
  const double at = std::clamp(s, 0.0, 1.0) * double(stops.size() - 1);
  const size_t k = std::min(size_t(at), stops.size() - 2);
  return stops[k] + (stops[k + 1] - stops[k]) * (at - double(k));
}

// One set by its style. An emitter's living particles only, in size groups when their size
// changes over life (a draw call draws one size).
void drawSet(render::Renderer& r, const SceneDemo& demo, const scene::SetLook& set,
             const std::vector<render::Vec3f>& x) {
  if (set.style == "none" || set.count == 0) return;
  const auto alive = [&](int k) { return !set.emitter || set.emitter->alive(k); };
  if (set.style == "lines") {  // particle i to i + 1
    std::vector<render::Vec3f> ends;
    for (int k = 0; k + 1 < set.count; ++k)
      if (alive(k) && alive(k + 1))
        ends.insert(ends.end(), {x[size_t(set.first + k)], x[size_t(set.first + k + 1)]});
    r.drawLines(ends, colour(set.color), float(set.radius));
    return;
  }
  if (set.style == "trails") {  // each particle's path over the last frames
    const auto& h = demo.history();
    std::vector<render::Vec3f> ends;
    const size_t from = h.size() > size_t(set.trail) ? h.size() - size_t(set.trail) : 0;
    for (int k = 0; k < set.count; ++k) {
      if (!alive(k)) continue;
      const int i = set.first + k;
      for (size_t f = from; f + 1 < h.size(); ++f)
        if (i < h[f].cols()) ends.insert(ends.end(), {h[f].col(i), h[f + 1].col(i)});
    }
    r.drawLines(ends, colour(set.color), float(set.radius));
    return;
  }
  if (set.style == "surface") {  // the mesh's triangles where its particles are now
    sim::Mesh mesh = *set.mesh;
    sim::updateMeshFromParticles(mesh, demo.particles(), {set.first, set.count});
    render::Material material;
    material.color = colour(set.color);
    if (!set.texture.empty()) material.texture = &r.texture(set.texture);
    r.drawMesh(toMeshData(mesh), material);
    return;
  }
  constexpr int kSizeGroups = 16;
  const bool sized = set.emitter && !set.sizes.empty();
  std::vector<std::vector<render::Vec3f>> centres(sized ? kSizeGroups : 1);
  std::vector<std::vector<render::Color>> colours(centres.size());
  for (int k = 0; k < set.count; ++k) {
    if (set.emitter && !set.emitter->alive(k)) continue;
    const double age = set.emitter ? set.emitter->ageFraction(demo.particles(), k) : 0;
    const size_t group = sized ? std::min(size_t(age * kSizeGroups), size_t(kSizeGroups - 1)) : 0;
    centres[group].push_back(x[size_t(set.first + k)]);
    colours[group].push_back(
        colour(set.emitter && !set.colors.empty() ? overLife(set.colors, age) : set.color));
  }
  for (size_t g = 0; g < centres.size(); ++g) {
    if (centres[g].empty()) continue;
    const double factor = sized ? overLife(set.sizes, (double(g) + 0.5) / kSizeGroups) : 1;
    if (set.style == "spheres") {
      // Lit spheres take one colour: the group's first (a set without life has one).
      r.drawSpheres(centres[g], float(factor * set.radius), colours[g].front());
    } else {
      const render::Texture* texture = set.texture.empty() ? nullptr : &r.texture(set.texture);
      r.drawSprites(centres[g], colours[g], float(factor * set.size), texture,
                    set.additive ? render::Blend::Additive : render::Blend::Alpha,
                    render::parseSpritePath(demo.scene().look.sprites));
    }
  }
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
  const double t = demo.time();
  render::Background background;
  background.top = colour(look.background);
  background.bottom = colour(look.backgroundBottom);
  const render::Vec3f target =
      (look.target.at(t) +
       (look.follow >= 0 ? demo.particles().position(look.follow) : Eigen::Vector3d::Zero()))
          .cast<float>();
  render::Camera camera;
  if (look.camera == "fixed") {
    camera.eye = look.eye.at(t).cast<float>();
    camera.target = target;
    camera.farPlane = std::max(camera.farPlane, 4 * (camera.eye - target).norm());
  } else {
    camera = render::Camera::orbit(target, float(look.distance.at(t)) * size,
                                   float(look.azimuth.at(t) + look.spin * t),
                                   float(look.elevation.at(t)));
  }
  r.beginFrame(camera, background);
  if (look.ground) r.drawGround(float(look.groundY), 1.5f * size, size / 10);
  drawColliderShapes(r, demo.scene());
  // The overlays first: sprites and other see-through styles blend over them.
  if (c.overlays.field) {
    for (const auto* field : demo.scene().fields) {
      drawFieldBox(r, *field);
      const float arrow = look.fieldArrow > 0 ? float(look.fieldArrow)
                                              : 0.45f * float(field->cellSize().minCoeff());
      drawFieldArrows(r, *field, {1, -1, 0}, arrow);
    }
  }
  drawSpringOverlay(r, demo, c);
  drawParticleOverlays(r, demo.simulation(), c.overlays,
                       look.overlayScale > 0 ? float(look.overlayScale) : 0.12f * size);
  const auto x = toFloat(demo.particles().positions());
  for (const auto& set : demo.scene().sets) drawSet(r, demo, set, x);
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

// The cloth (thesis 5.2.5): every mesh set's textured surface where its particles are, hung
// from a rail through its blocked particles, seen from the front, from above while it lies
// flat and lower as it falls, swinging slowly from side to side.
void clothRailView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const auto& ps = demo.particles();
  const double t = demo.time();
  const float azimuth = 38.0f + 22.0f * float(std::sin(0.35 * t));
  const float elevation = 10.0f + 22.0f * float(std::exp(-t / 3.0));
  r.beginFrame(render::Camera::orbit({0, -55, -25}, 235, azimuth, elevation),
               render::Background{{0.30f, 0.34f, 0.42f, 1}, {0.07f, 0.08f, 0.10f, 1}},
               render::Light{{-0.45f, -0.8f, -0.6f}, {1, 0.98f, 0.94f}, 0.32f});
  std::vector<render::Vec3f> held;  // the blocked particles, which hang from the rail
  for (const auto& set : demo.scene().sets) {
    if (!set.mesh) continue;
    sim::Mesh cloth = *set.mesh;
    sim::updateMeshFromParticles(cloth, ps, {set.first, set.count});
    render::Material fabric;
    fabric.color = colour(set.color);
    if (!set.texture.empty()) fabric.texture = &r.texture(set.texture);
    fabric.specular = 0.08f;
    fabric.shininess = 12;
    fabric.doubleSided = true;
    r.drawMesh(toMeshData(cloth), fabric);
    for (int i = set.first; i < set.first + set.count; ++i)
      if (ps.isBlocked(i)) held.push_back(ps.position(i).cast<float>());
  }
  if (held.size() >= 2) {  // the rail, a little past the first and last clip
    const render::Vec3f lift(0, 0.6f, 0), a = held.front(), b = held.back();
    const render::Vec3f along = (b - a).normalized();
    r.drawLines(std::vector<render::Vec3f>{a - 12 * along + lift, b + 12 * along + lift},
                {0.55f, 0.42f, 0.30f, 1}, 7);
    std::vector<render::Vec3f> clips;
    for (const auto& h : held) clips.push_back(h + lift);
    r.drawSpheres(clips, 1.2f, {0.8f, 0.8f, 0.85f, 1});
  }
  if (c.overlays.springs)
    for (const auto* springs : demo.scene().springs) drawSprings(r, ps, *springs, 1.2f);
  drawParticleOverlays(r, demo.simulation(), c.overlays, 12.0f);
}

struct NamedView {
  const char* name;
  View view;
};
constexpr NamedView kViews[] = {
    {"orbit", orbitView},
    {"rope-swing", ropeSwingView},
    {"charges-axis", chargesAxisView},
    {"cloth-rail", clothRailView},
    {"water-pool", waterPoolView},            // demos/water_fire_views.cpp
    {"explosion-cloud", explosionCloudView},  // demos/water_fire_views.cpp
    {"volcano", volcanoView},                 // demos/water_fire_views.cpp
    {"two-body-orbit", twoBodyOrbitView},     // body_views.h
    {"bounce", bounceView},
    {"turntable", turntableView},
};

}  // namespace

View findView(const std::string& name) {
  for (const auto& v : kViews)
    if (name == v.name) return v.view;
  return nullptr;
}

}  // namespace opensim::demos
