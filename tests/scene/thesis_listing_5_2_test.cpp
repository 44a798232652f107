// The scene files of thesis 5.2.1, 5.2.3 and 5.2.4 build the simulations the C++ demos they
// replaced built: each listing below is that class's code, stepped alike, and the scene gives
// the same positions, velocities and lifetimes bit for bit. Then the format's pieces they
// brought: repeating events, `place`, `pin_border`, whole-number velocities, life units.
#include <gtest/gtest.h>

#include "demos/scene_demo.h"
#include "io/mesh_io.h"
#include "sim/forces.h"
#include "sim/random.h"
#include "sim/simulation.h"
#include "sim/spring_system.h"
#include "tests/scene/scene_test_support.h"

namespace opensim::demos {
namespace {

constexpr double kFrame = 1.0 / 30;

std::unique_ptr<Demo> make(const std::string& name, const std::vector<std::string>& set = {}) {
  return findDemo(name).make(set, Assets::locate());
}

void expectSameState(const Demo& scene, const sim::Simulation& listing) {
  const auto& a = scene.particles();
  const auto& b = listing.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.positions(), b.positions());
  EXPECT_EQ(a.velocities(), b.velocities());
  EXPECT_EQ(a.lifetimes(), b.lifetimes());
  EXPECT_EQ(scene.simulation().stateHash(), listing.stateHash());
}

TEST(ThesisListing52, FireworksSceneIsTheListingBitForBit) {
  // initialize(p): speed (rand%10 - 5, rand%40, rand%10 - 5) as integers, at the origin,
  // lifetime rand()/RAND_MAX; each step the life falls by fade dt and the dead start again.
  sim::Simulation listing(sim::Integrator::Heun);
  auto& ps = listing.particles();
  sim::Random rng(1);
  const double fade = 0.3;
  auto initialize = [&](int i) {
    const auto vx = rng.uniformInt(0, 9) - 5, vy = rng.uniformInt(0, 39),
               vz = rng.uniformInt(0, 9) - 5;
    ps.setPosition(i, Eigen::Vector3d::Zero());
    ps.setVelocity(i, {double(vx), double(vy), double(vz)});
    ps.setLifetime(i, rng.uniform());
  };
  for (int i = 0; i < 500; ++i) {
    ps.add({0, 0, 0});
    initialize(i);
  }
  listing.forces().add<sim::Weight>(Eigen::Vector3d(0, -9, 0));

  auto scene = make("fireworks");
  expectSameState(*scene, listing);
  int reborn = 0;
  for (int frame = 0; frame < 120; ++frame) {  // 4 s: every spark has died at least once
    listing.step(kFrame);
    for (int i = 0; i < ps.size(); ++i) {
      ps.setLifetime(i, ps.lifetime(i) - fade * kFrame);
      if (ps.lifetime(i) < 0) {
        initialize(i);
        ++reborn;
      }
    }
    scene->step(kFrame);
  }
  EXPECT_GT(reborn, 500);
  expectSameState(*scene, listing);
}

TEST(ThesisListing52, ExplosionSceneIsTheListingBitForBit) {
  // explode(ps, a) at `first` and then every `every` seconds: all to the origin, velocity
  // components uniform in [-a/2, a/2). No forces, Euler.
  sim::Simulation listing(sim::Integrator::Euler);
  auto& ps = listing.particles();
  for (int i = 0; i < 500; ++i) ps.add({0, 0, 0});
  sim::Random rng(1);
  double next = 1;
  auto scene = make("explosion");
  for (int frame = 0; frame < 330; ++frame) {  // 11 s: bursts at 1, 5 and 9 s
    listing.step(kFrame);
    if (listing.time() >= next - 1e-9) {
      for (int i = 0; i < ps.size(); ++i) {
        ps.setPosition(i, Eigen::Vector3d::Zero());
        const double vx = rng.uniform(-30, 30), vy = rng.uniform(-30, 30),
                     vz = rng.uniform(-30, 30);
        ps.setVelocity(i, {vx, vy, vz});
      }
      next += 4;
    }
    scene->step(kFrame);
    if (frame == 200) expectSameState(*scene, listing);
  }
  EXPECT_EQ(next, 13);
  expectSameState(*scene, listing);
}

TEST(ThesisListing52, WaterSceneIsTheListingBitForBit) {
  // createFromMesh(plane.ase, edge lengths, 10, 0); the border blocked (i, 16i, 16i + 15,
  // i + 240); particle 135 pulled to y = 30. Dormand-Prince, the demo's measured solver.
  sim::Simulation listing(sim::Integrator::Dopri5);
  const sim::Mesh mesh = io::loadMesh(Assets::locate().file("meshes/water_grid.ase"));
  sim::addParticlesFromMesh(listing.particles(), mesh, 1.0);
  listing.forces().add<sim::SpringForce>(
      sim::springsFromMesh(mesh, sim::RestLength::edgeLength(), 10, 0));
  auto& ps = listing.particles();
  for (int i = 0; i < 16; ++i) {
    ps.block(i);
    ps.block(i * 16);
    ps.block(i * 16 + 15);
    ps.block(i + 240);
  }
  Eigen::Vector3d x = ps.position(135);
  x.y() = 30;
  ps.setPosition(135, x);

  auto scene = make("water");
  EXPECT_EQ(scene->particles().blockedFlags(), ps.blockedFlags());
  for (int frame = 0; frame < 60; ++frame) {
    listing.step(kFrame);
    scene->step(kFrame);
  }
  expectSameState(*scene, listing);
}

TEST(ThesisListing52, ARepeatingEventHappensAtEachPeriodAndAtMostAsOften) {
  auto scene = make("explosion", {"first=0", "every=0.5"});
  const auto& s = static_cast<const SceneDemo&>(*scene).scene();
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].last, 0);  // at t = 0, before any step
  for (int frame = 0; frame < 31; ++frame) scene->step(kFrame);
  // Fired at 0, 0.5 and 1 s; next due at 1.5 s.
  EXPECT_NEAR(s.events[0].last, 1, 1e-9);
  EXPECT_DOUBLE_EQ(s.events[0].time, 1.5);
  EXPECT_LE(scene->particles().positions().cwiseAbs().maxCoeff(), 30 * (kFrame + 1e-9));
}

TEST(ThesisListing52, TheFormatRefusesWhatItCannotDo) {
  using scene::testing::errorsOf;
  // Whole-number draws need whole bounds.
  std::string e = errorsOf("bad_integers", R"([emitters.e]
velocity = "box"
velocity_integers = true
velocity_min = [-1.5, 0, 0]
)");
  EXPECT_NE(e.find("emitters.e.velocity_min: velocity_integers needs whole numbers"),
            std::string::npos)
      << e;
  // A pinned particle cannot be placed.
  e = errorsOf("bad_place", R"([sets.grid]
kind = "mesh"
file = "meshes/water_grid.ase"
pin_border = true
[events.pull]
kind = "place"
time = 0
set = "grid"
particles = [135, 15]
y = 30
)");
  EXPECT_NE(e.find("events.pull.particles: particle 15 is pinned"), std::string::npos) << e;
  // Scatter bounds in order; `every` not negative.
  e = errorsOf("bad_scatter", R"([sets.c]
kind = "line"
count = 3
[events.boom]
kind = "scatter"
time = 1
every = -1
velocity_min = [1, 1, 1]
velocity_max = [0, 2, 2]
)");
  EXPECT_NE(e.find("events.boom.velocity_max: below velocity_min"), std::string::npos) << e;
  EXPECT_NE(e.find("events.boom.every: -1 is out of range"), std::string::npos) << e;
}

TEST(ThesisListing52, PinBorderBlocksTheRimOfAMeshAndNothingElse) {
  auto scene = make("water");
  const auto& ps = scene->particles();
  int blocked = 0;
  for (int i = 0; i < ps.size(); ++i) {
    const bool rim = i < 16 || i >= 240 || i % 16 == 0 || i % 16 == 15;
    EXPECT_EQ(ps.isBlocked(i), rim) << i;
    blocked += rim;
  }
  EXPECT_EQ(blocked, 60);
}

TEST(ThesisListing52, AgingCountsLifetimesInLifeUnits) {
  // fade 0.6: every living spark loses 0.6 life units a second, 0.02 a frame at 30 fps; one
  // whose life ran out was born again with a fresh life in [0, 1].
  auto fast = make("fireworks", {"fade=0.6"});
  const auto& e = *static_cast<const SceneDemo&>(*fast).scene().emitters.front();
  EXPECT_EQ(e.spec().aging, 0.6);
  const Eigen::VectorXd before = fast->particles().lifetimes();
  fast->step(kFrame);
  const Eigen::VectorXd& after = fast->particles().lifetimes();
  int aged = 0, reborn = 0;
  for (int i = 0; i < after.size(); ++i) {
    if (before[i] - 0.6 * kFrame > 0) {  // alive (the emitter ends a life at 0)
      EXPECT_EQ(after[i], before[i] - 0.6 * kFrame) << i;
      ++aged;
    } else {
      EXPECT_GE(after[i], 0);
      EXPECT_LT(after[i], 1);
      ++reborn;
    }
  }
  EXPECT_EQ(e.born(), 500 + reborn);
  EXPECT_GT(reborn, 0);  // 2 % of the lives end in the first frame
  EXPECT_GT(aged, 400);
}

}  // namespace
}  // namespace opensim::demos
