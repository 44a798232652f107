// The reconstruction demo (thesis 5.3) against theory. Radially each particle is a damped
// oscillator about the sphere: m e'' = -k e - c e', e = |x| - r, k = 0.02 (the field's gain),
// c = 0.2 (viscosity), m = 1: beta = c/2m = 0.1, w0^2 = k/m = 0.02, wd = sqrt(w0^2 - beta^2)
// = 0.1. From rest at e0: e(t) = e0 exp(-beta t) (cos wd t + (beta/wd) sin wd t).
#include <gtest/gtest.h>

#include <cmath>

#include "demos/particle_demo.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;
constexpr double kTimelapse = 6;  // the demo's default: one frame is 0.2 s simulated
constexpr double kBeta = 0.1, kOmega = 0.1, kGain = 0.02;

std::unique_ptr<Demo> makeReconstruction(const std::vector<std::string>& settings = {}) {
  return findDemo("reconstruction").make(settings, Assets::locate());
}

// The largest spring force on any particle, over the gain: how far the springs can hold a
// particle from where the field alone would put it.
double springOffset(const Demo& d) {
  const auto& sim = static_cast<const ParticleDemo&>(d).simulation();
  const auto& ps = sim.particles();
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, ps.size());
  sim.forces()[0].accumulate(ps, ps.positions(), ps.velocities(), ps.time(), f);  // springs
  return f.colwise().norm().maxCoeff() / kGain;
}

TEST(ReconstructionDemo, CubeOfEdge40StartsAtTheCentre) {
  auto demo = makeReconstruction();
  const auto& x = demo->particles().positions();
  EXPECT_EQ(demo->particles().size(), 1538);  // cube.ase welded: 6 faces of 16 x 16 cells
  EXPECT_NEAR(x.cwiseAbs().maxCoeff(), 20, 1e-9);
  EXPECT_NEAR(x.colwise().norm().minCoeff(), 20, 1e-9);                   // face centres
  EXPECT_NEAR(x.colwise().norm().maxCoeff(), 20 * std::sqrt(3.0), 1e-9);  // corners
}

TEST(ReconstructionDemo, FaceCentreFollowsTheDampedOscillator) {
  // A face centre starts at e0 = -30 and moves along an axis. It crosses the sphere when
  // cos + (beta/wd) sin = 0, wd t = 3 pi / 4, and peaks at wd t = pi, e = -e0 exp(-pi).
  // What moves it off the ideal path: the springs (an offset of springOffset) and the cells,
  // whose centre lies up to 1 (half a 2-unit cell) from the particle radially plus
  // 1/50 sideways on an axis. A shift of the equilibrium by d moves the crossing by d / |e'|,
  // |e'| = |e0| exp(-3 pi / 4) sqrt(2) wd there.
  auto demo = makeReconstruction();
  int face = -1;
  for (int i = 0; i < demo->particles().size() && face < 0; ++i)
    if (std::abs(demo->particles().position(i).norm() - 20) < 1e-9) face = i;
  ASSERT_GE(face, 0);
  const double e0 = -30, tCross = 0.75 * M_PI / kOmega, tPeak = M_PI / kOmega;
  const double peak = 50 - e0 * std::exp(-kBeta * tPeak);
  double crossedAt = -1, highest = 0, offset = 0;
  for (int f = 0; f < 240; ++f) {  // 48 s
    demo->step(kFrame);
    offset = std::max(offset, springOffset(*demo));
    const double r = demo->particles().position(face).norm();
    if (crossedAt < 0 && r >= 50) crossedAt = demo->time();
    highest = std::max(highest, r);
  }
  const double shift = offset + 1.02;
  const double slope = std::abs(e0) * std::exp(-kBeta * tCross) * std::sqrt(2.0) * kOmega;
  EXPECT_NEAR(crossedAt, tCross, shift / slope + kFrame * kTimelapse);
  EXPECT_NEAR(highest, peak, shift);
}

TEST(ReconstructionDemo, CubeEndsOnTheSphere) {
  // Every particle's error decays within |e0| sqrt(2) exp(-beta t) (e0 up to 30, at a face
  // centre): below 0.05 after 64 s, so at 60 s of simulated time (300 frames) the motion has
  // died down to well under the cells' resolution. The mean radius is then within 1% of r.
  // A single vertex is not: the field is constant over each 2-unit cell (the thesis samples
  // the cell the particle is in), so a particle can rest anywhere its cell's force is balanced
  // by the springs, up to half a cell diagonal (sqrt 3) plus the springs' offset from r.
  auto demo = makeReconstruction();
  for (int f = 0; f < 300; ++f) demo->step(kFrame);
  EXPECT_NEAR(demo->time(), 60, 1e-9);
  const Eigen::ArrayXd radius = demo->particles().positions().colwise().norm().transpose();
  EXPECT_NEAR(radius.mean(), 50, 0.5);
  const double cellBound = std::sqrt(3.0) + springOffset(*demo);
  EXPECT_LT((radius - 50).abs().maxCoeff(), cellBound);
  EXPECT_LT(static_cast<const ParticleDemo&>(*demo).simulation().kineticEnergy(), 1.0);
}

TEST(ReconstructionDemo, RadiusParameterSetsTheSphere) {
  auto demo = makeReconstruction({"radius=35"});
  for (int f = 0; f < 300; ++f) demo->step(kFrame);
  const Eigen::ArrayXd radius = demo->particles().positions().colwise().norm().transpose();
  EXPECT_NEAR(radius.mean(), 35, 0.35);
}

}  // namespace
}  // namespace opensim::demos
