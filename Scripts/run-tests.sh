#!/usr/bin/env bash
# Installs what is missing, builds everything the tests need and runs every test: the
# whole suite in build/ (C++, tool, Python package), the ParaView plugin's pvbatch and MPI
# tests in build-paraview/, the C++ suite again under AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/, then bounded libFuzzer runs and the stored
# fuzz regressions in build-fuzz/ (clang); last the .deb of build/ and build-paraview/
# (Scripts/test-package.sh).
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$source_dir/Scripts/setup.sh"
(cd "$source_dir/build" && ctest --output-on-failure -j"$(nproc)" --timeout 1200)

MULTIMATERIAL_PARAVIEW=1 MULTIMATERIAL_BUILD_DIR="$source_dir/build-paraview" \
  "$source_dir/Scripts/setup.sh"
(cd "$source_dir/build-paraview" && ctest --output-on-failure --timeout 1200)

MULTIMATERIAL_SANITIZE=1 MULTIMATERIAL_BUILD_DIR="$source_dir/build-asan" \
  "$source_dir/Scripts/setup.sh" MultiMaterialTests
(cd "$source_dir/build-asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$(nproc)" --timeout 1800)

MULTIMATERIAL_FUZZ=1 MULTIMATERIAL_BUILD_DIR="$source_dir/build-fuzz" \
  "$source_dir/Scripts/setup.sh" FuzzCubeCases FuzzFilterChain FuzzImageReaders
(cd "$source_dir/build-fuzz" && ctest --output-on-failure -L '^fuzz$' -j"$(nproc)" --timeout 600)

# The .deb made from build/ and build-paraview/: installed, tried outside the trees, removed.
"$source_dir/Scripts/test-package.sh"
