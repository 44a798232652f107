#!/usr/bin/env bash
# Installs what is missing, builds and runs the test suite twice: the Release preset (every
# test), then the debug preset under ASan/UBSan with leak detection (CMakePresets.json; leaks
# inside third-party libraries are suppressed by tests/sanitizers/lsan.supp, nothing else).
# The sanitizer pass builds and runs the tests labelled `sanitized`: the layers that read
# untrusted input or do the arithmetic, without GL: base, sim (with io's mesh files), analysis,
# image, scene (the reader and the text check, opensim_scene_reader_tests) and the fuzz corpus
# replay. The GL, demo and program suites run in the Release pass only: their ASan build alone
# is about 3.7x the Release compile and would take CI past its time limit.
# Under the sanitizers (OPENSIM_SANITIZED=1, set by the debug test preset) the two tunnelling
# tests of tests/analysis shoot a tenth of their shots.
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
