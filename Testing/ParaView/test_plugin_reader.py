"""pvbatch: the plugin's Multi-Material Image Reader, VTK's readers behind its header checks.

Usage: pvbatch test_plugin_reader.py PLUGIN ATLAS COUNTS WORK_DIR

Reads the compressed atlas itself (ParaView's own NIfTI reader takes uncompressed files
only), meshes it with the stored counts of the C++ suite and every material closed, and
refuses a NIfTI file with an unknown datatype - which VTK's NIfTI reader runs off its
type table on - with one error and an empty output, the process going on. The extractor
made on a reader that has not run yet (its label-array list empty, the name ParaView
sets empty) meshes the active scalars, as an updated one does. A two-layer 3D Slicer
segmentation is refused as a whole, and its second layer (property Layer) meshes with the
segment's name on the surface.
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

# Two layers of 12 x 10 x 10 voxels as Slicer writes them: a box (1) in layer 0, an
# overlapping one (1) in layer 1; the list axis first.
voxels = bytearray()
for z in range(10):
    for y in range(10):
        for x in range(12):
            voxels += bytes([int(2 <= x < 6 and 2 <= y < 6 and 2 <= z < 6),
                             int(4 <= x < 9 and 3 <= y < 8 and 3 <= z < 8)])
segments = "".join(f"Segment{i}_ID:=s{i}\nSegment{i}_Name:={name}\nSegment{i}_LabelValue:=1\n"
                   f"Segment{i}_Layer:={i}\nSegment{i}_Color:=0 0.5 1\n"
                   for i, name in enumerate(("Box", "Overlap")))
layers = os.path.join(work_dir, "layers.seg.nrrd")
with open(layers, "wb") as stream:
    stream.write(("NRRD0004\ntype: unsigned char\ndimension: 4\n"
                  "space: left-posterior-superior\nsizes: 2 12 10 10\n"
                  "space directions: none (1,0,0) (0,1,0) (0,0,1)\n"
                  "kinds: list domain domain domain\nencoding: gzip\nspace origin: (0,0,0)\n"
                  + segments + "\n").encode() + gzip.compress(bytes(voxels)))
whole = simple.MultiMaterialImageReader(FileName=layers)
whole.UpdatePipeline()
assert servermanager.Fetch(whole).GetNumberOfPoints() == 0
second = simple.MultiMaterialImageReader(FileName=layers, Layer=1)
named = servermanager.Fetch(simple.MultiMaterialMarchingCubes(Input=second))
assert named.GetNumberOfCells() > 0 and not any(open_edges_by_material(named).values())
names = named.GetFieldData().GetAbstractArray("LabelNames")
assert names is not None and names.GetNumberOfValues() == 1, names
assert names.GetValue(0) == "Overlap", names.GetValue(0)
print(f"{triangles} triangles from {os.path.basename(atlas)}; {os.path.basename(malformed)} "
      f"and the layers of {os.path.basename(layers)} together refused; its layer 1 named")
