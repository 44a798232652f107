// The views of thesis 5.2's water, explosion and fireworks (a scene's [look] view): what each
// draws beyond its sets' styles. Their numbers are the demos' own look, kept from the C++
// classes they replace, so the stills stay the same pixels.
#include "demos/water_fire_views.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "demos/drawing.h"
#include "sim/random.h"
#include "sim/spring_system.h"

namespace opensim::demos {
namespace {

// The first set drawn as a mesh surface, or null.
const scene::SetLook* meshSet(const scene::Scene& s) {
  for (const auto& set : s.sets)
    if (set.mesh) return &set;
  return nullptr;
}

const render::Texture* textureOf(render::Renderer& r, const scene::SetLook& set) {
  return set.texture.empty() ? nullptr : &r.texture(set.texture);
}

// The pool: a square grid's corners as a rim, and walls down from it (a ground plane would
// cost far more to shade than these few pixels).
void drawPool(render::Renderer& r, const render::Texture& tiles, const sim::ParticleSystem& ps,
              const scene::SetLook& grid) {
  constexpr float kPoolDepth = 150.0f / 8;  // square tiles
  const auto& x = ps.positions();
  const int side = int(std::lround(std::sqrt(double(grid.count))));
  const int corners[5] = {0, side - 1, grid.count - 1, grid.count - side, 0};
  std::vector<render::Vec3f> rim;
  render::MeshData walls;
  for (int edge = 0; edge < 4; ++edge) {
    const render::Vec3f a = x.col(grid.first + corners[edge]).cast<float>();
    const render::Vec3f b = x.col(grid.first + corners[edge + 1]).cast<float>();
    rim.push_back(a + render::Vec3f(0, 0.8f, 0));
    rim.push_back(b + render::Vec3f(0, 0.8f, 0));
    const render::Vec3f down(0, -kPoolDepth, 0);
    const render::Vec3f outward = (a + b).normalized();  // the pool is centred on the origin
    const auto first = static_cast<std::uint32_t>(walls.positions.size());
    const render::Vec3f quad[4] = {a, b, b + down, a + down};
    const Eigen::Vector2f uv[4] = {{0, 0.25f}, {2, 0.25f}, {2, 0}, {0, 0}};  // 16 x 2 tiles
    for (int k = 0; k < 4; ++k) {
      walls.positions.push_back(quad[k]);
      walls.normals.push_back(outward);
      walls.uvs.push_back(uv[k]);
    }
    for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) walls.indices.push_back(first + k);
  }
  render::Material stone;
  stone.texture = &tiles;
  stone.color = {0.62f, 0.7f, 0.78f, 1};
  stone.specular = 0.1f;
  r.drawMesh(walls, stone);
  r.drawLines(rim, {0.75f, 0.8f, 0.85f, 1}, 3);
}

// A truncated cone standing on y = -height: crater radius `top` at y = 0, foot radius `foot`.
render::MeshData cone(float top, float foot, float height) {
  render::MeshData m;
  const int sides = 40;
  const float slope = (foot - top) / height;
  for (int k = 0; k <= sides; ++k) {
    const float a = 2 * 3.14159265f * float(k) / float(sides);
    const render::Vec3f out(std::cos(a), 0, std::sin(a));
    const render::Vec3f n = (out + render::Vec3f(0, slope, 0)).normalized();
    m.positions.push_back(top * out);
    m.positions.push_back(foot * out - render::Vec3f(0, height, 0));
    m.normals.insert(m.normals.end(), {n, n});
  }
  for (std::uint32_t k = 0; k < std::uint32_t(sides); ++k) {
    const std::uint32_t a = 2 * k;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  return m;
}

// `stops` evenly spaced over a remaining life of [0, 1] (life units), joined linearly.
render::Color byRemainingLife(const std::vector<render::Color>& stops, float life) {
  if (stops.empty()) return {1, 1, 1, 1};
  if (stops.size() == 1) return stops.front();
  const int last = int(stops.size()) - 1;
  const float s = std::clamp(life, 0.0f, 1.0f) * float(last);
  const int k = std::min(int(s), last - 1);
  return stops[size_t(k)] + (stops[size_t(k + 1)] - stops[size_t(k)]) * (s - float(k));
}

}  // namespace

void waterPoolView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  // A slow orbit at an angle, with the sun low behind the water and turning with the camera:
  // its reflection (specular highlights) shows every slope the waves make.
  const float azimuth = 25.0f + 9.0f * float(demo.time());
  const float sun = (azimuth + 8.0f) * 3.14159265f / 180.0f, sunElevation = 0.36f;
  const render::Vec3f towardsCamera(std::sin(sun), 0, std::cos(sun));
  const render::Vec3f sunTravel =
      std::cos(sunElevation) * towardsCamera - render::Vec3f(0, std::sin(sunElevation), 0);
  r.beginFrame(render::Camera::orbit({0, -4, 0}, 200, azimuth, 22),
               render::Background{{0.10f, 0.16f, 0.24f, 1}, {0.01f, 0.03f, 0.06f, 1}},
               render::Light{sunTravel, {1, 0.96f, 0.88f}, 0.35f});
  const scene::SetLook* grid = meshSet(demo.scene());
  if (grid) {
    // openGLOutput.render(mesh, ...): the mesh follows its particles.
    sim::Mesh surface = *grid->mesh;
    sim::updateMeshFromParticles(surface, demo.particles(), {grid->first, grid->count});
    const render::MeshData data = toMeshData(surface);
    render::Material water;
    water.texture = textureOf(r, *grid);
    water.specular = 0.5f;
    water.shininess = 180;
    r.drawMesh(data, water);
    drawPool(r, r.texture(c.assets.file("textures/checker.png")), demo.particles(), *grid);
    if (c.overlays.springs) {
      // Lifted along the normals so the lines are not buried in the surface they lie on.
      std::vector<render::Vec3f> ends;
      const auto inGrid = [&](int i) { return i >= grid->first && i < grid->first + grid->count; };
      for (const auto* springs : demo.scene().springs)
        for (const auto& s : springs->springs()) {
          if (!inGrid(s.i) || !inGrid(s.j)) continue;
          const auto a = size_t(s.i - grid->first), b = size_t(s.j - grid->first);
          ends.push_back(data.positions[a] + 0.6f * data.normals[a]);
          ends.push_back(data.positions[b] + 0.6f * data.normals[b]);
        }
      r.drawLines(ends, render::palette::spring, 1.5f);
    }
  }
  drawParticleOverlays(r, demo.simulation(), c.overlays, 25.0f);
}

void explosionCloudView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const scene::TimedEvent* burst = nullptr;  // the first scatter event: the explosion
  for (const auto& e : demo.scene().events)
    if (e.kind == "scatter") {
      burst = &e;
      break;
    }
  // The cloud's width when the next burst comes (at most 4 s after the last) is look.size.
  const double period = burst && burst->every > 0 ? std::min(burst->every, 4.0) : 4.0;
  const float reach = float(demo.scene().look.size / 2);  // the cloud's half-size
  const float azimuth = 25 + 6 * float(demo.time());
  r.beginFrame(render::Camera::orbit({0, 0, 0}, 3.0f * reach, azimuth, 15),
               render::Background{{0.03f, 0.03f, 0.06f, 1}, {0, 0, 0, 1}});
  // A night sky instead of a ground (a ground would double the frame's fill cost).
  static const std::array<render::Vec3f, 700> stars = [] {
    std::array<render::Vec3f, 700> out;
    sim::Random sky(11);  // decoration only: its own fixed seed, never the physics' stream
    for (auto& s : out) s = 4000.0f * sky.onSphere().cast<float>();
    return out;
  }();
  r.drawPoints(stars, 2.0f, {0.75f, 0.8f, 0.95f, 0.7f});
  if (!burst || std::isnan(burst->last)) return;  // nothing has happened yet

  const double age = demo.time() - burst->last;  // seconds since the last burst
  // Hot white-yellow at the burst, cooling through orange to a dim red, fading out.
  const float t = float(age / period);
  const float heat = std::exp(-2.2f * t), fade = std::max(0.0f, 1 - t * t * t);
  const render::Color hot(1.0f, 0.92f, 0.7f, 1), cool(0.95f, 0.25f, 0.06f, 1);
  // The cube the cloud fills, half-size velocity_max t (what the test checks): a faint outline.
  const float half = float(burst->velocityMax.x() * age);
  std::vector<render::Vec3f> edges;
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 4; ++k) {
      render::Vec3f a(0, 0, 0);
      a[(axis + 1) % 3] = (k & 1) ? half : -half;
      a[(axis + 2) % 3] = (k & 2) ? half : -half;
      render::Vec3f b = a;
      a[axis] = -half;
      b[axis] = half;
      edges.insert(edges.end(), {a, b});
    }
  }
  r.drawLines(edges, {0.9f, 0.5f, 0.3f, 0.25f * fade}, 1);
  const auto x = toFloat(demo.particles().positions());
  for (const auto& set : demo.scene().sets) {
    if (set.style == "none" || set.count == 0) continue;
    std::vector<render::Color> colours(size_t(set.count));
    for (size_t i = 0; i < colours.size(); ++i) {
      const float flicker = 0.65f + 0.35f * float((i * 2654435761u) % 1000) / 1000.0f;
      render::Color col = cool + (hot - cool) * heat;
      col.w() = fade * flicker;
      colours[i] = col;
    }
    r.drawSprites({x.data() + set.first, size_t(set.count)}, colours,
                  0.075f * reach * (1 + 0.5f * t), textureOf(r, set), render::Blend::Additive);
  }
  if (age < 0.5) {  // the flash of the burst itself
    const std::array<render::Vec3f, 1> origin{render::Vec3f::Zero()};
    const std::array<render::Color, 1> flash{render::Color(1, 0.9f, 0.7f, float(1 - 2 * age))};
    r.drawSprites(origin, flash, 0.9f * reach, nullptr, render::Blend::Additive);
  }
  drawParticleOverlays(r, demo.simulation(), c.overlays, 0.2f * reach);
}

void volcanoView(const SceneDemo& demo, DrawContext& c) {
  auto& r = c.renderer;
  const float height = float(demo.scene().look.size);
  const float azimuth = 30 + 5 * float(demo.time());
  render::Light light;  // low and from the camera's side, so the cone's flanks shade
  const float side = (azimuth + 75) * 3.14159265f / 180;
  light.direction = -render::Vec3f(std::sin(side), 0.5f, std::cos(side)).normalized();
  light.ambient = 0.15f;
  r.beginFrame(render::Camera::orbit({0, 0.33f * height, 0}, 1.5f * height, azimuth, 9),
               render::Background{{0.02f, 0.02f, 0.05f, 1}, {0.07f, 0.035f, 0.03f, 1}}, light);
  // The volcano: a dark truncated cone whose crater is the origin, on the ground.
  const float base = 0.15f * height;
  r.drawGround(-base, 3 * height, height / 8, {0.12f, 0.11f, 0.11f, 1});
  render::Material rock;
  rock.color = {0.3f, 0.24f, 0.21f, 1};
  rock.specular = 0.05f;
  r.drawMesh(cone(0.03f * height, 1.7f * base, base), rock);

  // Each emitter's living sparks, coloured by their remaining life through its `colors`.
  const auto& ps = demo.particles();
  for (const auto& set : demo.scene().sets) {
    if (!set.emitter) continue;
    std::vector<render::Color> stops;
    for (const auto& s : set.colors) stops.push_back(s.cast<float>());
    std::vector<render::Vec3f> x;
    std::vector<render::Color> colours;
    for (int k = 0; k < set.count; ++k) {
      if (!set.emitter->alive(k)) continue;
      x.push_back(ps.position(set.first + k).cast<float>());
      colours.push_back(byRemainingLife(stops, float(ps.lifetime(set.first + k))));
    }
    r.drawSprites(x, colours, 0.047f * height, textureOf(r, set), render::Blend::Additive);
  }
  // The crater glows.
  const std::array<render::Vec3f, 1> mouth{render::Vec3f(0, 0.02f * height, 0)};
  const std::array<render::Color, 1> glow{render::Color(1, 0.55f, 0.18f, 0.9f)};
  r.drawSprites(mouth, glow, 0.16f * height, nullptr, render::Blend::Additive);
  drawParticleOverlays(r, demo.simulation(), c.overlays, 0.1f * height);
}

}  // namespace opensim::demos
