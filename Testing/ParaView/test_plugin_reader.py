"""pvbatch: the plugin's Multi-Material Image Reader, VTK's readers behind its header checks.

Usage: pvbatch test_plugin_reader.py PLUGIN ATLAS COUNTS WORK_DIR

Reads the compressed atlas itself (ParaView's own NIfTI reader takes uncompressed files
only), meshes it with the stored counts of the C++ suite and every material closed, and
refuses a NIfTI file with an unknown datatype - which VTK's NIfTI reader runs off its
type table on - with one error and an empty output, the process going on. The extractor
made on a reader that has not run yet (its label-array list empty, the name ParaView
sets empty) meshes the active scalars, as an updated one does.
"""

import gzip
import os
import struct
import sys

from paraview import servermanager, simple

from mesh_checks import open_edges_by_material
from pv_atlas import stored_counts

plugin, atlas, counts_file, work_dir = sys.argv[1:]
simple.LoadPlugin(plugin, remote=False)

reader = simple.MultiMaterialImageReader(FileName=atlas)
reader.UpdatePipeline()
image = servermanager.Fetch(reader)
assert image.GetDimensions() == (181, 217, 181), image.GetDimensions()
surface = servermanager.Fetch(simple.MultiMaterialMarchingCubes(Input=reader))
triangles, points = stored_counts(counts_file, atlas)
assert surface.GetNumberOfCells() == triangles and surface.GetNumberOfPoints() == points, (
    surface.GetNumberOfCells(), surface.GetNumberOfPoints())
assert not any(open_edges_by_material(surface).values())

fresh = simple.MultiMaterialImageReader(FileName=atlas)
early = servermanager.Fetch(simple.MultiMaterialMarchingCubes(Input=fresh))
assert early.GetNumberOfCells() == triangles and early.GetNumberOfPoints() == points, (
    early.GetNumberOfCells(), early.GetNumberOfPoints())

# The atlas' header with the datatype patched to one the reader does not know.
with gzip.open(atlas, "rb") as stream:
    header = bytearray(stream.read(352))
struct.pack_into("<h", header, 70, 10280)
malformed = os.path.join(work_dir, "unknown-datatype.nii")
with open(malformed, "wb") as stream:
    stream.write(header + bytes(181 * 217 * 181))
bad = simple.MultiMaterialImageReader(FileName=malformed)
bad.UpdatePipeline()
assert servermanager.Fetch(bad).GetNumberOfPoints() == 0
print(f"{triangles} triangles from {os.path.basename(atlas)}; {os.path.basename(malformed)} refused")
