#include "demos/drawing.h"

#include <algorithm>

#include "demos/demo.h"

namespace opensim::demos {

std::vector<render::Vec3f> toFloat(const Eigen::Matrix3Xd& points) {
  std::vector<render::Vec3f> out(static_cast<size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) out[size_t(i)] = points.col(i).cast<float>();
  return out;
}

render::MeshData toMeshData(const sim::Mesh& mesh) {
  render::MeshData data;
  data.positions.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) data.positions.push_back(v.cast<float>());
  for (const auto& n : mesh.smoothNormals()) data.normals.push_back(n.cast<float>());
  for (const auto& uv : mesh.uvs) data.uvs.push_back(uv.cast<float>());
  data.indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    for (int corner : t) data.indices.push_back(static_cast<std::uint32_t>(corner));
  }
  return data;
}

namespace {

// Arrows scaled so the longest is `longest` world units (a zero field draws nothing).
void drawScaledArrows(render::Renderer& r, const Eigen::Matrix3Xd& origins,
                      const Eigen::Matrix3Xd& vectors, float longest, const render::Color& c) {
  if (origins.cols() == 0) return;
  const double maxNorm = vectors.colwise().norm().maxCoeff();
  if (maxNorm <= 0) return;
  const auto o = toFloat(origins), v = toFloat(vectors);
  r.drawArrows(o, v, longest / float(maxNorm), c);
}

}  // namespace

void drawVelocities(render::Renderer& r, const sim::ParticleSystem& ps, float longest) {
  drawScaledArrows(r, ps.positions(), ps.velocities(), longest, render::palette::velocity);
}

void drawForces(render::Renderer& r, const sim::Simulation& sim, float longest) {
  const auto& ps = sim.particles();
  Eigen::Matrix3Xd f(3, ps.size());
  sim.forces().evaluate(ps, ps.positions(), ps.velocities(), ps.time(), f);
  for (int i = 0; i < ps.size(); ++i) {
    if (ps.isBlocked(i)) f.col(i).setZero();  // a pinned particle's force moves nothing
  }
  drawScaledArrows(r, ps.positions(), f, longest, render::palette::force);
}

void drawSprings(render::Renderer& r, const sim::ParticleSystem& ps, const sim::SpringList& springs,
                 float widthPixels) {
  std::vector<render::Vec3f> ends;
  ends.reserve(size_t(springs.size()) * 2);
  for (const auto& s : springs.springs()) {
    ends.push_back(ps.positions().col(s.i).cast<float>());
    ends.push_back(ps.positions().col(s.j).cast<float>());
  }
  r.drawLines(ends, render::palette::spring, widthPixels);
}

void drawParticleOverlays(render::Renderer& r, const sim::Simulation& sim, const Overlays& o,
                          float longestArrow) {
  if (o.velocities) drawVelocities(r, sim.particles(), longestArrow);
  if (o.forces) drawForces(r, sim, longestArrow);
}

void Trail::record(const render::Vec3f& x) {
  const int capacity = int(points_.size());
  points_[static_cast<size_t>(head_)] = x;
  head_ = (head_ + 1) % capacity;
  count_ = std::min(count_ + 1, capacity);
}

const render::Vec3f& Trail::at(int age) const {
  const int capacity = int(points_.size());
  return points_[static_cast<size_t>((head_ - 1 - age + 2 * capacity) % capacity)];
}

void Trail::draw(render::Renderer& r, int chunks, const render::Color& colour, float width) const {
  const int per = int(points_.size()) / chunks;
  for (int k = 0; k < chunks; ++k) {
    std::vector<render::Vec3f> ends;
    for (int age = k * per; age < (k + 1) * per && age + 1 < count_; ++age) {
      ends.push_back(at(age));
      ends.push_back(at(age + 1));
    }
    render::Color c = colour;
    c.w() = colour.w() * (1 - float(k) / float(chunks));
    if (!ends.empty()) r.drawLines(ends, c, width);
  }
}

}  // namespace opensim::demos
