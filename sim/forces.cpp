#include "sim/forces.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/task_pool.h"

namespace opensim::sim {
namespace {

void checkFiniteNonNegative(double value, const char* what, const char* where) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    std::ostringstream msg;
    msg << where << ": " << what << " must be finite and >= 0, got " << value;
    throw std::invalid_argument(msg.str());
  }
}

// Rows [begin, end) of the two inverse-square pair forces' half loop: on j from i (j > i),
// f_j += coupling(i, j) * (x_j - x_i) / r^3, f_i -= the same (Newton's third law).
template <class Coupling>
void inverseSquareRows(const double* px, Eigen::Index n, Eigen::Index begin, Eigen::Index end,
                       double softening2, Coupling coupling, double* pf) {
  for (Eigen::Index i = begin; i < end; ++i) {
    const double xi = px[3 * i], yi = px[3 * i + 1], zi = px[3 * i + 2];
    double fx = 0.0, fy = 0.0, fz = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double dx = px[3 * j] - xi, dy = px[3 * j + 1] - yi, dz = px[3 * j + 2] - zi;
      const double r2 = dx * dx + dy * dy + dz * dz + softening2;
      const double s = coupling(i, j) / (r2 * std::sqrt(r2));
      pf[3 * j] += s * dx;
      pf[3 * j + 1] += s * dy;
      pf[3 * j + 2] += s * dz;
      fx -= s * dx;
      fy -= s * dy;
      fz -= s * dz;
    }
    pf[3 * i] += fx;
    pf[3 * i + 1] += fy;
    pf[3 * i + 2] += fz;
  }
}

// The half loop is cut into row blocks of about equal pair counts, fixed by n alone, so the
// order of every sum, and so its bits, is the same for any thread count. Block 0 adds into f,
// the others into zeroed buffers that are then added to f in block order. Below
// kBlockedFrom particles there is one block: the plain loop, as the demos' state hashes pin.
constexpr Eigen::Index kBlockedFrom = 512;
constexpr int kRowBlocks = 16;

std::vector<Eigen::Index> rowBlockStarts(Eigen::Index n) {
  const int blocks = n < kBlockedFrom ? 1 : kRowBlocks;
  const std::int64_t total = std::int64_t(n) * (n - 1) / 2;
  std::vector<Eigen::Index> start{0};
  Eigen::Index row = 0;
  std::int64_t pairs = 0;
  for (int b = 1; b < blocks; ++b) {
    const std::int64_t target = total * b / blocks;
    while (row < n && pairs + (n - 1 - row) <= target) pairs += n - 1 - row++;
    start.push_back(row);
  }
  start.push_back(n);
  return start;
}

template <class Coupling>
void accumulateInverseSquare(const Eigen::Matrix3Xd& x, double softening2, Coupling coupling,
                             Eigen::Matrix3Xd& f) {
  const Eigen::Index n = x.cols();
  const std::vector<Eigen::Index> start = rowBlockStarts(n);
  const int blocks = int(start.size()) - 1;
  if (blocks == 1) return inverseSquareRows(x.data(), n, 0, n, softening2, coupling, f.data());
  thread_local std::vector<double> buffers;
  buffers.assign(size_t(3 * n * (blocks - 1)), 0.0);
  double* partial = buffers.data();
  double* pf = f.data();
  taskPool().run(blocks, [&](int b) {
    double* out = b == 0 ? pf : partial + 3 * n * (b - 1);
    inverseSquareRows(x.data(), n, start[size_t(b)], start[size_t(b) + 1], softening2, coupling,
                      out);
  });
  taskPool().run(kRowBlocks, [&](int c) {  // f += buffer 1, then buffer 2, ...: per element
    const Eigen::Index lo = 3 * n * c / kRowBlocks, hi = 3 * n * (c + 1) / kRowBlocks;
    for (int b = 1; b < blocks; ++b) {
      const double* p = partial + 3 * n * (b - 1);
      for (Eigen::Index k = lo; k < hi; ++k) pf[k] += p[k];
    }
  });
}

// Sum over pairs of coupling(i, j) / r.
template <class Coupling>
double inverseDistanceEnergy(const Eigen::Matrix3Xd& x, double softening2, Coupling coupling) {
  double energy = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (Eigen::Index j = i + 1; j < x.cols(); ++j)
      energy += coupling(i, j) / std::sqrt((x.col(j) - x.col(i)).squaredNorm() + softening2);
  return energy;
}

}  // namespace

ConstantAcceleration::ConstantAcceleration(const Eigen::Vector3d& gravity) : g(gravity) {
  if (!g.allFinite()) throw std::invalid_argument("ConstantAcceleration: g must be finite");
}

void ConstantAcceleration::accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd&,
                                      const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& f) const {
  f.noalias() += g * system.masses().transpose();
}

std::optional<double> ConstantAcceleration::potentialEnergy(const ParticleSystem& system,
                                                            const Eigen::Matrix3Xd& x) const {
  return -(g.transpose() * x).dot(system.masses());
}

Viscosity::Viscosity(double viscosity) : k(viscosity) {
  checkFiniteNonNegative(k, "viscosity k", "Viscosity");
}

void Viscosity::accumulate(const ParticleSystem&, const Eigen::Matrix3Xd&,
                           const Eigen::Matrix3Xd& v, double, Eigen::Matrix3Xd& f) const {
  f -= k * v;
}

PairwiseGravitation::PairwiseGravitation(double gravitationalConstant, double eps)
    : G(gravitationalConstant), softening(eps) {
  checkFiniteNonNegative(G, "G", "PairwiseGravitation");
  checkFiniteNonNegative(softening, "softening", "PairwiseGravitation");
}

void PairwiseGravitation::accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                     const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& f) const {
  const double* m = system.masses().data();
  const double G_ = G;
  // Attractive: particle j is pulled towards i, so the coupling is negative.
  accumulateInverseSquare(
      x, softening * softening,
      [m, G_](Eigen::Index i, Eigen::Index j) { return -G_ * m[i] * m[j]; }, f);
}

std::optional<double> PairwiseGravitation::potentialEnergy(const ParticleSystem& system,
                                                           const Eigen::Matrix3Xd& x) const {
  const double* m = system.masses().data();
  const double G_ = G;
  return inverseDistanceEnergy(x, softening * softening, [m, G_](Eigen::Index i, Eigen::Index j) {
    return -G_ * m[i] * m[j];
  });
}

PairwiseCoulomb::PairwiseCoulomb(double coulombConstant, double eps)
    : C(coulombConstant), softening(eps) {
  if (!std::isfinite(C)) throw std::invalid_argument("PairwiseCoulomb: C must be finite");
  checkFiniteNonNegative(softening, "softening", "PairwiseCoulomb");
}

void PairwiseCoulomb::accumulate(const ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                 const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& f) const {
  const double* q = system.charges().data();
  const double C_ = C;
  accumulateInverseSquare(
      x, softening * softening,
      [q, C_](Eigen::Index i, Eigen::Index j) { return C_ * q[i] * q[j]; }, f);
}

std::optional<double> PairwiseCoulomb::potentialEnergy(const ParticleSystem& system,
                                                       const Eigen::Matrix3Xd& x) const {
  const double* q = system.charges().data();
  const double C_ = C;
  return inverseDistanceEnergy(x, softening * softening, [q, C_](Eigen::Index i, Eigen::Index j) {
    return C_ * q[i] * q[j];
  });
}

SpringForce::SpringForce(SpringList list) : springs(std::move(list)) {}

void SpringForce::accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x,
                             const Eigen::Matrix3Xd& v, double, Eigen::Matrix3Xd& f) const {
  const double* px = x.data();
  const double* pv = v.data();
  double* pf = f.data();
  for (const Spring& s : springs.springs()) {
    const double* xi = px + 3 * s.i;
    const double* xj = px + 3 * s.j;
    const double lx = xj[0] - xi[0], ly = xj[1] - xi[1], lz = xj[2] - xi[2];
    const double length = std::sqrt(lx * lx + ly * ly + lz * lz);
    if (length == 0.0) continue;  // no direction to push along
    const double inv = 1.0 / length;
    const double ux = lx * inv, uy = ly * inv, uz = lz * inv;
    const double* vi = pv + 3 * s.i;
    const double* vj = pv + 3 * s.j;
    const double closing = (vj[0] - vi[0]) * ux + (vj[1] - vi[1]) * uy + (vj[2] - vi[2]) * uz;
    const double magnitude = s.ks * (length - s.rest) + s.kd * closing;
    double* fi = pf + 3 * s.i;
    double* fj = pf + 3 * s.j;
    fj[0] -= magnitude * ux;
    fj[1] -= magnitude * uy;
    fj[2] -= magnitude * uz;
    fi[0] += magnitude * ux;
    fi[1] += magnitude * uy;
    fi[2] += magnitude * uz;
  }
}

std::optional<double> SpringForce::potentialEnergy(const ParticleSystem&,
                                                   const Eigen::Matrix3Xd& x) const {
  double energy = 0.0;
  for (const Spring& s : springs.springs()) {
    const double stretch = (x.col(s.j) - x.col(s.i)).norm() - s.rest;
    energy += 0.5 * s.ks * stretch * stretch;
  }
  return energy;
}

void SpringForce::validate(const ParticleSystem& system) const {
  for (int k = 0; k < springs.size(); ++k) {
    const Spring& s = springs[k];
    if (s.i >= system.size() || s.j >= system.size()) {
      std::ostringstream msg;
      msg << "SpringForce: spring " << k << " joins particles " << s.i << " and " << s.j
          << ", but the system has " << system.size() << " particles";
      throw std::invalid_argument(msg.str());
    }
  }
}

VoxelFieldForce::VoxelFieldForce(VectorField grid) : field(std::move(grid)) {}

void VoxelFieldForce::accumulate(const ParticleSystem&, const Eigen::Matrix3Xd& x,
                                 const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& f) const {
  for (Eigen::Index i = 0; i < x.cols(); ++i) f.col(i) += field.at(x.col(i));
}

}  // namespace opensim::sim
