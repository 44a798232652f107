#!/usr/bin/env bash
# Updates the golden images and state hashes in tests/golden/ (see tests/golden/README.md).
#
#   scripts/update-goldens.sh            every demo in the registry
#   scripts/update-goldens.sh rope cloth only these demos
#
# Builds opensim_golden_tests (in $OPENSIM_BUILD_DIR, default build/release) and runs it once
# with --update: a still that no golden (or alternate) matches within the demo's thresholds
# is rewritten, a missing one is created, one that matches is left alone byte for byte, a
# blank or uniform render is refused; state hashes that changed are rewritten; with no demo
# named, goldens no still renders any more are removed. Then runs the golden tests normally to
# verify, and lists what changed. Review the changes (git diff --stat tests/golden) before
# committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${OPENSIM_BUILD_DIR:-build/release}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target opensim_golden_tests --parallel "$(nproc)"
bin="$build/tests/golden/opensim_golden_tests"

if [ $# -eq 0 ]; then
  filter='Demos/GoldenImages.*:Demos/StateHashes.*:GoldenFiles.*:StateHashFile.*'
  verify='*'
else
  filter='' verify=''
  for demo in "$@"; do
    if ! "$bin" --gtest_list_tests | grep -q "^  StillsMatchCommittedGoldens/$demo  #"; then
      echo "update-goldens: unknown demo '$demo' (see: opensim list)" >&2
      exit 2
    fi
    filter+="Demos/GoldenImages.*/$demo:Demos/StateHashes.*/$demo:"
    verify+="*/$demo:"
  done
fi

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
"$bin" --update --gtest_filter="$filter" >"$log" 2>&1 || status=$?
changes="$(grep '^golden update: ' "$log" | sed 's/^golden update: /  /' || true)"
if [ "$status" -ne 0 ]; then
  grep -E 'Failure|FAILED|blank' "$log" >&2 || true
  echo "update-goldens: the update run failed (exit $status); full log:" >&2
  cat "$log" >&2
  exit 1
fi
if [ -n "$changes" ]; then
  echo "update-goldens: changed $(printf '%s\n' "$changes" | wc -l) file entries:"
  printf '%s\n' "$changes"
else
  echo "update-goldens: every golden and state hash already matches; nothing changed"
fi

echo "update-goldens: verifying with a normal run"
if ! "$bin" --gtest_filter="$verify" >"$log" 2>&1; then
  grep -E 'Failure|FAILED' -A4 "$log" >&2 || true
  echo "update-goldens: the verification run failed" >&2
  exit 1
fi
echo "update-goldens: all golden tests pass; changes to review and commit:"
git status --short -- tests/golden || true
