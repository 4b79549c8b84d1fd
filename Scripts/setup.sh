#!/usr/bin/env bash
# Installs the Debian packages the project needs (when missing; as root, or through sudo),
# then configures the project in build/ and builds the targets named as arguments
# (everything when none). Used by run-main-job.sh, run-tests.sh and CI.
#
# MULTIMATERIAL_PARAVIEW=1 makes the tree the ParaView plugin tree instead (build-paraview/
# in run-tests.sh): it installs the `paraview` package without its recommendations
# (python3-paraview, recommended, would remove python3-vtk9 and libvtk9-dev) and unpacks
# ParaView's development files into the tree's prefix/ (Scripts/paraview-prefix.sh).
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${MULTIMATERIAL_BUILD_DIR:-$source_dir/build}"
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
apt_updated=0

# install_missing [apt-get options --] package...: installs the packages not installed yet,
# refusing to go on if apt-get would remove anything (other trees need what is there).
install_missing() {
  local apt_options=()
  if [ "${1:-}" != "${1#-}" ]; then
    while [ "$1" != -- ]; do apt_options+=("$1"); shift; done
    shift
  fi
  local missing=() package
  for package in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "== installing: ${missing[*]}"
  if [ "$apt_updated" = 0 ]; then
    "${as_root[@]}" apt-get update -qq
    apt_updated=1
  fi
  local removals
  removals=$(apt-get install -s "${apt_options[@]}" "${missing[@]}" | grep '^Remv' || true)
  if [ -n "$removals" ]; then
    echo "setup.sh: installing ${missing[*]} would remove packages; refusing:" >&2
    echo "$removals" >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq "${apt_options[@]}" \
    "${missing[@]}" >/dev/null
}

install_missing cmake make g++ ccache libvtk9-dev python3-vtk9 python3-numpy libgtest-dev \
  libcli11-dev nlohmann-json3-dev mricron-data clang libclang-rt-14-dev xvfb xauth tetgen \
  openmpi-bin

# Prefix /usr, as Debian's packages are built: GNUInstallDirs then picks the multiarch
# library folder (lib/x86_64-linux-gnu) where Debian's VTK and ParaView live, and the .deb
# made from build/ and build-paraview/ (Scripts/test-package.sh) installs there. Install
# these trees through that package, or with `cmake --install DIR --prefix ...`.
options=(-DMULTIMATERIAL_BUILD_TESTING=ON -DCMAKE_INSTALL_PREFIX=/usr)
if command -v ccache >/dev/null; then
  options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$source_dir" # cache hits across clones in other folders
fi
# The sanitizer trees leave out UBSan's dynamic-type check (vptr): the core is linked into
# a test program twice (into the module, its symbols hidden, and into the program for the
# unit tests), so the type information of its classes exists twice, and the check reports
# an object of one copy against the other copy's type (VTK's thread-local storage in the
# crossing search, first seen when the core became its own target). Every other check
# stays on.
no_vptr="-fno-sanitize=vptr"
if [ "${MULTIMATERIAL_PARAVIEW:-0}" = 1 ]; then
  install_missing --no-install-recommends -- paraview openmpi-bin
  "$source_dir/Scripts/paraview-prefix.sh" "$build_dir/prefix"
  options+=(-DCMAKE_BUILD_TYPE=Release -DMULTIMATERIAL_BUILD_PARAVIEW_PLUGIN=ON
    "-DParaView_DIR=$build_dir/prefix/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11")
elif [ "${MULTIMATERIAL_FUZZ:-0}" = 1 ]; then
  # clang with libFuzzer's coverage instrumentation and the sanitizers, fuzzers only.
  export CC=clang CXX=clang++
  fuzz="-fsanitize=address,undefined,fuzzer-no-link $no_vptr -fno-sanitize-recover=all -fno-omit-frame-pointer"
  options+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$fuzz" "-DCMAKE_C_FLAGS=$fuzz"
    -DMULTIMATERIAL_BUILD_FUZZERS=ON -DMULTIMATERIAL_BUILD_TOOL=OFF -DMULTIMATERIAL_BUILD_BENCHMARK=OFF
    -DMULTIMATERIAL_WRAP_PYTHON=OFF)
elif [ "${MULTIMATERIAL_SANITIZE:-0}" = 1 ]; then
  # AddressSanitizer and UndefinedBehaviorSanitizer over the C++ test suite; any report
  # aborts the test that triggers it.
  sanitize="-fsanitize=address,undefined $no_vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  options+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$sanitize" "-DCMAKE_C_FLAGS=$sanitize"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
    -DMULTIMATERIAL_BUILD_TOOL=OFF -DMULTIMATERIAL_BUILD_BENCHMARK=OFF -DMULTIMATERIAL_WRAP_PYTHON=OFF)
else
  options+=(-DCMAKE_BUILD_TYPE=Release)
fi
echo "== configuring $build_dir"
cmake -S "$source_dir" -B "$build_dir" "${options[@]}" >/dev/null
echo "== building ${*:-everything}"
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
