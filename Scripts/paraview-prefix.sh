#!/usr/bin/env bash
# Makes a ParaView 5.11 development prefix next to Debian's VTK 9.1, which it must not
# replace: python3-paraview conflicts with python3-vtk9 (both own vtkmodules) and
# paraview-dev depends on it, so neither can be installed. Both are downloaded and
# unpacked into PREFIX instead; the installed `paraview` package (apt-get install
# --no-install-recommends paraview removes nothing) provides the libraries and tools.
#
# ParaView's CMake files find their libraries and wrapping tools relative to their own
# location, so PREFIX/usr gets a symbolic link to every library and program of the
# installed package: find_package(ParaView) with ParaView_DIR inside PREFIX then sees a
# complete installation without any file being edited.
#
# Usage: paraview-prefix.sh PREFIX   (prints nothing when PREFIX is already complete)
set -euo pipefail

prefix=$(realpath -m "$1")
version=$(dpkg-query -W -f='${Version}' paraview)
stamp="$prefix/.complete-$version"
[ -e "$stamp" ] && exit 0

echo "== unpacking python3-paraview and paraview-dev $version into $prefix"
rm -rf "$prefix"
mkdir -p "$prefix/debs"
(cd "$prefix/debs" && apt-get download -q "python3-paraview=$version" "paraview-dev=$version" 2>&1 |
  grep -v "^W: Download is performed unsandboxed" || true)
for deb in "$prefix"/debs/*.deb; do dpkg-deb -x "$deb" "$prefix"; done

dpkg -L paraview | grep -E '^/usr/(bin|lib/x86_64-linux-gnu)/[^/]+$' | while read -r file; do
  [ -f "$file" ] || [ -L "$file" ] || continue
  link="$prefix$file"
  [ -e "$link" ] || { mkdir -p "$(dirname "$link")" && ln -s "$file" "$link"; }
done
# The plugins folder too: ParaView's own plugins (the NIfTI reader among them) are found
# next to the libraries.
[ -e "$prefix/usr/lib/x86_64-linux-gnu/paraview-5.11" ] ||
  ln -s /usr/lib/x86_64-linux-gnu/paraview-5.11 "$prefix/usr/lib/x86_64-linux-gnu/paraview-5.11"
touch "$stamp"
