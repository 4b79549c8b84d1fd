#!/usr/bin/env bash
# Makes the .deb from the built trees build/ and build-paraview/ (CPack, see
# Documentation/Installing.md), checks its contents, installs it with apt-get, tries
# what it installed from a folder outside every tree (the Python package with Debian's
# python3, m3c, the plugin in pvbatch) and removes it again, also when a check fails.
# Run as root (or through sudo) after Scripts/run-tests.sh has built both trees.
#
# Usage: test-package.sh   (MULTIMATERIAL_BUILD_DIR: the VTK tree, build/ by default)
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${MULTIMATERIAL_BUILD_DIR:-$source_dir/build}"
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
package=multimaterial
libdir=/usr/lib/x86_64-linux-gnu
plugin="$libdir/paraview-5.11/plugins/MultiMaterial/MultiMaterial.so"
phantom="$source_dir/Data/four_junction.vti"
baseline="$source_dir/Data/Baseline/four_junction.vtp"

echo "== making the package"
rm -rf "$build_dir/package"
(cd "$build_dir" && cpack -G DEB -B "$build_dir/package" >/dev/null)
deb=$(ls "$build_dir"/package/${package}_*.deb)
dpkg-deb -I "$deb" control

# Where Debian's VTK, Python and ParaView look, and nothing outside /usr.
contents=$(dpkg-deb -c "$deb" | awk '{print substr($6, 2)}')
for file in "$libdir/libvtkFiltersMultiMaterial.so.1" \
  /usr/include/multimaterial/vtkMultiMaterialMarchingCubes.h \
  "$libdir/cmake/multimaterial/MultiMaterialConfig.cmake" \
  /usr/lib/python3/dist-packages/multimaterial/__init__.py /usr/bin/m3c \
  "$plugin" "$(dirname "$plugin")/libvtkFiltersMultiMaterial.so"; do
  grep -qxF "$file" <<<"$contents" || { echo "test-package.sh: $file is not in $deb" >&2; exit 1; }
done
outside=$(grep -v '^/usr/' <<<"$contents" | grep -vx '/\|/usr/\?' || true)
[ -z "$outside" ] || { echo "test-package.sh: files outside /usr:" >&2; echo "$outside" >&2; exit 1; }

removals=$(apt-get install -s "$deb" | grep '^Remv' || true)
if [ -n "$removals" ]; then
  echo "test-package.sh: installing $deb would remove packages; refusing:" >&2
  echo "$removals" >&2
  exit 1
fi
echo "== installing $(basename "$deb")"
work=$(mktemp -d)
clean_up() {
  echo "== removing the package"
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get remove -y -qq "$package" >/dev/null
  rm -rf "$work"
}
trap clean_up EXIT
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "$deb" >/dev/null

# A folder of its own and no build tree on any path: what runs is what was installed.
cd "$work"
unset LD_LIBRARY_PATH
checks="$source_dir/Testing/Install:$source_dir/Testing/Python" # test helpers only

echo "== m3c"
m3c --help >"$work/help.txt" # not piped into grep -q, whose early exit would be SIGPIPE
grep -q -- "--background" "$work/help.txt"
m3c "$phantom" -o "$work/m3c.vtp" >/dev/null

echo "== python3"
PYTHONPATH="$checks" /usr/bin/python3 "$source_dir/Testing/Install/installed_python.py" \
  "$phantom" "$baseline" "$work/m3c.vtp"

echo "== pvbatch"
# ParaView's own Python modules: python3-paraview, unpacked next to the plugin tree (it
# cannot be installed next to python3-vtk9; Scripts/paraview-prefix.sh).
paraview_build=$(sed -n 's/^MULTIMATERIAL_PARAVIEW_BUILD_DIR:PATH=//p' "$build_dir/CMakeCache.txt")
paraview_python="$paraview_build/prefix/usr/lib/python3/dist-packages"
PYTHONPATH="$paraview_python:$checks" pvbatch "$source_dir/Testing/Install/installed_plugin.py" \
  "$plugin" "$phantom" "$baseline"
