// Shared by the distributed tests: the program run as a child, fresh folders, and the
// frame-by-frame comparison of two videos after decoding.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/program/program_run.h"
#include "tests/render/video_decode.h"
#include "tests/support/temp_folder.h"

namespace opensim::testing {

inline std::filesystem::path freshFolder(const std::string& name) {
  // One per process (ctest runs each test in its own process, several at once), removed at
  // its exit.
  static const TempFolder root("distributed");
  const auto dir = root / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Both decode to `frames` frames, each the same RGBA bytes.
inline void expectSameFrames(const std::filesystem::path& a, const std::filesystem::path& b,
                             int frames) {
  const auto va = render::testing::decodeVideo(a), vb = render::testing::decodeVideo(b);
  ASSERT_EQ(int(va.frames.size()), frames) << a;
  ASSERT_EQ(int(vb.frames.size()), frames) << b;
  int differing = 0, firstDiffering = -1;
  for (int f = 0; f < frames; ++f) {
    if (va.frames[size_t(f)].rgba != vb.frames[size_t(f)].rgba) {
      if (firstDiffering < 0) firstDiffering = f;
      ++differing;
    }
  }
  EXPECT_EQ(differing, 0) << a << " and " << b << " differ in " << differing
                          << " frames, the first " << firstDiffering;
}

}  // namespace opensim::testing
