// The cloth demo (thesis 5.2.5) against theory: the held edge never moves; the stretch stays
// under the bound the static load gives (and its dynamic overshoot); the mechanical energy
// never rises and decays at the rate viscosity sets, so the cloth settles; its stretch goes
// as 1/ks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "demos/particle_demo.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;
constexpr double kSpacing = 100.0 / 15;  // cloth_grid.ase: 16 x 16 vertices over 100 x 100

std::unique_ptr<Demo> makeCloth(const std::vector<std::string>& settings = {}) {
  return findDemo("cloth").make(settings, Assets::locate());
}

const sim::Simulation& simOf(const Demo& d) {
  return static_cast<const ParticleDemo&>(d).simulation();
}

double energy(const Demo& d) {
  return simOf(d).kineticEnergy() + simOf(d).potentialEnergy();
}

// Largest (|l| - r) / r over the grid's springs: rows, columns and the (r,c)-(r+1,c+1)
// diagonals (the mesh's edges, assets/README.md).
double maxStrain(const sim::ParticleSystem& ps) {
  double worst = 0;
  auto strain = [&](int i, int j, double rest) {
    worst = std::max(worst, ((ps.position(i) - ps.position(j)).norm() - rest) / rest);
  };
  for (int r = 0; r < 16; ++r) {
    for (int c = 0; c < 16; ++c) {
      const int i = 16 * r + c;
      if (c < 15) strain(i, i + 1, kSpacing);
      if (r < 15) strain(i, i + 16, kSpacing);
      if (r < 15 && c < 15) strain(i, i + 17, kSpacing * std::sqrt(2.0));
    }
  }
  return worst;
}

// Static bound: a spring hanging from the rail carries at most the weight that can reach
// the rail only through it. The worst is next to a free corner: the rail particle 1 holds
// its own column and the corner's column (15 particles each below row 0), so with the
// weight m g on every particle, T <= 2 * 15 m g and the strain T / (ks r) is at most
const double kStaticBound = 2 * 15 * 1.0 * 9 / (30 * kSpacing);  // 1.35

TEST(ClothDemo, HeldEdgeStaysFixedAndStretchIsBounded) {
  auto demo = makeCloth();
  const auto& ps = demo->particles();
  ASSERT_EQ(ps.size(), 256);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(ps.isBlocked(i), i >= 1 && i <= 14) << i;
  const Eigen::Matrix3Xd start = ps.positions();
  double peak = 0;
  for (int f = 0; f < 900; ++f) {  // 30 s: the fall, the big swings
    demo->step(kFrame);
    for (int i = 1; i <= 14; ++i) ASSERT_EQ(ps.position(i), Eigen::Vector3d(start.col(i))) << i;
    peak = std::max(peak, maxStrain(ps));
  }
  // Dynamic overshoot: released from horizontal, a pendulum's string carries 3 m g at the
  // bottom of the swing (m g + the centripetal 2 m g), so the peak is at most 3x static.
  EXPECT_LT(peak, 3 * kStaticBound);
  EXPECT_GT(peak, kStaticBound);  // and the fall does load it beyond the static state
  // It fell: the free edge hangs well below the rail.
  EXPECT_LT(ps.positions().row(1).minCoeff(), -100);
}

TEST(ClothDemo, EnergyNeverRisesAndDecaysAtTheViscousRate) {
  // dE/dt = -k sum |v|^2 - kd sum ((vj - vi).l/|l|)^2 <= 0: the mechanical energy (kinetic +
  // weight + springs) never rises, up to RK4's error. Near equilibrium the motion is a sum
  // of modes with <KE> = (E - Emin)/2 over a period, so viscosity alone makes E - Emin decay
  // as exp(-(k/m) t); the springs' damping only adds to it.
  auto demo = makeCloth();
  const double k = 0.1, m = 1;
  std::vector<double> e(1, energy(*demo));
  double worstRise = 0;
  for (int f = 0; f < 9000; ++f) {  // 300 s: E - Emin falls by exp(-30), it has settled
    demo->step(kFrame);
    e.push_back(energy(*demo));
    worstRise = std::max(worstRise, e.back() - e[e.size() - 2]);
  }
  const double eMin = e.back();
  EXPECT_LT(worstRise, 1e-6 * std::abs(eMin));
  EXPECT_LT(simOf(*demo).kineticEnergy(), 1e-6);
  // From t = 30 s (small oscillations) to 90 s. A factor 2 allows for the kinetic share not
  // being exactly half at the two instants.
  const double at30 = e[900] - eMin, at90 = e[2700] - eMin;
  ASSERT_GT(at30, 0);
  EXPECT_LT(at90 / at30, 2 * std::exp(-(k / m) * 60));
  // At rest it hangs under the static bound.
  EXPECT_LT(maxStrain(demo->particles()), kStaticBound);
}

TEST(ClothDemo, StretchGoesAsOneOverStiffness) {
  // At rest the weight fixes the springs' tensions T = ks r strain, so doubling ks halves the
  // strain, up to the change of the springs' directions between the two shapes (both hang
  // within ~30 degrees of vertical: a factor in [cos 30, 1 / cos 30]).
  auto settled = [](double ks) {
    char set[32];
    std::snprintf(set, sizeof set, "ks=%g", ks);
    auto demo = makeCloth({set});
    for (int f = 0; f < 6000; ++f) demo->step(kFrame);  // 200 s
    return maxStrain(demo->particles());
  };
  const double ratio = settled(60) / settled(30);
  const double c30 = std::cos(30 * M_PI / 180);
  EXPECT_GT(ratio, 0.5 * c30);
  EXPECT_LT(ratio, 0.5 / c30);
}

}  // namespace
}  // namespace opensim::demos
