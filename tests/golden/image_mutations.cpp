#include "tests/golden/image_mutations.h"

#include <algorithm>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

namespace opensim::golden {

int sceneTop(const image::Image& img) {
  return img.height / 4;
}

namespace {
bool samePixel(const std::uint8_t* a, const std::uint8_t* b) {
  return std::equal(a, a + 4, b);
}
int countChanged(const image::Image& before, const image::Image& after) {
  int n = 0;
  for (int y = 0; y < before.height; ++y)
    for (int x = 0; x < before.width; ++x) n += !samePixel(before.pixel(x, y), after.pixel(x, y));
  return n;
}
}  // namespace

int changeFewPixels(image::Image& img, int count) {
  const image::Image before = img;
  const int top = sceneTop(img), h = img.height - top;
  for (int i = 0; i < count; ++i) {
    // Spread along a diagonal of the scene, away from the borders.
    const int x = img.width * (i + 1) / (count + 1), y = top + h * (i + 1) / (count + 1);
    std::uint8_t* p = img.pixel(x, y);
    for (int c = 0; c < 3; ++c) p[c] = p[c] < 128 ? 255 : 0;
  }
  return countChanged(before, img);
}

int shiftScene(image::Image& img, int pixels) {
  const image::Image before = img;
  for (int y = sceneTop(img); y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* src = before.pixel(std::max(0, x - pixels), y);
      std::copy(src, src + 4, img.pixel(x, y));
    }
  return countChanged(before, img);
}

int rotateColours(image::Image& img) {
  int n = 0;
  for (int y = sceneTop(img); y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const auto [lo, hi] = std::minmax({p[0], p[1], p[2]});
      if (hi - lo < 32) continue;
      const std::uint8_t r = p[0];
      p[0] = p[1];
      p[1] = p[2];
      p[2] = r;
      ++n;
    }
  return n;
}

int addRoundingNoise(image::Image& img, int levels, unsigned seed) {
  const image::Image before = img;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> delta(-levels, levels);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // renders are opaque: alpha is exact
    img.rgba[i] = std::uint8_t(std::clamp(int(img.rgba[i]) + delta(rng), 0, 255));
  }
  return countChanged(before, img);
}

int flipEdgeSamples(image::Image& img, int count) {
  const image::Image before = img;
  std::vector<std::pair<int, int>> edges;  // (contrast, pixel index)
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x + 1 < img.width; ++x) {
      int contrast = 0;
      for (int c = 0; c < 3; ++c)
        contrast = std::max(contrast, std::abs(before.pixel(x, y)[c] - before.pixel(x + 1, y)[c]));
      edges.emplace_back(contrast, y * img.width + x);
    }
  count = std::min<int>(count, int(edges.size()));
  std::partial_sort(edges.begin(), edges.begin() + count, edges.end(), std::greater<>());
  for (int i = 0; i < count; ++i) {
    const int x = edges[size_t(i)].second % img.width, y = edges[size_t(i)].second / img.width;
    const std::uint8_t* n = before.pixel(x + 1, y);
    std::uint8_t* p = img.pixel(x, y);
    for (int c = 0; c < 4; ++c) p[c] = std::uint8_t(p[c] + (int(n[c]) - int(p[c])) / 4);
  }
  return countChanged(before, img);
}

}  // namespace opensim::golden
