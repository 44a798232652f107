// Prints ratios measured in one run (the machine is shared; absolute times are noise):
//  1. loading scenes/rope.toml (read, validate, build) against rendering its first second
//     (30 frames, 1280x720, 4 samples, as `opensim render rope` does);
//  2. stepping each converted scene against its thesis listing built in C++ (the calls of the
//     C++ demo it replaced), in interleaved rounds, frames per second of each and their ratio;
//  3. the new effects' loading against their first second rendered (as 1.), and the flock
//     scene's step at 1k, 10k and 100k birds at one density: time per bird against 1k's, and
//     time per neighbour pair (the work a step does) against 1k's (1.00x = linear in n). In a
//     ball of 1k birds most sit within sight of the edge and see fewer neighbours, so the
//     pairs a bird grow with n at one density; the cost of a pair is what must stay flat.
// Usage: opensim_scene_bench [rounds]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/render_job.h"
#include "demos/demo.h"
#include "demos/frame_source.h"
#include "demos/particle_demo.h"
#include "render/context.h"
#include "render/renderer.h"
#include "sim/forces.h"
#include "sim/neighbour_grid.h"
#include "sim/simulation.h"

namespace od = opensim::demos;
namespace sim = opensim::sim;
using Clock = std::chrono::steady_clock;

namespace {

// Ordered pairs within `sight` (the flock scene's default), counted on the neighbour grid.
double neighbourPairs(const Eigen::Matrix3Xd& x, double sight) {
  sim::NeighbourGrid grid;
  grid.build(x, sight);
  double pairs = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    grid.forEachNear(x.col(i), sight, [&](int j, double) { pairs += (j != i); });
  return pairs;
}

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

void ropeListing(sim::Simulation& s) {
  auto& ps = s.particles();
  for (int i = 0; i < 20; ++i) ps.add({0, 100, 10.0 * i}, {0, 0, 0}, 1.0);
  sim::SpringList springs;
  for (int i = 0; i + 1 < 20; ++i) springs.add(i, i + 1, 10, 20, 2);
  ps.block(0);
  s.forces().add<sim::SpringForce>(springs);
  s.forces().add<sim::Weight>(Eigen::Vector3d(0, -9.0, 0));
}

// Thesis 5.1.1 as the old ChargesDemo built it.
void chargesListing(sim::Simulation& s) {
  auto& ps = s.particles();
  for (double x : {-10.0, -5.0, 5.0, 10.0}) ps.add({x, 0, 0}, {0, 0, 0}, 1.0, 1.0);
  ps.block(0);
  ps.block(3);
  s.forces().add<sim::PairwiseCoulomb>(200.0);
}

// The C++ demo classes these scenes replaced were ParticleDemos around the listing's calls:
// the same sub-steps, interrupt and float-range checks as the scene path, so the ratio is
// what the scene itself costs.
class ListingDemo : public od::ParticleDemo {
 public:
  explicit ListingDemo(void (*build)(sim::Simulation&))
      : ParticleDemo(od::Params::resolve(
            "listing",
            {od::integratorParam(sim::Integrator::VelocityVerlet), od::stepParam(1.0 / 30)}, {})) {
    build(sim_);
  }
  void draw(od::DrawContext&) const override {}
};

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const od::Assets assets = od::Assets::locate();
  const od::DemoInfo& rope = od::findDemo("rope");

  // 1. Load against the first second of rendering.
  double load = 1e30;
  for (int k = 0; k < 20; ++k) {
    const auto t = Clock::now();
    auto demo = rope.make({}, assets);
    load = std::min(load, seconds(t));
  }
  opensim::render::OffscreenContext context({1280, 720, 4});
  opensim::render::Renderer renderer(context, od::locateShaders());
  const od::Overlays overlays = od::Overlays::parse(rope.defaultOverlays);
  od::DrawContext draw{renderer, overlays, assets, 1280, 720};
  double firstSecond = 1e30;
  for (int k = 0; k < 3; ++k) {
    od::FrameSource source(rope, rope.make({}, assets), 30);
    const auto t = Clock::now();
    for (int f = 0; f < 30; ++f) source.render(f, draw);
    firstSecond = std::min(firstSecond, seconds(t));
  }
  std::printf(
      "rope: load %.3f ms, first second rendered %.1f ms: load = %.2f %% of it (must be < 5 %%)\n",
      load * 1e3, firstSecond * 1e3, 100 * load / firstSecond);

  // 2. Scene against listing, interleaved; 30000 frames a round (1000 s of simulated time).
  constexpr int kFrames = 30000;
  const struct {
    const char* name;
    void (*listing)(sim::Simulation&);
  } converted[] = {{"rope", ropeListing}, {"charges", chargesListing}};
  for (const auto& c : converted) {
    const od::DemoInfo& info = od::findDemo(c.name);
    double sceneBest = 1e30, listingBest = 1e30;
    for (int r = 0; r < rounds; ++r) {
      auto demo = info.make({}, assets);
      auto t = Clock::now();
      for (int f = 0; f < kFrames; ++f) demo->step(1.0 / 30);
      sceneBest = std::min(sceneBest, seconds(t));
      ListingDemo listing(c.listing);
      t = Clock::now();
      for (int f = 0; f < kFrames; ++f) listing.step(1.0 / 30);
      listingBest = std::min(listingBest, seconds(t));
    }
    std::printf(
        "%s stepping: scene %.0f frames/s, C++ listing %.0f frames/s: scene/listing "
        "time = %.3f (must be within 1.05; best of %d interleaved rounds)\n",
        c.name, kFrames / sceneBest, kFrames / listingBest, sceneBest / listingBest, rounds);
  }

  // 3. The new effects: loading against the first second, then the flock's scaling.
  for (const char* name : {"gases", "flock", "smoke"}) {
    const od::DemoInfo& info = od::findDemo(name);
    double effectLoad = 1e30, effectSecond = 1e30;
    for (int k = 0; k < 5; ++k) {
      const auto t = Clock::now();
      auto demo = info.make({}, assets);
      effectLoad = std::min(effectLoad, seconds(t));
    }
    const od::Overlays none = od::Overlays::parse(info.defaultOverlays);
    od::DrawContext effectDraw{renderer, none, assets, 1280, 720};
    od::FrameSource source(info, info.make({}, assets), 30);
    const auto t = Clock::now();
    for (int f = 0; f < 30; ++f) source.render(f, effectDraw);
    effectSecond = seconds(t);
    std::printf("%s: load %.3f ms, first second rendered %.1f ms: load = %.2f %% of it\n", name,
                effectLoad * 1e3, effectSecond * 1e3, 100 * effectLoad / effectSecond);
  }
  // The ball the birds start in (radius 0.35 reach) grows as n^(1/3): the same density, so
  // the same number of neighbours a bird, at every size.
  const od::DemoInfo& flock = od::findDemo("flock");
  double perBird1k = 0, perPair1k = 0;
  for (int n : {1000, 10000, 100000}) {
    char reach[32];
    std::snprintf(reach, sizeof reach, "reach=%.6g", 16 * std::cbrt(n / 2000.0));
    auto demo = flock.make({"boids=" + std::to_string(n), reach}, assets);
    demo->step(1.0 / 30);  // warm the grid's and the task pool's buffers
    double best = 1e30;
    for (int r = 0; r < rounds; ++r) {
      const auto t = Clock::now();
      for (int f = 0; f < 3; ++f) demo->step(1.0 / 30);
      best = std::min(best, seconds(t) / 3);
    }
    const double perBird = best / n;
    const double pairs = neighbourPairs(demo->simulation().particles().positions(), 2.5);
    const double perPair = best / pairs;
    if (n == 1000) perBird1k = perBird, perPair1k = perPair;
    std::printf(
        "flock %6d birds: %8.3f ms a step, %6.3f us a bird (%.2fx the 1k cost), %5.1f neighbours "
        "a bird, %6.2f ns a pair: %.2fx the 1k cost a pair\n",
        n, best * 1e3, perBird * 1e6, perBird / perBird1k, pairs / n, perPair * 1e9,
        perPair / perPair1k);
  }
  return 0;
}
