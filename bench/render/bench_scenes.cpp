#include "bench/render/bench_scenes.h"

#include <cmath>
#include <cstdint>

namespace opensim::render::bench {
namespace {

// A fixed linear congruential sequence: the same workload in every run.
struct Lcg {
  std::uint32_t state;
  float next() {  // [0, 1)
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  }
};

class Sprites : public Workload {
 public:
  explicit Sprites(int count) : count_(count) { name = "sprites_" + std::to_string(count); }
  void drawFrame(Renderer& r, int frame) override {
    r.beginFrame(benchCamera());
    const std::vector<Vec3f> centres = spriteCentres(count_, frame);
    r.drawSprites(centres, std::span(&kSpriteColour, 1), kSpriteSize, &r.softSpot(),
                  Blend::Additive);
  }

 private:
  int count_;
};

class Mesh : public Workload {
 public:
  explicit Mesh(int n) : n_(n) { name = "mesh_" + std::to_string(n) + "x" + std::to_string(n); }
  void drawFrame(Renderer& r, int frame) override {
    if (!checker_) {
      image::Image img(128, 128);
      for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 128; ++x) {
          std::uint8_t* p = img.pixel(x, y);
          const bool light = ((x / 16) + (y / 16)) % 2 == 0;
          p[0] = light ? 230 : 60;
          p[1] = light ? 225 : 110;
          p[2] = light ? 210 : 170;
          p[3] = 255;
        }
      }
      checker_ = std::make_unique<Texture>(img);
    }
    const float t = static_cast<float>(frame) / 30;
    MeshData m;
    const float size = 150, step = size / static_cast<float>(n_ - 1);
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < n_; ++i) {
        const float x = -size / 2 + step * static_cast<float>(i);
        const float z = -size / 2 + step * static_cast<float>(j);
        const float phase = 0.08f * (x + z) - 2 * t, slope = 5 * 0.08f * std::cos(phase);
        m.positions.emplace_back(x, 5 * std::sin(phase), z);
        m.normals.push_back(Vec3f(-slope, 1, -slope).normalized());
        m.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(n_ - 1),
                           static_cast<float>(j) / static_cast<float>(n_ - 1));
      }
    }
    for (int j = 0; j + 1 < n_; ++j) {
      for (int i = 0; i + 1 < n_; ++i) {
        const auto a = static_cast<std::uint32_t>(j * n_ + i), un = static_cast<std::uint32_t>(n_);
        m.indices.insert(m.indices.end(), {a, a + un, a + 1, a + 1, a + un, a + un + 1});
      }
    }
    r.beginFrame(Camera::orbit({0, 0, 0}, 170, 30, 35));
    Material material;
    material.texture = checker_.get();
    r.drawMesh(m, material);
  }

 private:
  int n_;
  std::unique_ptr<Texture> checker_;
};

class Lines : public Workload {
 public:
  explicit Lines(int count) : count_(count) {
    name = "lines_" + std::to_string(count);
    Lcg rng{7};
    for (int i = 0; i < count_; ++i) {
      const Vec3f a(280 * rng.next() - 140, 160 * rng.next() - 80, 100 * rng.next() - 50);
      const Vec3f d(rng.next() - 0.5f, rng.next() - 0.5f, rng.next() - 0.5f);
      base_.push_back(a);
      base_.push_back(a + 12 * d);
    }
  }
  void drawFrame(Renderer& r, int frame) override {
    Camera c = benchCamera();
    c = Camera::orbit(c.target, (c.eye - c.target).norm(), static_cast<float>(frame), 0);
    r.beginFrame(c);
    r.drawLines(base_, palette::spring, 2);
  }

 private:
  int count_;
  std::vector<Vec3f> base_;
};

}  // namespace

Camera benchCamera() {
  Camera c;
  c.eye = {0, 0, 200};
  c.target = {0, 0, 0};
  return c;
}

std::vector<Vec3f> spriteCentres(int count, int frame) {
  Lcg rng{12345};
  const float t = static_cast<float>(frame) / 30;
  std::vector<Vec3f> centres;
  centres.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const Vec3f p(280 * rng.next() - 140, 160 * rng.next() - 80, 100 * rng.next() - 50);
    const Vec3f v(rng.next() - 0.5f, rng.next() - 0.5f, rng.next() - 0.5f);
    centres.push_back(p + 10 * t * v);
  }
  return centres;
}

std::unique_ptr<Workload> spritesWorkload(int count) {
  return std::make_unique<Sprites>(count);
}
std::unique_ptr<Workload> meshWorkload(int n) {
  return std::make_unique<Mesh>(n);
}
std::unique_ptr<Workload> linesWorkload(int count) {
  return std::make_unique<Lines>(count);
}

}  // namespace opensim::render::bench
