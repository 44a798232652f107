// Checkpoints: every demo saved mid-run and restored into a fresh demo steps on to exactly
// the state of the run that was never stopped; damaged files are refused by name.
#include "demos/checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "demos/demo.h"
#include "sim/simulation.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
namespace od = opensim::demos;

namespace {

constexpr double kFrame = 1.0 / 30;

std::string stateOf(const od::Demo& demo) {
  od::StateWriter out;
  EXPECT_TRUE(demo.saveState(out));
  return out.bytes();
}

class EveryDemo : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDemo, RestoredMidRunContinuesBitForBit) {
  const od::DemoInfo& info = od::findDemo(GetParam());
  const od::Assets assets = od::Assets::locate();
  // Frames 0..24 in one go; and frames 0..12 saved, restored into a new demo, on to 24.
  // Fireworks' sparks die and are reborn from its generator within these frames (fade 0.3
  // a second, lifetimes up to 1: a fifth of them in 0.8 s), explosion bursts at its start.
  auto whole = info.make({}, assets);
  auto first = info.make({}, assets);
  for (int f = 0; f < 12; ++f) {
    whole->step(kFrame);
    first->step(kFrame);
  }
  const std::string saved = stateOf(*first);
  first.reset();
  auto resumed = info.make({}, assets);
  od::StateReader in(saved, "test");
  resumed->restoreState(in);
  in.finish();
  EXPECT_EQ(stateOf(*resumed), saved);
  for (int f = 12; f < 24; ++f) {
    whole->step(kFrame);
    resumed->step(kFrame);
  }
  EXPECT_EQ(resumed->simulation().stateHash(), whole->simulation().stateHash());
  EXPECT_EQ(resumed->time(), whole->time());
  EXPECT_EQ(stateOf(*resumed), stateOf(*whole)) << "random generators, lifetimes or trails";
}

std::vector<std::string> demoNames() {
  std::vector<std::string> names;
  for (const auto& d : od::registry()) names.push_back(d.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Checkpoint, EveryDemo, ::testing::ValuesIn(demoNames()),
                         [](const auto& param) { return param.param; });

TEST(Checkpoint, ARestoreOfAnotherParticleCountIsRefused) {
  const od::DemoInfo& info = od::findDemo("fireworks");
  const od::Assets assets = od::Assets::locate();
  const std::string saved = stateOf(*info.make({"particles=100"}, assets));
  auto other = info.make({"particles=200"}, assets);
  od::StateReader in(saved, "ckpt");
  EXPECT_THROW(other->restoreState(in), od::CheckpointError);
}

class CheckpointFile : public ::testing::Test {
 protected:
  opensim::testing::TempFolder folder{"checkpoint_file"};
  fs::path file = folder / "run.ckpt";
  od::Checkpoint c{"fireworks", "seed=1\nfps=30\n", 150, std::string("\0\1state\xff", 8)};
  std::string bytes() {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void rewrite(const std::string& b) { std::ofstream(file, std::ios::binary) << b; }
  std::string errorReading() {
    try {
      od::readCheckpoint(file);
    } catch (const od::CheckpointError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST_F(CheckpointFile, RoundTrips) {
  od::writeCheckpoint(file, c);
  const od::Checkpoint back = od::readCheckpoint(file);
  EXPECT_EQ(back.demo, c.demo);
  EXPECT_EQ(back.run, c.run);
  EXPECT_EQ(back.frame, 150);
  EXPECT_EQ(back.state, c.state);
}

TEST_F(CheckpointFile, AFlippedBitFailsTheChecksum) {
  od::writeCheckpoint(file, c);
  std::string b = bytes();
  b[b.size() / 2] ^= 0x10;
  rewrite(b);
  EXPECT_NE(errorReading().find("checksum"), std::string::npos) << errorReading();
  EXPECT_NE(errorReading().find(file.string()), std::string::npos);
}

TEST_F(CheckpointFile, ATruncatedFileIsRefused) {
  od::writeCheckpoint(file, c);
  rewrite(bytes().substr(0, 30));
  EXPECT_NE(errorReading().find("checksum"), std::string::npos) << errorReading();
  rewrite("PNG");
  EXPECT_NE(errorReading().find("not an OpenSIM checkpoint"), std::string::npos);
}

TEST_F(CheckpointFile, AnotherVersionIsNamed) {
  od::writeCheckpoint(file, c);
  std::string b = bytes();
  b[8] = 9;  // the version follows the 8-byte magic; then a correct checksum for it
  const std::uint64_t sum = opensim::sim::fnv1a(b.data(), b.size() - 8);
  for (int k = 0; k < 8; ++k) b[b.size() - 8 + size_t(k)] = char((sum >> (8 * k)) & 0xff);
  rewrite(b);
  EXPECT_NE(errorReading().find("format version 9"), std::string::npos) << errorReading();
}

}  // namespace
