#!/usr/bin/env bash
# Installs the Debian 12 packages OpenSIM builds, tests and benchmarks with.
# Safe to re-run: apt-get skips what is already installed.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev                                   # sim/
  libosmesa6-dev libglew-dev libstb-dev           # render/
  libegl-dev                                      # render/: the EGL surfaceless context
  fonts-dejavu-core                               # the overlay text font (render/font.cpp)
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libassimp-dev                                   # meshes
  libcli11-dev                                    # the opensim program
  nlohmann-json3-dev                              # run.json records (app/run_record.cpp)
  libsqlite3-dev                                  # the catalogue of runs (app/catalogue.cpp)
  libcmark-gfm-dev libjs-katex                    # the gallery page's notes and equations
  chromium                                        # the gallery page's browser test
  libgtest-dev libgmock-dev libbenchmark-dev      # tests/, bench/
  libboost-dev                                    # odeint, the integrator peer
  openimageio-tools                               # idiff, the image-compare peer
  gnuplot-nox                                     # work-precision plots
  clang clang-format                              # fuzz/ (libFuzzer), check-format.sh
  libtomlplusplus-dev libmuparser-dev             # scene files (TOML) and their expressions
  pybind11-dev python3-dev python3-numpy          # the Python module (python/)
  python3-pytest jupyter-nbconvert python3-ipykernel python3-matplotlib  # its tests, notebooks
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
