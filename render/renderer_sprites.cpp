// Instanced screen-facing geometry: sprites, points, lines and arrows.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "render/renderer_impl.h"

namespace opensim::render {
namespace {

void requireFiniteWidth(float w, const char* call) {
  if (!(w > 0) || !std::isfinite(w)) {
    throw RenderError(std::string(call) + ": width " + std::to_string(w) + " pixels, expected > 0");
  }
}

}  // namespace

void Renderer::drawSprites(std::span<const Vec3f> centres, std::span<const Color> colours,
                           float size, const Texture* tex, Blend blend, SpritePath path) {
  Impl& s = *impl_;
  s.requireFrame("drawSprites");
  requireFinite(centres, "drawSprites", "centre");
  if (colours.size() != 1 && colours.size() != centres.size()) {
    throw RenderError("drawSprites: " + std::to_string(colours.size()) + " colours for " +
                      std::to_string(centres.size()) + " sprites (expected 1 or one each)");
  }
  if (!(size > 0) || !std::isfinite(size)) {
    throw RenderError("drawSprites: size " + std::to_string(size) + ", expected > 0");
  }
  if (centres.empty()) return;
  const bool splat = blend == Blend::Additive && path != SpritePath::Gl &&
                     (path == SpritePath::Splat || centres.size() >= kSplatRule.minCount);
  if (!splat) return s.drawSpritesGl(centres, colours, size, tex, blend);
  const float maxPixels =
      path == SpritePath::Splat ? std::numeric_limits<float>::infinity() : kSplatRule.maxPixels;
  const std::vector<std::uint32_t> left =
      s.splatSprites(centres, colours, size, tex ? *tex : *s.softSpot, maxPixels);
  if (left.empty()) return;
  std::vector<Vec3f> bigCentres;
  std::vector<Color> bigColours;
  bigCentres.reserve(left.size());
  for (std::uint32_t i : left) bigCentres.push_back(centres[i]);
  if (colours.size() == 1) {
    bigColours.push_back(colours[0]);
  } else {
    for (std::uint32_t i : left) bigColours.push_back(colours[i]);
  }
  s.drawSpritesGl(bigCentres, bigColours, size, tex, blend);
}

void Renderer::Impl::drawSpritesGl(std::span<const Vec3f> centres, std::span<const Color> colours,
                                   float size, const Texture* tex, Blend blend) {
  Impl& s = *this;
  glBindVertexArray(s.spriteVao);
  if (blend == Blend::Alpha) {
    // Back to front along the view direction, so nearer sprites blend over farther ones.
    std::vector<float> depth(centres.size());
    const Eigen::RowVector4f viewZ = s.view.row(2);
    for (size_t i = 0; i < centres.size(); ++i)
      depth[i] = viewZ.head<3>().dot(centres[i]) + viewZ(3);
    std::vector<std::uint32_t> order(centres.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return depth[a] < depth[b]; });
    std::vector<Vec3f> sortedCentres(centres.size());
    for (size_t i = 0; i < order.size(); ++i) sortedCentres[i] = centres[order[i]];
    streamBuffer(GL_ARRAY_BUFFER, s.spriteCentres, sortedCentres.data(),
                 sortedCentres.size() * sizeof(Vec3f));
    if (colours.size() > 1) {
      std::vector<Color> sortedColours(colours.size());
      for (size_t i = 0; i < order.size(); ++i) sortedColours[i] = colours[order[i]];
      streamBuffer(GL_ARRAY_BUFFER, s.spriteColours, sortedColours.data(),
                   sortedColours.size() * sizeof(Color));
    }
  } else {
    streamBuffer(GL_ARRAY_BUFFER, s.spriteCentres, centres.data(), centres.size_bytes());
    if (colours.size() > 1) {
      streamBuffer(GL_ARRAY_BUFFER, s.spriteColours, colours.data(), colours.size_bytes());
    }
  }
  if (colours.size() > 1) {
    glEnableVertexAttribArray(1);
  } else {
    glDisableVertexAttribArray(1);
    glVertexAttrib4fv(1, colours[0].data());
  }
  if (s.pointSprites) {  // draft: one vertex a sprite
    ShaderProgram& p = *s.pointSprite;
    p.use();
    p.set("viewProjection", s.viewProjection);
    p.set("pixelsPerUnit", s.projection(1, 1) * 0.5f * static_cast<float>(s.context.height()));
    p.set("size", size);
    p.set("tex", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, (tex ? tex : s.softSpot.get())->glName());
    glBindSampler(0, s.rawSampler);
    p.set("texDecoded", s.rawSampler ? 0 : 1);
    s.applyBlend(blend);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glDrawArraysInstanced(GL_POINTS, 0, 1, static_cast<GLsizei>(centres.size()));
    glDisable(GL_PROGRAM_POINT_SIZE);
    glBindSampler(0, 0);
    glDepthMask(GL_TRUE);
    return;
  }
  s.sprite->use();
  s.sprite->set("viewProjection", s.viewProjection);
  s.sprite->set("cameraRight", Vec3f(s.view.block<1, 3>(0, 0).transpose()));
  s.sprite->set("cameraUp", Vec3f(s.view.block<1, 3>(1, 0).transpose()));
  s.sprite->set("size", size);
  s.sprite->set("sizeInPixels", 0);
  s.sprite->set("disk", 0);
  s.sprite->set("tex", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, (tex ? tex : s.softSpot.get())->glName());
  glBindSampler(0, s.rawSampler);  // 0 (none) keeps the texture's own decoding
  s.sprite->set("texDecoded", s.rawSampler ? 0 : 1);
  s.applyBlend(blend);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(centres.size()));
  glBindSampler(0, 0);
  glDepthMask(GL_TRUE);
}

void Renderer::drawPoints(std::span<const Vec3f> centres, float pixelSize, const Color& color) {
  Impl& s = *impl_;
  s.requireFrame("drawPoints");
  requireFinite(centres, "drawPoints", "centre");
  requireFiniteWidth(pixelSize, "drawPoints");
  if (centres.empty()) return;
  glBindVertexArray(s.spriteVao);
  streamBuffer(GL_ARRAY_BUFFER, s.spriteCentres, centres.data(), centres.size_bytes());
  glDisableVertexAttribArray(1);
  glVertexAttrib4fv(1, color.data());
  s.sprite->use();
  s.sprite->set("viewProjection", s.viewProjection);
  s.sprite->set("size", pixelSize);
  s.sprite->set("sizeInPixels", 1);
  s.sprite->set("viewport", s.viewport());
  s.sprite->set("disk", 1);
  s.sprite->set("discardBelow", s.context.samples() > 1 ? 0.0f : 0.5f);
  // Round points with soft rims that still write depth: alpha becomes MSAA sample coverage,
  // so no sorting is needed.
  s.applyBlend(Blend::Opaque);
  if (s.context.samples() > 1) glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(centres.size()));
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
}

void Renderer::drawLines(std::span<const Vec3f> endpoints, const Color& color, float widthPixels) {
  Impl& s = *impl_;
  s.requireFrame("drawLines");
  if (endpoints.size() % 2 != 0) {
    throw RenderError("drawLines: " + std::to_string(endpoints.size()) +
                      " endpoints, expected pairs (an even count)");
  }
  requireFinite(endpoints, "drawLines", "endpoint");
  requireFiniteWidth(widthPixels, "drawLines");
  if (endpoints.empty()) return;
  glBindVertexArray(s.lineVao);
  streamBuffer(GL_ARRAY_BUFFER, s.lineEndpoints, endpoints.data(), endpoints.size_bytes());
  s.line->use();
  s.line->set("view", s.view);
  s.line->set("projection", s.projection);
  s.line->set("viewport", s.viewport());
  s.line->set("widthPixels", widthPixels);
  s.line->set("nearPlane", s.camera.nearPlane);
  s.line->set("shape", 0);
  s.line->set("capLength", 1.0f);
  s.line->set("color", color);
  s.applyBlend(color.w() < 1 ? Blend::Alpha : Blend::Opaque);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(endpoints.size() / 2));
  glDepthMask(GL_TRUE);
}

void Renderer::drawArrows(std::span<const Vec3f> origins, std::span<const Vec3f> vectors,
                          float scale, const Color& color, float widthPixels) {
  Impl& s = *impl_;
  s.requireFrame("drawArrows");
  if (origins.size() != vectors.size()) {
    throw RenderError("drawArrows: " + std::to_string(origins.size()) + " origins and " +
                      std::to_string(vectors.size()) + " vectors, expected as many of each");
  }
  requireFinite(origins, "drawArrows", "origin");
  requireFinite(vectors, "drawArrows", "vector");
  requireFiniteWidth(widthPixels, "drawArrows");
  if (!std::isfinite(scale)) throw RenderError("drawArrows: scale is not finite");
  std::vector<Vec3f> segments;
  segments.reserve(2 * origins.size());
  for (size_t i = 0; i < origins.size(); ++i) {
    if (vectors[i].squaredNorm() * scale * scale == 0) continue;
    segments.push_back(origins[i]);
    segments.push_back(origins[i] + scale * vectors[i]);
  }
  if (segments.empty()) return;
  const auto count = static_cast<GLsizei>(segments.size() / 2);
  glBindVertexArray(s.lineVao);
  streamBuffer(GL_ARRAY_BUFFER, s.lineEndpoints, segments.data(), segments.size() * sizeof(Vec3f));
  s.line->use();
  s.line->set("view", s.view);
  s.line->set("projection", s.projection);
  s.line->set("viewport", s.viewport());
  s.line->set("widthPixels", widthPixels);
  s.line->set("nearPlane", s.camera.nearPlane);
  s.line->set("color", color);
  s.applyBlend(color.w() < 1 ? Blend::Alpha : Blend::Opaque);
  s.line->set("shape", 0);
  s.line->set("capLength", 0.0f);  // the head covers the tip
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
  s.line->set("shape", 1);
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, count);
  glDepthMask(GL_TRUE);
}

}  // namespace opensim::render
