// drawSprites's CPU path: the splatter's buffer composited into the frame with one additive
// full-frame triangle over the rows it touched. The buffer holds bytes the unorm8 blend adds
// exactly, so splatting then compositing equals adding each sprite's bytes to the frame.
#include <algorithm>

#include "render/renderer_impl.h"

namespace opensim::render {
namespace {

// The levels GL made for `tex` (glGenerateMipmap), read back as stored: sRGB bytes undecoded,
// as the raw sampler hands them to the sprite shader.
MipChain readMipChain(const Texture& tex) {
  MipChain chain;
  glBindTexture(GL_TEXTURE_2D, tex.glName());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int level = 0;; ++level) {
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
    if (w <= 0 || h <= 0) break;
    image::Image img(w, h);
    glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    chain.levels.push_back(std::move(img));
    if (w == 1 && h == 1) break;
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  if (chain.levels.empty()) throw RenderError("splat: the sprite texture has no levels");
  return chain;
}

}  // namespace

void Renderer::setSplatThreads(int threads) {
  impl_->splatter.setThreads(threads);
}

std::vector<std::uint32_t> Renderer::Impl::splatSprites(std::span<const Vec3f> centres,
                                                        std::span<const Color> colours, float size,
                                                        const Texture& tex, float maxPixels) {
  auto chain = mipChains.find(tex.serial());
  if (chain == mipChains.end()) chain = mipChains.emplace(tex.serial(), readMipChain(tex)).first;
  const int w = context.width(), h = context.height();
  if (splatBuffer.width != w || splatBuffer.height != h) {
    splatBuffer = image::Image(w, h);
  } else {
    std::fill(splatBuffer.rgba.begin(), splatBuffer.rgba.end(), std::uint8_t(0));
  }
  const SplatFrame frame{viewProjection, projection(1, 1), w, h, context.samples()};
  SpriteSplatter::Result result =
      splatter.splat(centres, colours, size, chain->second, frame, maxPixels, splatBuffer);
  if (result.lastRow <= result.firstRow) return std::move(result.left);

  const int rows = result.lastRow - result.firstRow;
  if (!splatTexture) {
    glGenTextures(1, &splatTexture);
    glBindTexture(GL_TEXTURE_2D, splatTexture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, splatTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, result.firstRow, w, rows, GL_RGBA, GL_UNSIGNED_BYTE,
                  splatBuffer.pixel(0, result.firstRow));
  splatComposite->use();
  splatComposite->set("splat", 0);
  glBindVertexArray(emptyVao);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, result.firstRow, w, rows);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glDepthMask(GL_FALSE);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return std::move(result.left);
}

}  // namespace opensim::render
