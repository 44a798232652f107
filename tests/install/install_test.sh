#!/usr/bin/env bash
# The install tree as its users meet it; one step per ctest test (tests/install/CMakeLists.txt).
#   install_test.sh STEP SOURCE_DIR BUILD_DIR WORK_DIR
# Steps: install, find-package, sim-without-gl, pkg-config, program-elsewhere,
#        add-subdirectory, sim-only, no-osmesa.
set -euo pipefail
step=$1 src=$2 build=$3 work=$4
prefix=$work/prefix
consumer=$src/tests/install/consumer
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# Everything but Eigen hidden from CMake: no pkg-config modules (assimp, OSMesa, EGL, GLEW,
# FFmpeg), and the CMake packages the other layers and the suites use disabled.
empty=$work/empty-pkgconfig
hidden=(-DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON
        -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
        -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=ON -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON)
hide() { mkdir -p "$empty"; (export PKG_CONFIG_LIBDIR="$empty" PKG_CONFIG_PATH=; "$@"); }

configure() {  # configure DIR ARGS...: a fresh configure (objects of a past run are reused
  local dir=$1; shift  # when their commands are unchanged), Ninja, the same compiler
  rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles/CMakeConfigureLog.yaml"
  cmake -G Ninja -B "$dir" -DCMAKE_BUILD_TYPE=Release ${CXX:+-DCMAKE_CXX_COMPILER=$CXX} \
    ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} "$@"
}

case $step in
install)
  rm -rf "$prefix"
  cmake --install "$build" --prefix "$prefix"
  for f in include/opensim/sim/particle_system.h include/opensim/version.h \
           include/opensim/image/image.h lib/cmake/OpenSIM/OpenSIMConfig.cmake \
           lib/cmake/OpenSIM/OpenSIMConfigVersion.cmake lib/pkgconfig/opensim-sim.pc \
           bin/opensim share/opensim/shaders/mesh.vert share/opensim/assets/meshes; do
    [ -e "$prefix/$f" ] || fail "cmake --install did not install $f"
  done
  [ ! -e "$prefix/include/opensim/render/gl.h" ] || fail "the internal render/gl.h was installed"
  ;;
find-package)
  configure "$work/find-package" -S "$consumer" -DCMAKE_PREFIX_PATH="$prefix" \
    -DOPENSIM_COMPONENTS="base;sim;io;image;render;analysis;scenes;demos;app"
  cmake --build "$work/find-package"
  "$work/find-package/consumer"
  "$work/find-package/consumer_render"
  ;;
sim-without-gl)
  # COMPONENTS sim of the full install needs Eigen only ...
  hide configure "$work/sim-without-gl" -S "$consumer" -DCMAKE_PREFIX_PATH="$prefix" "${hidden[@]}"
  cmake --build "$work/sim-without-gl"
  "$work/sim-without-gl/consumer"
  # ... while the GL layer, with pkg-config itself left but its modules hidden, is not
  # found, and says what it needs (so the hiding is real).
  if hide configure "$work/render-without-gl" -S "$consumer" -DCMAKE_PREFIX_PATH="$prefix" \
       -DOPENSIM_COMPONENTS=render >"$work/render-without-gl.log" 2>&1; then
    fail "find_package(OpenSIM COMPONENTS render) succeeded with pkg-config modules hidden"
  fi
  grep -q "OpenSIM needs the pkg-config modules" "$work/render-without-gl.log" ||
    fail "the failure does not say which pkg-config modules OpenSIM's render layer needs"
  ;;
pkg-config)
  flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs opensim-sim)
  echo "pkg-config --cflags --libs opensim-sim: $flags"
  # shellcheck disable=SC2086
  ${CXX:-c++} -std=c++20 -O1 -o "$work/pkg-config-consumer" "$consumer/main.cpp" $flags
  "$work/pkg-config-consumer"
  ;;
program-elsewhere)
  # The installed tree moved elsewhere, run from a third folder with a bare environment:
  # nothing points at the source or build tree, and no source path is compiled in.
  moved=$(mktemp -d /tmp/opensim-moved.XXXXXX) cwd=$(mktemp -d /tmp/opensim-cwd.XXXXXX)
  trap 'rm -rf "$moved" "$cwd"' EXIT
  cp -a "$prefix/." "$moved/"
  if grep -qF "$src" "$moved/bin/opensim"; then fail "bin/opensim contains the source path $src"; fi
  (cd "$cwd" && env -i PATH=/usr/bin:/bin HOME="$cwd" "$moved/bin/opensim" render rope \
     --seconds 1 --out renders)
  [ -s "$cwd/renders/rope/rope.mp4" ] || fail "no renders/rope/rope.mp4"
  ls "$cwd"/renders/rope/rope_*.png >/dev/null 2>&1 || fail "no rope stills"
  ;;
add-subdirectory)
  configure "$work/add-subdirectory" -S "$consumer" -DOPENSIM_SOURCE="$src"
  cmake --build "$work/add-subdirectory" --target consumer
  "$work/add-subdirectory/consumer"
  ;;
sim-only)
  # -DOPENSIM_SIM_ONLY=ON with everything but Eigen hidden: configures, builds, installs ...
  # (the sim component alone: built and installed by itself)
  hide configure "$work/sim-only-build" -S "$src" -DOPENSIM_SIM_ONLY=ON "${hidden[@]}"
  cmake --build "$work/sim-only-build" --target opensim_sim
  rm -rf "$work/sim-only-prefix"
  cmake --install "$work/sim-only-build" --prefix "$work/sim-only-prefix" --component sim
  [ -e "$work/sim-only-prefix/lib/libopensim_sim.a" ] || fail "no libopensim_sim.a"
  [ ! -e "$work/sim-only-prefix/lib/libopensim_render.a" ] || fail "render built in SIM_ONLY"
  # ... and find_package(OpenSIM COMPONENTS sim) works against that tree, still hidden.
  hide configure "$work/sim-only-consumer" -S "$consumer" \
    -DCMAKE_PREFIX_PATH="$work/sim-only-prefix" "${hidden[@]}"
  cmake --build "$work/sim-only-consumer"
  "$work/sim-only-consumer/consumer"
  ;;
no-osmesa)
  # -DOPENSIM_OSMESA=OFF (as where Mesa >= 25.1 has none): the render layer builds, installs
  # and runs through EGL alone, without linking libOSMesa.
  configure "$work/no-osmesa-build" -S "$src" -DOPENSIM_OSMESA=OFF -DOPENSIM_BUILD_TESTS=OFF \
    -DOPENSIM_BUILD_BENCHMARKS=OFF
  cmake --build "$work/no-osmesa-build" --target opensim_sim opensim_render
  rm -rf "$work/no-osmesa-prefix"
  for component in base sim image render; do
    cmake --install "$work/no-osmesa-build" --prefix "$work/no-osmesa-prefix" --component $component
  done
  configure "$work/no-osmesa-consumer" -S "$consumer" -DCMAKE_PREFIX_PATH="$work/no-osmesa-prefix" \
    -DOPENSIM_COMPONENTS="sim;render"
  cmake --build "$work/no-osmesa-consumer"
  out=$("$work/no-osmesa-consumer/consumer_render")
  echo "$out"
  [[ $out == *"egl: "* && $out != *osmesa* ]] || fail "expected the EGL backend alone"
  if ldd "$work/no-osmesa-consumer/consumer_render" | grep -q OSMesa; then fail "links libOSMesa"; fi
  ;;
*) fail "unknown step $step" ;;
esac
echo "install_test $step: ok"
