#include "tests/render/test_scenes.h"

#include <cmath>
#include <cstdio>

namespace opensim::render::testing {

Camera frontCamera(float distance) {
  Camera c;
  c.eye = {0, 0, distance};
  c.target = {0, 0, 0};
  c.fovyDegrees = 90;
  c.nearPlane = 0.1f;
  c.farPlane = 100;
  return c;
}

Background blackBackground() {
  return {{0, 0, 0, 1}, {0, 0, 0, 1}};
}

image::Image checkerImage(int cells, int cellPixels, const std::uint8_t a[4],
                          const std::uint8_t b[4]) {
  image::Image img(cells * cellPixels, cells * cellPixels);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* c = ((x / cellPixels + y / cellPixels) % 2 == 0) ? a : b;
      std::copy(c, c + 4, img.pixel(x, y));
    }
  }
  return img;
}

MeshData waveGrid(int n, float size, float wave, float t) {
  MeshData m;
  const float step = size / static_cast<float>(n - 1);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float x = -size / 2 + step * static_cast<float>(i);
      const float z = -size / 2 + step * static_cast<float>(j);
      const float k = 6.2831853f / size * 2;
      const float phase = k * (x + z) - 2 * t;
      m.positions.emplace_back(x, wave * std::sin(phase), z);
      // Normal of y = wave sin(k (x + z) - 2t): (-dy/dx, 1, -dy/dz), normalised.
      const float slope = wave * k * std::cos(phase);
      m.normals.push_back(Vec3f(-slope, 1, -slope).normalized());
      m.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(n - 1),
                         static_cast<float>(j) / static_cast<float>(n - 1));
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * n + i);
      const auto un = static_cast<std::uint32_t>(n);
      m.indices.insert(m.indices.end(), {a, a + un, a + 1, a + 1, a + un, a + un + 1});
    }
  }
  return m;
}

ShowcaseScene::ShowcaseScene(Renderer& renderer) : renderer_(renderer) {
  const std::uint8_t light[4] = {230, 225, 210, 255}, dark[4] = {60, 110, 170, 255};
  checker_ = std::make_unique<Texture>(checkerImage(8, 16, light, dark));
}

void ShowcaseScene::draw(double time) {
  const auto t = static_cast<float>(time);
  Renderer& r = renderer_;
  r.beginFrame(Camera::orbit({0, 15, 0}, 150, 25 + 10 * t, 22));
  r.drawGround(-5, 300, 10);
  MeshData cloth = waveGrid(24, 60, 3, t);
  for (Vec3f& p : cloth.positions) p += Vec3f(-35, 25, 0);
  Material clothMaterial;
  clothMaterial.texture = checker_.get();
  r.drawMesh(cloth, clothMaterial);

  std::vector<Vec3f> beads;
  for (int i = 0; i < 6; ++i) {
    const float a = 1.1f * static_cast<float>(i) + t;
    beads.emplace_back(30 + 12 * std::cos(a), 10 + 3 * static_cast<float>(i), 12 * std::sin(a));
  }
  std::vector<Vec3f> springs;
  for (size_t i = 0; i + 1 < beads.size(); ++i) {
    springs.push_back(beads[i]);
    springs.push_back(beads[i + 1]);
  }
  r.drawLines(springs, palette::spring, 3);
  r.drawSpheres(beads, 3, {0.85f, 0.85f, 0.9f, 1});
  std::vector<Vec3f> velocities, forces;
  for (const Vec3f& b : beads) {
    velocities.emplace_back(-(b.z()), 0, b.x() - 30);
    forces.emplace_back(0, -9, 0);
  }
  r.drawArrows(beads, velocities, 0.6f, palette::velocity);
  r.drawArrows(beads, forces, 1.0f, palette::force);

  std::vector<Vec3f> fire;
  std::vector<Color> colours;
  for (int i = 0; i < 400; ++i) {
    const float u = static_cast<float>(i) * 0.618034f, h = std::fmod(u * 7.1f + t * 20, 40.f);
    const float radius = 8 * (1 - h / 40);
    fire.emplace_back(radius * std::cos(u * 6.28f), h, -40 + radius * std::sin(u * 6.28f));
    colours.emplace_back(1, 0.55f + 0.4f * (1 - h / 40), 0.25f, 0.12f * (1 - h / 40) + 0.02f);
  }
  r.drawSprites(fire, colours, 10, nullptr, Blend::Additive);

  char caption[64];
  std::snprintf(caption, sizeof caption, "showcase  t = %.2f s  RK4", time);
  r.drawText(8, 8, caption, static_cast<float>(r.height()) / 18, palette::text);
}

}  // namespace opensim::render::testing
