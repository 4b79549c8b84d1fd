#!/usr/bin/python3
"""Runs Documentation/examples/mesh_atlas.py on the AAL atlas and checks its surface
against the stored atlas counts (Data/Baseline/atlas-counts.txt, the C++ suite's figures)
and the contract: every material closed, BoundaryLabels and NodeType kept in the file.

Usage: test_mesh_atlas_example.py EXAMPLE ATLAS COUNTS OUTPUT.vtp
"""
import os
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from mesh_checks import assert_closed_materials

example, atlas, counts_file, output = sys.argv[1:]
if os.path.exists(output):
    os.remove(output)
subprocess.run([sys.executable, example, atlas, output], check=True)

reader = vtkXMLPolyDataReader()
reader.SetFileName(output)
reader.Update()
surface = reader.GetOutput()
with open(counts_file) as counts:
    expected = {name: (int(t), int(p)) for name, t, p in (line.split() for line in counts)}
triangles, points = expected[os.path.basename(atlas)]
assert surface.GetNumberOfCells() == triangles, (surface.GetNumberOfCells(), triangles)
assert surface.GetNumberOfPoints() == points, (surface.GetNumberOfPoints(), points)
assert surface.GetPointData().GetArray("NodeType") is not None
materials = assert_closed_materials(surface, 117)  # AAL: 116 regions and the background
print(f"{output}: {triangles} triangles, {points} points, {len(materials) - 1} closed regions")
