#include "demos/field_drawing.h"

#include <algorithm>
#include <stdexcept>

namespace opensim::demos {

void drawFieldBox(render::Renderer& r, const sim::VectorField& field, const render::Color& colour) {
  const Eigen::Vector3f lo = field.origin().cast<float>();
  const Eigen::Vector3f hi = (field.origin() + field.extent()).cast<float>();
  auto corner = [&](int bits) {
    return render::Vec3f(bits & 1 ? hi.x() : lo.x(), bits & 2 ? hi.y() : lo.y(),
                         bits & 4 ? hi.z() : lo.z());
  };
  std::vector<render::Vec3f> ends;
  for (int a = 0; a < 8; ++a) {
    for (int axis = 1; axis < 8; axis <<= 1) {
      if (a & axis) continue;  // each edge once, from its lower corner
      ends.push_back(corner(a));
      ends.push_back(corner(a | axis));
    }
  }
  r.drawLines(ends, colour, 1.5f);
}

void drawFieldArrows(render::Renderer& r, const sim::VectorField& field, const FieldSampling& s,
                     float longest, const render::Color& colour) {
  if (s.stride < 1) throw std::invalid_argument("drawFieldArrows: stride must be >= 1");
  const Eigen::Vector3i n = field.counts();
  const Eigen::Vector3d centre = field.centre();
  if (s.sliceNormal < -1 || s.sliceNormal > 2)
    throw std::invalid_argument("drawFieldArrows: sliceNormal must be -1, 0, 1 or 2");
  // Per axis: the sampled indices, centred in the grid so the picture is symmetric, or the
  // one layer through the centre.
  Eigen::Vector3i begin, end, step;
  for (int a = 0; a < 3; ++a) {
    const bool slice = a == s.sliceNormal;
    begin[a] = slice ? n[a] / 2 : ((n[a] - 1) % s.stride) / 2;
    end[a] = slice ? begin[a] + 1 : n[a];
    step[a] = slice ? 1 : s.stride;
  }
  std::vector<render::Vec3f> origins, vectors;
  float maxNorm = 0;
  for (int k = begin.z(); k < end.z(); k += step.z()) {
    for (int j = begin.y(); j < end.y(); j += step.y()) {
      for (int i = begin.x(); i < end.x(); i += step.x()) {
        const Eigen::Vector3d c = field.cellCentre(i, j, k);
        if (s.maxDistance > 0 && (c - centre).norm() > s.maxDistance) continue;
        const render::Vec3f v = field(i, j, k).cast<float>();
        origins.push_back(c.cast<float>());
        vectors.push_back(v);
        maxNorm = std::max(maxNorm, v.norm());
      }
    }
  }
  if (maxNorm <= 0) return;
  r.drawArrows(origins, vectors, longest / maxNorm, colour, 1.5f);
}

}  // namespace opensim::demos
