#!/usr/bin/env bash
# Installs the Debian 12 packages OpenSIM builds, tests and benchmarks with.
# Safe to re-run: apt-get skips what is already installed.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev                                   # sim/
  libosmesa6-dev libglew-dev libstb-dev           # render/
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libassimp-dev                                   # meshes
  libcli11-dev                                    # the opensim program
  libgtest-dev libgmock-dev libbenchmark-dev      # tests/, bench/
  libboost-dev                                    # odeint, the integrator peer
  openimageio-tools                               # idiff, the image-compare peer
  gnuplot-nox                                     # work-precision plots
  libtomlplusplus-dev libmuparser-dev             # scene files (TOML) and their expressions
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
