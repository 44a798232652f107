#!/usr/bin/env bash
# Installs what is missing, builds, and renders every demo (MP4, stills, index.html) into
# renders/ (or the folder given as the first argument). Extra arguments go to `opensim render`.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-renders}"
[ $# -gt 0 ] && shift
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --parallel "$(nproc)"
build/release/app/opensim render all --out "$out" "$@"
