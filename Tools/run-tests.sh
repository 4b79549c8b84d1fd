#!/usr/bin/env bash
# Installs what is missing, builds everything the tests need and runs every test.
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$source_dir/Tools/setup.sh" -DMULTIMATERIAL_BUILD_TESTING=ON

cd "$source_dir/build"
ctest --output-on-failure -j"$(nproc)" --timeout 1200
