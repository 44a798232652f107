// The simulation's regression check: each demo's particle state after N frames (bit for bit,
// as an FNV-1a hash) against the value committed in tests/golden/state_hashes.txt.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/particle_system.h"
#include "sim/simulation.h"
#include "tests/golden/golden_demo_names.h"
#include "tests/golden/golden_env.h"

namespace opensim::golden {
namespace {
namespace fs = std::filesystem;

StateHash stateAfter(const demos::DemoInfo& info, int frames) {
  auto demo = info.make({}, demos::Assets::locate());
  for (int i = 0; i < frames; ++i) demo->step(1.0 / kFps);
  const auto& x = demo->particles().positions();
  const auto& v = demo->particles().velocities();
  StateHash h;
  h.frames = frames;
  h.particles = int(x.cols());
  // The same bytes as sim::Simulation::stateHash: x, then v.
  h.hash = sim::fnv1a(x.data(), sizeof(double) * size_t(x.size()));
  h.hash = sim::fnv1a(v.data(), sizeof(double) * size_t(v.size()), h.hash);
  if (x.cols() > 0) {
    const Eigen::Vector3d mean = x.rowwise().mean();
    for (int k = 0; k < 3; ++k) h.centroid[k] = mean[k];
  }
  return h;
}

double centroidShift(const StateHash& a, const StateHash& b) {
  return std::hypot(a.centroid[0] - b.centroid[0], a.centroid[1] - b.centroid[1],
                    a.centroid[2] - b.centroid[2]);
}

class StateHashes : public ::testing::TestWithParam<std::string> {};

TEST_P(StateHashes, MatchCommittedValue) {
  const demos::DemoInfo& info = demos::findDemo(GetParam());
  const int frames = thresholds().settingsFor(info.name).hashFrames;
  const StateHash now = stateAfter(info, frames);
  EXPECT_EQ(stateAfter(info, frames).hash, now.hash)
      << info.name << ": two runs from the same start differ; the demo is not deterministic";

  const fs::path path = stateHashesPath();
  auto committed = readStateHashes(path);
  const auto it = committed.find(info.name);
  const bool same = it != committed.end() && it->second.frames == now.frames &&
                    it->second.particles == now.particles && it->second.hash == now.hash;
  if (updateMode()) {
    if (!same) {
      const std::string was =
          it == committed.end() ? "new" : "was " + formatStateHash(info.name, it->second);
      committed[info.name] = now;
      writeStateHashes(path, committed);
      logUpdate("state_hashes.txt: " + formatStateHash(info.name, now) + " (" + was + ")");
    }
    return;
  }
  ASSERT_NE(it, committed.end()) << path.string() << ": no committed hash for " << info.name
                                 << "; the new line is\n  " << formatStateHash(info.name, now)
                                 << "\n(scripts/update-goldens.sh adds it)";
  const StateHash& old = it->second;
  EXPECT_TRUE(same)
      << info.name << ": the state after " << now.frames << " frames is not the committed one ("
      << path.string() << ")\n"
      << "  committed: " << formatStateHash(info.name, old) << "\n"
      << "  now:       " << formatStateHash(info.name, now) << "\n"
      << "  particles " << old.particles << " -> " << now.particles << ", frames " << old.frames
      << " -> " << now.frames << ", mean position moved by " << centroidShift(old, now)
      << " (a shift near rounding level suggests another compiler, flags or CPU; a larger "
         "one a change of behaviour, unless the demo amplifies rounding)\n"
      << "If intended, run scripts/update-goldens.sh";
}

INSTANTIATE_TEST_SUITE_P(Demos, StateHashes, ::testing::ValuesIn(registryDemoNames()), testNameOf);

TEST(StateHashFile, EveryEntryNamesARegisteredDemo) {
  const auto names = registryDemoNames();
  auto hashes = readStateHashes(stateHashesPath());
  bool removed = false;
  for (auto it = hashes.begin(); it != hashes.end();) {
    if (std::find(names.begin(), names.end(), it->first) != names.end()) {
      ++it;
    } else if (updateMode()) {
      logUpdate("state_hashes.txt: removed " + it->first + " (no such demo)");
      it = hashes.erase(it);
      removed = true;
    } else {
      ADD_FAILURE() << stateHashesPath().string() << ": '" << it->first
                    << "' is not a registered demo (scripts/update-goldens.sh removes it)";
      ++it;
    }
  }
  if (removed) writeStateHashes(stateHashesPath(), hashes);
}

}  // namespace
}  // namespace opensim::golden
