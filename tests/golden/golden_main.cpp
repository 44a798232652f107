// The golden tests' main: GoogleTest's flags, plus --update (same as OPENSIM_UPDATE_GOLDENS=1),
// which rewrites the goldens and state hashes that no longer match (scripts/update-goldens.sh).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/golden/golden_env.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);  // removes the --gtest_* flags it knows
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--update") {
      opensim::golden::setUpdateMode(true);
    } else {
      std::fprintf(stderr, "%s: unknown argument '%s'; valid: --update and GoogleTest's flags\n",
                   argv[0], argv[i]);
      return 2;
    }
  }
  if (opensim::golden::updateMode()) {
    std::printf(
        "golden update mode: goldens and state hashes in %s that no longer match are "
        "rewritten\n",
        opensim::golden::goldenDir().c_str());
  }
  return RUN_ALL_TESTS();
}
