#!/usr/bin/env bash
# Installs the Debian packages the project needs (when missing; as root, or through sudo),
# then configures the project in build/ and builds the targets named as arguments
# (everything when none). Used by run-main-job.sh, run-tests.sh and CI.
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${MULTIMATERIAL_BUILD_DIR:-$source_dir/build}"

packages=(cmake make g++ ccache libvtk9-dev python3-vtk9 python3-numpy libgtest-dev mricron-data
  clang libclang-rt-14-dev tetgen)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi

options=(-DMULTIMATERIAL_BUILD_TESTING=ON)
if command -v ccache >/dev/null; then
  options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$source_dir" # cache hits across clones in other folders
fi
if [ "${MULTIMATERIAL_FUZZ:-0}" = 1 ]; then
  # clang with libFuzzer's coverage instrumentation and the sanitizers, fuzzers only.
  export CC=clang CXX=clang++
  fuzz="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer"
  options+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$fuzz" "-DCMAKE_C_FLAGS=$fuzz"
    -DMULTIMATERIAL_BUILD_FUZZERS=ON -DMULTIMATERIAL_BUILD_TOOL=OFF -DMULTIMATERIAL_BUILD_BENCHMARK=OFF)
elif [ "${MULTIMATERIAL_SANITIZE:-0}" = 1 ]; then
  # AddressSanitizer and UndefinedBehaviorSanitizer over the C++ test suite; any report
  # aborts the test that triggers it.
  sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  options+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$sanitize" "-DCMAKE_C_FLAGS=$sanitize"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
    -DMULTIMATERIAL_BUILD_TOOL=OFF -DMULTIMATERIAL_BUILD_BENCHMARK=OFF)
else
  options+=(-DCMAKE_BUILD_TYPE=Release)
fi
echo "== configuring $build_dir"
cmake -S "$source_dir" -B "$build_dir" "${options[@]}" >/dev/null
echo "== building ${*:-everything}"
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
