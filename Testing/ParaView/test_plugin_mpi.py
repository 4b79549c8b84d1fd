"""mpirun -np N pvbatch: every rank meshes its piece of the atlas; the gathered pieces,
with their seam points merged, must be the serial surface.

Usage: mpirun -np N pvbatch test_plugin_mpi.py PLUGIN WORK_DIR

WORK_DIR holds the serial test's atlas image (atlas.vti, read in pieces by ParaView's
XML reader) and its surface (serial.vtp).
"""

import os
import sys

import numpy as np
from paraview import servermanager, simple
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from mesh_checks import boundary_labels, canonical_triangles, open_edges_by_material
plugin, work_dir = sys.argv[1:]
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
assert ranks > 1, "run under mpirun with several ranks"
simple.LoadPlugin(plugin, remote=False)
image = simple.XMLImageDataReader(FileName=[os.path.join(work_dir, "atlas.vti")])
image.UpdatePipeline()  # the label array list needs the data
m3c = simple.MultiMaterialMarchingCubes(Input=image)
m3c.UpdatePipeline()

serial_reader = vtkXMLPolyDataReader()
serial_reader.SetFileName(os.path.join(work_dir, "serial.vtp"))
serial_reader.Update()
serial = serial_reader.GetOutput()
assert serial.GetNumberOfCells() > 0

pieces = vtkAppendPolyData()
for rank in range(ranks):
    pieces.AddInputData(servermanager.Fetch(m3c, rank))
pieces.Update()
piece_cells = [pieces.GetInput(rank).GetNumberOfCells() for rank in range(ranks)]
assert all(0 < cells < serial.GetNumberOfCells() for cells in piece_cells), piece_cells
assert sum(piece_cells) == serial.GetNumberOfCells(), (piece_cells, serial.GetNumberOfCells())

merge = vtkCleanPolyData()  # the pieces share the points of their seams
merge.SetInputConnection(pieces.GetOutputPort())
merge.PointMergingOn()
merge.SetTolerance(0.0)
merge.Update()
merged = merge.GetOutput()

assert merged.GetNumberOfPoints() == serial.GetNumberOfPoints()
assert set(np.unique(boundary_labels(merged))) == set(np.unique(boundary_labels(serial)))
open_edges = open_edges_by_material(merged)
assert not any(open_edges.values()), open_edges
merged_points, merged_triangles = canonical_triangles(merged)
serial_points, serial_triangles = canonical_triangles(serial)
np.testing.assert_array_equal(merged_points, serial_points)
np.testing.assert_array_equal(merged_triangles, serial_triangles)
print(f"{ranks} ranks, pieces of {piece_cells} triangles: merged = serial "
      f"({len(serial_triangles)} triangles, {len(open_edges) - 1} closed regions)")
