#include "sim/spring_system.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace opensim::sim {

RestLength RestLength::fixed(double length) {
  if (!(std::isfinite(length) && length >= 0.0)) {
    std::ostringstream msg;
    msg << "RestLength::fixed: rest length must be finite and >= 0, got " << length;
    throw std::invalid_argument(msg.str());
  }
  return RestLength(length);
}

SpringList springsFromMesh(const Mesh& mesh, RestLength rest, double ks, double kd,
                           int firstParticle) {
  mesh.validate();
  if (firstParticle < 0) throw std::invalid_argument("springsFromMesh: firstParticle must be >= 0");
  SpringList springs;
  for (const auto& edge : mesh.uniqueEdges()) {
    const double length = rest.usesEdgeLength()
                              ? (mesh.vertices[edge[1]] - mesh.vertices[edge[0]]).norm()
                              : rest.length();
    springs.add(firstParticle + edge[0], firstParticle + edge[1], length, ks, kd);
  }
  return springs;
}

MeshBinding addParticlesFromMesh(ParticleSystem& system, const Mesh& mesh, double mass) {
  Eigen::Matrix3Xd positions(3, mesh.vertexCount());
  for (int i = 0; i < mesh.vertexCount(); ++i) positions.col(i) = mesh.vertices[i];
  const int first = system.addMany(positions, mass);
  return {first, mesh.vertexCount()};
}

void updateMeshFromParticles(Mesh& mesh, const ParticleSystem& system, const MeshBinding& binding) {
  if (binding.count != mesh.vertexCount() || binding.first < 0 ||
      binding.first + binding.count > system.size()) {
    std::ostringstream msg;
    msg << "updateMeshFromParticles: binding of " << binding.count << " particles from "
        << binding.first << " does not fit a mesh of " << mesh.vertexCount()
        << " vertices and a system of " << system.size() << " particles";
    throw std::invalid_argument(msg.str());
  }
  const Eigen::Matrix3Xd& x = system.positions();
  for (int i = 0; i < binding.count; ++i) mesh.vertices[i] = x.col(binding.first + i);
}

void updateMeshFromParticles(Mesh& mesh, const ParticleSystem& system) {
  updateMeshFromParticles(mesh, system, MeshBinding{0, mesh.vertexCount()});
}

}  // namespace opensim::sim
