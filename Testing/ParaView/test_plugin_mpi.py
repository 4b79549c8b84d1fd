"""mpirun -np N pvbatch: every rank meshes and smooths its piece of the atlas; the
gathered pieces, with their seam points merged, must be the serial surface and the
serial smoothing; decimation gives the serial result on the first rank. Every piece
carries the label table (LabelTable) of the serial surface, and apply_label_names names
the materials from it.

Usage: mpirun -np N pvbatch test_plugin_mpi.py PLUGIN LABEL_TABLE WORK_DIR

WORK_DIR holds the serial test's atlas image (atlas.vti, read in pieces by ParaView's
XML reader) and its surfaces (serial.vtp, serial-smoothed.vtp, serial-decimated.vtp).
"""

import os
import sys

import numpy as np
from paraview import servermanager, simple
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from mesh_checks import boundary_labels, canonical_triangles, open_edges_by_material
from multimaterial.label_names import apply_label_names, label_entries

plugin, table_file, work_dir = sys.argv[1:]
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
assert ranks > 1, "run under mpirun with several ranks"
simple.LoadPlugin(plugin, remote=False)
image = simple.XMLImageDataReader(FileName=[os.path.join(work_dir, "atlas.vti")])
image.UpdatePipeline()  # the label array list needs the data


def serial_surface(name):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(work_dir, name))
    reader.Update()
    assert reader.GetOutput().GetNumberOfCells() > 0, name
    return reader.GetOutput()


def gathered(proxy):
    """The ranks' pieces of proxy's output, appended with their seam points merged, and
    the number of cells of each piece."""
    proxy.UpdatePipeline()
    pieces = vtkAppendPolyData()
    for rank in range(ranks):
        piece = servermanager.Fetch(proxy, rank)
        assert label_entries(piece) == serial_table, (rank, proxy.GetXMLName())
        pieces.AddInputData(piece)
    pieces.Update()
    merge = vtkCleanPolyData()  # the pieces share the points of their seams
    merge.SetInputConnection(pieces.GetOutputPort())
    merge.PointMergingOn()
    merge.SetTolerance(0.0)
    merge.Update()
    return merge.GetOutput(), [pieces.GetInput(rank).GetNumberOfCells() for rank in range(ranks)]


def assert_same_surface(merged, serial, what):
    assert merged.GetNumberOfPoints() == serial.GetNumberOfPoints(), (
        what, merged.GetNumberOfPoints(), serial.GetNumberOfPoints())
    assert set(np.unique(boundary_labels(merged))) == set(np.unique(boundary_labels(serial)))
    open_edges = open_edges_by_material(merged)
    assert not any(open_edges.values()), (what, open_edges)
    merged_points, merged_triangles = canonical_triangles(merged)
    serial_points, serial_triangles = canonical_triangles(serial)
    np.testing.assert_array_equal(merged_points, serial_points, err_msg=what)
    np.testing.assert_array_equal(merged_triangles, serial_triangles, err_msg=what)
    return len(open_edges) - 1


m3c = simple.MultiMaterialMarchingCubes(Input=image, LabelTable=table_file)
serial = serial_surface("serial.vtp")
serial_table = label_entries(serial)  # the serial test's, through the .vtp file
assert len(serial_table) == 116, len(serial_table)
merged, piece_cells = gathered(m3c)
assert all(0 < cells < serial.GetNumberOfCells() for cells in piece_cells), piece_cells
assert sum(piece_cells) == serial.GetNumberOfCells(), (piece_cells, serial.GetNumberOfCells())
regions = assert_same_surface(merged, serial, "extraction")
print(f"{ranks} ranks, pieces of {piece_cells} triangles: merged = serial "
      f"({serial.GetNumberOfCells()} triangles, {regions} closed regions)")

# Smoothing in pieces, each rank with ghost layers as deep as the run: the same points,
# bit for bit, as the serial smoothing (Documentation/Pieces.md).
smooth = simple.MultiMaterialSmooth(Input=m3c)
merged, piece_cells = gathered(smooth)
assert all(0 < cells < serial.GetNumberOfCells() for cells in piece_cells), piece_cells
assert sum(piece_cells) == serial.GetNumberOfCells(), piece_cells
assert_same_surface(merged, serial_surface("serial-smoothed.vtp"), "smoothing")
print(f"smoothed pieces of {piece_cells} triangles: merged = serial smoothing")

# Decimation: the whole surface on the first rank, the others empty.
decimate = simple.MultiMaterialDecimate(Input=smooth)
merged, piece_cells = gathered(decimate)
serial_decimated = serial_surface("serial-decimated.vtp")
assert piece_cells[0] == serial_decimated.GetNumberOfCells() and not any(piece_cells[1:]), piece_cells
assert_same_surface(merged, serial_decimated, "decimation")
print(f"decimated pieces of {piece_cells} triangles: the serial decimation")

colour_map = apply_label_names(simple.Show(decimate, simple.CreateRenderView()))
assert list(colour_map.Annotations) == [text for entry in serial_table
                                        for text in (str(entry.value), entry.name)]
