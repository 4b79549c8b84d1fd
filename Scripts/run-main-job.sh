#!/usr/bin/env bash
# The main job on a fresh Debian bookworm machine: install, build, and mesh the AAL brain
# atlas (116 labels, from Debian's mricron-data) into one shared multi-material surface,
# smoothed with the junction-aware windowed-sinc filter and decimated by 90%.
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$source_dir/Scripts/setup.sh" m3c

output_dir="$source_dir/build/aal"
mkdir -p "$output_dir"
"$source_dir/build/bin/m3c" /usr/share/mricron/templates/aal.nii.gz \
  -o "$output_dir/aal-surface.vtp" --stats "$output_dir/aal-stats.json" \
  --smooth-iterations 40 --decimate 0.9
echo
echo "Surface: $output_dir/aal-surface.vtp (open it in ParaView; colour by BoundaryLabels)"
echo "Figures per material: $output_dir/aal-stats.json"
