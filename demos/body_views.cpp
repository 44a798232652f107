#include "demos/body_views.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "demos/drawing.h"
#include "demos/field_drawing.h"
#include "sim/collision.h"
#include "sim/forces.h"
#include "sim/random.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

constexpr float kPi = 3.14159265f;

// Each particle of every "trails" set as a trail fading over `chunks` chunks, from the frames
// SceneDemo keeps (the same float positions a Trail records each frame).
void drawFadingTrails(render::Renderer& r, const SceneDemo& demo, int chunks) {
  const auto& h = demo.history();
  for (const auto& set : demo.scene().sets) {
    if (set.style != "trails") continue;
    for (int i = set.first; i < set.first + set.count; ++i) {
      Trail trail(set.trail);
      for (const auto& frame : h)
        if (i < frame.cols()) trail.record(frame.col(i));
      trail.draw(r, chunks, set.color.cast<float>(), float(set.radius));
    }
  }
}

// ---- two-body orbit (thesis 5.1.2) ----

// A latitude-longitude sphere whose seam column is doubled, so an equirectangular texture
// wraps without a smeared strip (u = longitude / 2 pi, v = 1 at the north pole).
render::MeshData uvSphere(float radius, int slices, int stacks) {
  render::MeshData m;
  for (int j = 0; j <= stacks; ++j) {
    const float lat = kPi * (0.5f - float(j) / float(stacks));
    for (int i = 0; i <= slices; ++i) {
      const float lon = 2 * kPi * float(i) / float(slices);
      const render::Vec3f n(std::cos(lat) * std::cos(lon), std::sin(lat),
                            -std::cos(lat) * std::sin(lon));
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(i) / float(slices), 1 - float(j) / float(stacks));
    }
  }
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = std::uint32_t(j * (slices + 1) + i),
                          b = a + std::uint32_t(slices) + 1;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

// The sphere turned by `angle` about y and moved to `centre` (bodies spin as they orbit).
render::MeshData placed(const render::MeshData& sphere, float angle, const render::Vec3f& centre) {
  render::MeshData m = sphere;
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(angle, render::Vec3f::UnitY()).toRotationMatrix();
  for (size_t k = 0; k < m.positions.size(); ++k) {
    m.positions[k] = turn * sphere.positions[k] + centre;
    m.normals[k] = turn * sphere.normals[k];
  }
  return m;
}

// 900 stars on a sphere of radius 600: decoration, from a fixed seed.
const std::array<render::Vec3f, 900>& starField() {
  static const std::array<render::Vec3f, 900> stars = [] {
    std::array<render::Vec3f, 900> s;
    sim::Random rng(7);
    for (auto& star : s) star = 600.0f * rng.onSphere().cast<float>();
    return s;
  }();
  return stars;
}

// The scene's gravitational constant (its first gravitation force's), 1 without one.
double gravitationalConstant(const sim::Simulation& sim) {
  for (int k = 0; k < sim.forces().size(); ++k)
    if (const auto* g = dynamic_cast<const sim::PairwiseGravitation*>(&sim.forces()[k]))
      return g->G;
  return 1;
}

// The Kepler orbit of the relative motion r = x1 - x0 from the start state: energy
// e = v^2/2 - mu/r, semi-major axis a = -mu/(2e), eccentricity vector
// ((v^2 - mu/r) r - (r.v) v) / mu; mu = G (m0 + m1). For the camera and the predicted ellipse.
struct KeplerOrbit {
  bool bound = true;
  double a = 0, ecc = 0, share = 1;  // share: the planet's part of r about the centre of mass
  Eigen::Vector3d axis, normal, comVelocity, com0;

  KeplerOrbit(const SceneDemo& demo, double G) {
    const auto& ps = demo.particles();
    const Eigen::Vector3d x0 = demo.startPositions().col(0), x1 = demo.startPositions().col(1);
    const Eigen::Vector3d v0 = demo.startVelocities().col(0), v1 = demo.startVelocities().col(1);
    const double mu = G * (ps.mass(0) + ps.mass(1));
    const Eigen::Vector3d r = x1 - x0, v = v1 - v0;
    const double energy = v.squaredNorm() / 2 - mu / r.norm();
    bound = energy < 0;
    a = bound ? -mu / (2 * energy) : r.norm();
    const Eigen::Vector3d e = ((v.squaredNorm() - mu / r.norm()) * r - r.dot(v) * v) / mu;
    ecc = e.norm();
    axis = (ecc > 1e-9 ? e / ecc : r.normalized());
    normal = r.cross(v).normalized();
    share = ps.mass(0) / (ps.mass(0) + ps.mass(1));
    comVelocity = (ps.mass(0) * v0 + ps.mass(1) * v1) / (ps.mass(0) + ps.mass(1));
    com0 = (ps.mass(0) * x0 + ps.mass(1) * x1) / (ps.mass(0) + ps.mass(1));
  }
  Eigen::Vector3d centreOfMass(double t) const { return com0 + comVelocity * t; }
};

// The planet's ellipse about the centre of mass, r(th) = a (1 - e^2) / (1 + e cos th), dashed.
void drawPredictedOrbit(render::Renderer& r, const KeplerOrbit& o, double t) {
  const Eigen::Vector3d side = o.normal.cross(o.axis), com = o.centreOfMass(t);
  std::vector<render::Vec3f> ends;
  const int n = 180;
  for (int k = 0; k < n; k += 2) {  // dashed: every other segment
    for (int end = 0; end < 2; ++end) {
      const double th = 2 * 3.141592653589793 * (k + end) / n;
      const double radius = o.a * (1 - o.ecc * o.ecc) / (1 + o.ecc * std::cos(th));
      ends.push_back(
          (com + o.share * radius * (std::cos(th) * o.axis + std::sin(th) * side)).cast<float>());
    }
  }
  r.drawLines(ends, {0.55f, 0.6f, 0.7f, 0.35f}, 1.0f);
}

}  // namespace

void twoBodyOrbitView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const auto& ps = demo.particles();
  if (ps.size() < 2)
    throw std::runtime_error("view 'two-body-orbit' draws particles 0 and 1; the scene has " +
                             std::to_string(ps.size()));
  const auto& merges = demo.scene().merges;
  // The sun is as large as the distance the planet falls in at; merged: since when.
  const double impact = merges.empty() ? 1.0 : merges.front()->distance;
  const bool merged = !merges.empty() && merges.front()->any();
  const double mergeTime =
      merged ? *std::max_element(merges.front()->times.begin(), merges.front()->times.end()) : 0.0;
  const KeplerOrbit orbit(demo, gravitationalConstant(demo.simulation()));
  const double time = demo.time();

  const float azimuth = 20 + 3 * float(time);  // a slow turn, from simulated time
  render::Camera camera;
  if (orbit.bound || merged) {
    const Eigen::Vector3d centre =
        orbit.centreOfMass(time) - orbit.share * orbit.a * orbit.ecc * orbit.axis;
    camera = render::Camera::orbit(centre.cast<float>(),
                                   float(2.5 * orbit.a * (1 + 0.3 * orbit.ecc)), azimuth, 38);
  } else {  // escaping: keep both in view as they part
    const Eigen::Vector3d mid = 0.5 * (ps.position(0) + ps.position(1));
    const double gap = (ps.position(1) - ps.position(0)).norm();
    camera =
        render::Camera::orbit(mid.cast<float>(), float(std::max(30.0, 2.6 * gap)), azimuth, 38);
  }

  const render::Vec3f sun = ps.position(0).cast<float>(), planet = ps.position(1).cast<float>();
  const float t = float(time);
  render::Light light;  // the sun lights the planet
  light.direction = (planet - sun).normalized();
  light.ambient = 0.2f;
  r.beginFrame(camera, render::Background{{0.02f, 0.02f, 0.05f, 1}, {0, 0, 0.01f, 1}}, light);
  const auto& stars = starField();
  r.drawPoints({stars.data(), 600}, 1.5f, {0.7f, 0.75f, 0.9f, 0.6f});
  r.drawPoints({stars.data() + 600, 300}, 2.5f, {0.9f, 0.92f, 1.0f, 0.9f});

  if (orbit.bound && orbit.ecc < 0.999 && orbit.normal.norm() > 0.5)  // not radial
    drawPredictedOrbit(r, orbit, time);
  drawFadingTrails(r, demo, 10);  // fading from the planet back
  render::Material sunLook;
  sunLook.texture = &r.texture(c.assets.file("textures/sun.png"));
  sunLook.lit = false;
  r.drawMesh(placed(uvSphere(float(impact), 48, 24), 0.15f * t, sun), sunLook);
  render::Material planetLook;
  planetLook.texture = &r.texture(c.assets.file("textures/planet.png"));
  planetLook.specular = 0.15f;
  if (!merged) r.drawMesh(placed(uvSphere(0.55f, 32, 16), 0.8f * t, planet), planetLook);

  const std::array<render::Vec3f, 1> at{sun};
  const std::array<render::Color, 1> glow{render::Color(1.0f, 0.65f, 0.25f, 0.55f)};
  const float radius = float(impact);
  r.drawSprites(at, glow, 7 * radius, nullptr, render::Blend::Additive);
  if (merged) {  // the impact: a flash that fades over two seconds
    const float fade = std::max(0.0f, 1 - float(time - mergeTime) / 2);
    const std::array<render::Color, 1> flash{render::Color(1, 0.9f, 0.7f, fade)};
    const std::array<render::Vec3f, 1> where{planet};
    if (fade > 0)
      r.drawSprites(where, flash, 12 * radius * (1.5f - fade), nullptr, render::Blend::Additive);
  }
  drawParticleOverlays(r, demo.simulation(), c.overlays, float(demo.scene().look.overlayScale));
}

// ---- bounce (thesis 5.1.4) ----

namespace {

// A flat disc just above the plane: a particle's shadow, a cue to its height.
render::MeshData disc(const render::Vec3f& centre, float radius) {
  render::MeshData m;
  m.positions.push_back(centre);
  const int sides = 24;
  for (int k = 0; k < sides; ++k) {
    const float a = 2 * kPi * float(k) / float(sides);
    m.positions.push_back(centre + radius * render::Vec3f(std::cos(a), 0, std::sin(a)));
    m.indices.insert(m.indices.end(),
                     {0u, std::uint32_t(k + 1), std::uint32_t((k + 1) % sides + 1)});
  }
  m.normals.assign(m.positions.size(), render::Vec3f::UnitY());
  return m;
}

// A collider triangle: translucent glass (the particle shows through it), thin posts under
// its corners to show how high it floats, and its edges.
void drawGlassTriangle(render::Renderer& r, const sim::Mesh& mesh, const std::array<int, 3>& t) {
  const sim::Triangle triangle(mesh.vertices[size_t(t[0])], mesh.vertices[size_t(t[1])],
                               mesh.vertices[size_t(t[2])]);
  render::MeshData tri;
  tri.positions = {triangle.p1().cast<float>(), triangle.p2().cast<float>(),
                   triangle.p3().cast<float>()};
  tri.normals.assign(3, triangle.plane().n.cast<float>());
  tri.indices = {0, 1, 2};
  render::Material glass;
  glass.color = {0.35f, 0.7f, 1.0f, 0.5f};
  glass.specular = 0.5f;
  r.drawMesh(tri, glass);
  std::vector<render::Vec3f> posts;
  for (const auto& corner : tri.positions)
    posts.insert(posts.end(), {corner, {corner.x(), 0, corner.z()}});
  r.drawLines(posts, {0.6f, 0.65f, 0.7f, 0.5f}, 1.5f);
  r.drawLines(std::vector<render::Vec3f>{tri.positions[0], tri.positions[1], tri.positions[1],
                                         tri.positions[2], tri.positions[2], tri.positions[0]},
              {0.75f, 0.9f, 1.0f, 0.9f}, 2);
}

}  // namespace

void bounceView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const auto x = toFloat(demo.particles().positions());
  if (x.empty()) throw std::runtime_error("view 'bounce' follows particle 0; the scene has none");
  const render::Vec3f& first = x.front();
  // Frame the triangle and the fall, follow the particle as it travels along +z, sway.
  const render::Vec3f target(0, 0.55f * 50 + 0.45f * std::min(first.y(), 70.0f),
                             0.5f * 20 + 0.5f * std::max(first.z(), 0.0f));
  const float azimuth = 60 + 20 * std::sin(0.12f * float(demo.time()));
  r.beginFrame(render::Camera::orbit(target, 165, azimuth, 20));
  r.drawGround(0, 220, 10);
  // The plane's axes in red, as the thesis's figure 6.4 draws the plane y = 0.
  r.drawLines(
      std::vector<render::Vec3f>{
          {-200, 0.05f, 0}, {200, 0.05f, 0}, {0, 0.05f, -200}, {0, 0.05f, 200}},
      {0.9f, 0.15f, 0.1f, 0.9f}, 2);
  render::Material shadow;
  shadow.color = {0, 0, 0, 0.45f};
  shadow.lit = false;
  for (const auto& p : x) r.drawMesh(disc({p.x(), 0.08f, p.z()}, 2.2f), shadow);

  r.drawSpheres(x, 1.3f, {1.0f, 0.72f, 0.2f, 1});
  drawFadingTrails(r, demo, 5);
  drawParticleOverlays(r, demo.simulation(), c.overlays, float(demo.scene().look.overlayScale));
  // The colliders last: translucent, so the particle shows through them.
  for (const auto& shape : demo.scene().colliderShapes)
    if (shape.mesh)
      for (const auto& t : shape.mesh->triangles) drawGlassTriangle(r, *shape.mesh, t);
}

// ---- turntable (thesis 5.3) ----

void turntableView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const auto& ps = demo.particles();
  const float azimuth = 35.0f + 4.0f * float(demo.time());  // about one turn per minute simulated
  r.beginFrame(render::Camera::orbit({0, 0, 0}, 235, azimuth, 22),
               render::Background{{0.20f, 0.22f, 0.28f, 1}, {0.05f, 0.05f, 0.07f, 1}},
               render::Light{{-0.5f, -0.9f, -0.4f}, {1, 1, 1}, 0.3f});
  for (const auto& set : demo.scene().sets) {
    if (set.style != "surface" || !set.mesh) continue;
    sim::Mesh shape = *set.mesh;
    sim::updateMeshFromParticles(shape, ps, {set.first, set.count});
    render::Material skin;
    if (!set.texture.empty()) skin.texture = &r.texture(set.texture);
    skin.color = set.color.cast<float>();
    skin.specular = 0.35f;
    r.drawMesh(toMeshData(shape), skin);
  }
  if (c.overlays.field) {
    for (const auto* field : demo.scene().fields) {
      drawFieldBox(r, *field);
      // The equatorial layer, within the sphere the grid inscribes: inside the sphere the
      // vectors point out, outside they point in.
      drawFieldArrows(r, *field, {4, 1, 98}, 6.0f);
    }
  }
  if (c.overlays.springs)
    for (const auto* springs : demo.scene().springs) drawSprings(r, ps, *springs, 1.0f);
  drawParticleOverlays(r, demo.simulation(), c.overlays, float(demo.scene().look.overlayScale));
}

}  // namespace opensim::demos
