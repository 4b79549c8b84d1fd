#!/usr/bin/python3
"""Runs Documentation/examples/stream_large_image.py on the AAL atlas in 4 blocks and
checks its surface: every material closed, the BoundaryLabels rules, AAL's 116 regions,
NodeType classified for every point, and 90% of the smoothed surface's triangles removed
within 2 points (the smoothed surface counted by m3c, in one piece).

Usage: test_stream_example.py EXAMPLE ATLAS M3C WORK_DIR
"""
import json
import os
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from mesh_checks import assert_closed_materials

example, atlas, m3c, work = sys.argv[1:]
os.makedirs(work, exist_ok=True)
output = os.path.join(work, "aal-streamed.vtp")
if os.path.exists(output):
    os.remove(output)
subprocess.run([sys.executable, example, atlas, output, "4"], check=True)

reader = vtkXMLPolyDataReader()
reader.SetFileName(output)
reader.Update()
surface = reader.GetOutput()
materials = assert_closed_materials(surface, 117)  # AAL: 116 regions and the background
types = surface.GetPointData().GetArray("NodeType")
assert types is not None and types.GetNumberOfTuples() == surface.GetNumberOfPoints()

stats = os.path.join(work, "aal-smoothed.json")
subprocess.run([m3c, atlas, "-o", os.path.join(work, "aal-smoothed.vtp"), "--smooth-iterations",
                "20", "--stats", stats, "-q"], check=True)
with open(stats, encoding="utf-8") as stream:
    smoothed = json.load(stream)["triangles"]
reduction = 1 - surface.GetNumberOfCells() / smoothed
assert abs(reduction - 0.9) <= 0.02, reduction
print(f"{output}: {surface.GetNumberOfCells()} triangles, {100 * reduction:.2f}% removed, "
      f"{len(materials) - 1} closed regions")
