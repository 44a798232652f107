#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite twice: the Release preset,
# then the debug preset under ASan/UBSan with leak detection (CMakePresets.json; leaks inside
# third-party libraries are suppressed by tests/sanitizers/lsan.supp, nothing else). The
# debug test preset sets OPENSIM_SANITIZED=1 for tests that need a lighter workload there.
# Arguments go to both ctest runs; OPENSIM_TEST_PASSES="release" skips the sanitizer pass.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
for pass in ${OPENSIM_TEST_PASSES:-release debug}; do
  echo "test.sh: $pass pass"
  cmake --preset "$pass"
  cmake --build --preset "$pass" --parallel "$(nproc)"
  ctest --preset "$pass" --parallel "$(nproc)" "$@"
done
