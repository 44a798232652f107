#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "render/renderer_impl.h"

namespace opensim::render {
namespace {

struct SphereMesh {
  std::vector<Vec3f> vertices;
  std::vector<std::uint32_t> indices;
};

// Icosahedron subdivided `levels` times, vertices pushed onto the unit sphere.
SphereMesh icosphere(int levels) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  SphereMesh m;
  m.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
               4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
               6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int level = 0; level < levels; ++level) {
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      auto [it, added] = midpoints.emplace(key, static_cast<std::uint32_t>(m.vertices.size()));
      if (added) m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return it->second;
    };
    std::vector<std::uint32_t> finer;
    for (size_t i = 0; i < m.indices.size(); i += 3) {
      const std::uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.indices = std::move(finer);
  }
  return m;
}

void vec3Attribute(GLuint location, GLuint buffer, GLsizei stride, size_t offset, GLuint divisor) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(location, divisor);
}

}  // namespace

void Renderer::Impl::createBuffers() {
  glGenVertexArrays(1, &emptyVao);
  if (GLEW_EXT_texture_sRGB_decode) {
    glGenSamplers(1, &rawSampler);
    glSamplerParameteri(rawSampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glSamplerParameteri(rawSampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(rawSampler, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(rawSampler, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glSamplerParameteri(rawSampler, GL_TEXTURE_SRGB_DECODE_EXT, GL_SKIP_DECODE_EXT);
  }

  glGenVertexArrays(1, &meshVao);
  glBindVertexArray(meshVao);
  const std::array<GLuint*, 4> meshBuffers = {&meshPositions, &meshNormals, &meshUvs, &meshIndices};
  for (GLuint* b : meshBuffers) glGenBuffers(1, b);
  vec3Attribute(0, meshPositions, 0, 0, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshIndices);

  glGenBuffers(1, &sphereCentres);
  for (int lod = 0; lod < 2; ++lod) {
    const SphereMesh ico = icosphere(lod + 2);  // 320 or 1280 triangles
    glGenVertexArrays(1, &sphereVao[lod]);
    glBindVertexArray(sphereVao[lod]);
    glGenBuffers(1, &sphereVertices[lod]);
    glGenBuffers(1, &sphereIndices[lod]);
    glBindBuffer(GL_ARRAY_BUFFER, sphereVertices[lod]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ico.vertices.size() * sizeof(Vec3f)),
                 ico.vertices.data(), GL_STATIC_DRAW);
    vec3Attribute(0, sphereVertices[lod], 0, 0, 0);
    vec3Attribute(3, sphereCentres, 0, 0, 1);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphereIndices[lod]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(ico.indices.size() * sizeof(std::uint32_t)),
                 ico.indices.data(), GL_STATIC_DRAW);
    sphereIndexCount[lod] = static_cast<GLsizei>(ico.indices.size());
  }

  glGenVertexArrays(1, &spriteVao);
  glBindVertexArray(spriteVao);
  glGenBuffers(1, &spriteCentres);
  glGenBuffers(1, &spriteColours);
  vec3Attribute(0, spriteCentres, 0, 0, 1);
  glBindBuffer(GL_ARRAY_BUFFER, spriteColours);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glVertexAttribDivisor(1, 1);

  glGenVertexArrays(1, &lineVao);
  glBindVertexArray(lineVao);
  glGenBuffers(1, &lineEndpoints);
  vec3Attribute(0, lineEndpoints, 2 * sizeof(Vec3f), 0, 1);
  vec3Attribute(1, lineEndpoints, 2 * sizeof(Vec3f), sizeof(Vec3f), 1);

  glGenVertexArrays(1, &textVao);
  glBindVertexArray(textVao);
  glGenBuffers(1, &textVertices);
  glGenBuffers(1, &textIndices);
  glBindBuffer(GL_ARRAY_BUFFER, textVertices);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, nullptr);  // pixel x, y
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(8));  // atlas u, v
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, textIndices);
  glBindVertexArray(0);
}

void Renderer::drawMesh(const MeshData& mesh, const Material& material) {
  Impl& s = *impl_;
  s.requireFrame("drawMesh");
  const size_t n = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n) {
    throw RenderError("drawMesh: " + std::to_string(mesh.normals.size()) + " normals for " +
                      std::to_string(n) + " positions (expected one per position, or none)");
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != n) {
    throw RenderError("drawMesh: " + std::to_string(mesh.uvs.size()) + " uvs for " +
                      std::to_string(n) + " positions (expected one per position, or none)");
  }
  if (mesh.indices.size() % 3 != 0) {
    throw RenderError("drawMesh: " + std::to_string(mesh.indices.size()) +
                      " indices is not a whole number of triangles");
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= n) {
      throw RenderError("drawMesh: index " + std::to_string(i) + " = " +
                        std::to_string(mesh.indices[i]) + " is beyond the " + std::to_string(n) +
                        " positions");
    }
  }
  requireFinite(mesh.positions, "drawMesh", "position");
  if (mesh.indices.empty()) return;

  glBindVertexArray(s.meshVao);
  streamBuffer(GL_ARRAY_BUFFER, s.meshPositions, mesh.positions.data(), n * sizeof(Vec3f));
  if (mesh.normals.empty()) {
    glDisableVertexAttribArray(1);
    glVertexAttrib3f(1, 0, 0, 0);  // the shader then takes each triangle's own normal
  } else {
    streamBuffer(GL_ARRAY_BUFFER, s.meshNormals, mesh.normals.data(), n * sizeof(Vec3f));
    vec3Attribute(1, s.meshNormals, 0, 0, 0);
  }
  if (mesh.uvs.empty()) {
    glDisableVertexAttribArray(2);
    glVertexAttrib2f(2, 0, 0);
  } else {
    streamBuffer(GL_ARRAY_BUFFER, s.meshUvs, mesh.uvs.data(), n * sizeof(Eigen::Vector2f));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  streamBuffer(GL_ELEMENT_ARRAY_BUFFER, s.meshIndices, mesh.indices.data(),
               mesh.indices.size() * sizeof(std::uint32_t));

  s.mesh->use();
  s.setLighting(*s.mesh, material);
  s.applyBlend(material.color.w() < 1 ? Blend::Alpha : Blend::Opaque);
  if (material.doubleSided) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_CULL_FACE);
}

void Renderer::drawGround(float y, float halfExtent, float spacing, const Color& color) {
  Impl& s = *impl_;
  s.requireFrame("drawGround");
  if (!(halfExtent > 0) || !(spacing >= 0) || !std::isfinite(y)) {
    throw RenderError("drawGround: expected a finite y, halfExtent > 0 and spacing >= 0");
  }
  // Centred under the target, snapped to whole grid cells so the lines stay put.
  const auto snap = [&](float v) { return spacing > 0 ? std::round(v / spacing) * spacing : v; };
  const float cx = snap(s.camera.target.x()), cz = snap(s.camera.target.z());
  MeshData quad;
  quad.positions = {{cx - halfExtent, y, cz - halfExtent},
                    {cx + halfExtent, y, cz - halfExtent},
                    {cx + halfExtent, y, cz + halfExtent},
                    {cx - halfExtent, y, cz + halfExtent}};
  quad.normals.assign(4, Vec3f::UnitY());
  quad.indices = {0, 2, 1, 0, 3, 2};
  glBindVertexArray(s.meshVao);
  streamBuffer(GL_ARRAY_BUFFER, s.meshPositions, quad.positions.data(), 4 * sizeof(Vec3f));
  streamBuffer(GL_ARRAY_BUFFER, s.meshNormals, quad.normals.data(), 4 * sizeof(Vec3f));
  vec3Attribute(1, s.meshNormals, 0, 0, 0);
  glDisableVertexAttribArray(2);
  glVertexAttrib2f(2, 0, 0);
  streamBuffer(GL_ELEMENT_ARRAY_BUFFER, s.meshIndices, quad.indices.data(),
               quad.indices.size() * sizeof(std::uint32_t));
  Material material;
  material.color = color;
  material.specular = 0.05f;
  s.mesh->use();
  s.setLighting(*s.mesh, material);
  s.mesh->set("gridSpacing", spacing);
  s.mesh->set("gridCentre", Eigen::Vector2f(cx, cz));
  s.mesh->set("gridRadius", halfExtent);
  s.applyBlend(Blend::Alpha);  // for the faded rim; still writes depth (drawn first)
  glDepthMask(GL_TRUE);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
}

void Renderer::drawSpheres(std::span<const Vec3f> centres, float radius, const Color& color) {
  Impl& s = *impl_;
  s.requireFrame("drawSpheres");
  requireFinite(centres, "drawSpheres", "centre");
  if (!(radius > 0) || !std::isfinite(radius)) {
    throw RenderError("drawSpheres: radius " + std::to_string(radius) + ", expected > 0");
  }
  if (centres.empty()) return;
  const int lod = centres.size() <= 100 ? 1 : 0;  // few spheres: smoother silhouettes
  glBindVertexArray(s.sphereVao[lod]);
  streamBuffer(GL_ARRAY_BUFFER, s.sphereCentres, centres.data(), centres.size_bytes());
  Material material;
  material.color = color;
  material.doubleSided = false;
  s.sphere->use();
  s.setLighting(*s.sphere, material);
  s.sphere->set("radius", radius);
  s.applyBlend(color.w() < 1 ? Blend::Alpha : Blend::Opaque);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDrawElementsInstanced(GL_TRIANGLES, s.sphereIndexCount[lod], GL_UNSIGNED_INT, nullptr,
                          static_cast<GLsizei>(centres.size()));
  glDisable(GL_CULL_FACE);
}

}  // namespace opensim::render
