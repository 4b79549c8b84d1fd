"""mpirun -np N pvbatch: every rank meshes and smooths its piece of the atlas; the
gathered pieces, with their seam points merged, must be the serial surface and the
serial smoothing; decimation in pieces gives the whole surface on the first rank, closed
and as far decimated as the serial run (within 2 points); Extract Material gathers the
pieces and gives every material on the first rank. Every piece
carries the label table (LabelTable) of the serial surface, and apply_label_names names
the materials from it.

Usage: mpirun -np N pvbatch test_plugin_mpi.py PLUGIN LABEL_TABLE WORK_DIR

WORK_DIR holds the serial test's atlas image (atlas.vti, read in pieces by ParaView's
XML reader) and its surfaces (serial.vtp, serial-smoothed.vtp, serial-decimated.vtp);
the random volume is written there too.
"""

import os
import sys

import numpy as np
from paraview import servermanager, simple
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter, vtkXMLPolyDataReader

from mesh_checks import boundary_labels, canonical_triangles, open_edges_by_material
import multimaterial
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


def assert_decimated_alike(merged, smoothed, serial, what):
    """Closed, the same materials and pairs, and as far decimated as the serial run within
    2 points (Documentation/Pieces.md: the pieces' decimation differs from the serial one
    in which steps it takes, not in what it keeps)."""
    open_edges = open_edges_by_material(merged)
    assert not any(open_edges.values()), (what, open_edges)
    pairs = {tuple(pair) for pair in boundary_labels(merged).tolist()}
    assert pairs == {tuple(pair) for pair in boundary_labels(serial).tolist()}, what
    triangles = smoothed.GetNumberOfCells()
    reduction = 1 - merged.GetNumberOfCells() / triangles
    serial_reduction = 1 - serial.GetNumberOfCells() / triangles
    assert abs(reduction - serial_reduction) <= 0.02, (what, reduction, serial_reduction)
    types = merged.GetPointData().GetArray("NodeType")
    assert types is not None and types.GetNumberOfTuples() == merged.GetNumberOfPoints(), what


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

# Decimation: every rank decimates its piece with its seams locked, then the first rank
# joins the pieces and releases the seams; it holds the whole surface, the others none.
decimate = simple.MultiMaterialDecimate(Input=smooth)
merged, piece_cells = gathered(decimate)
assert piece_cells[0] > 0 and not any(piece_cells[1:]), piece_cells
assert_decimated_alike(merged, serial_surface("serial-smoothed.vtp"),
                       serial_surface("serial-decimated.vtp"), "decimation")
print(f"decimated pieces of {piece_cells} triangles: one closed surface, "
      f"{merged.GetNumberOfCells()} triangles against "
      f"{serial_surface('serial-decimated.vtp').GetNumberOfCells()} in one piece")

# Extract Material gathers the ranks' pieces on the first rank: every material there, as
# one closed block each, nothing elsewhere, and no rank left waiting for another.
for source in (smooth, decimate):
    split = simple.MultiMaterialExtractMaterial(Input=source)
    split.UpdatePipeline()
    blocks = [servermanager.Fetch(split, rank).GetNumberOfBlocks() for rank in range(ranks)]
    assert blocks[0] == 116 and not any(blocks[1:]), (source.GetXMLName(), blocks)
print("Extract Material on the smoothed and on the decimated ranks: 116 blocks on the first")

colour_map = apply_label_names(simple.Show(decimate, simple.CreateRenderView()))
assert list(colour_map.Annotations) == [text for entry in serial_table
                                        for text in (str(entry.value), entry.name)]


# A random many-material volume: the three filters in one piece in this process (the
# package's classes) and as proxies on the ranks.
def write_random_volume(path, shape=(44, 34, 40), labels=30, seed=7):
    generator = np.random.default_rng(seed)
    seeds = generator.uniform(0, 1, size=(labels, 3)) * np.array(shape)
    grid = np.stack(np.indices(shape), axis=-1).astype(float)
    nearest = np.argmin(np.linalg.norm(grid[..., None, :] - seeds, axis=-1), axis=-1)
    values = (nearest + 1).astype(np.int16)
    values[generator.uniform(size=shape) < 0.03] = 0
    volume = vtkImageData()
    volume.SetDimensions(*shape[::-1])
    volume.SetSpacing(0.7, 1.2, 0.9)
    volume.SetOrigin(3.0, -2.5, 11.0)
    scalars = numpy_support.numpy_to_vtk(values.ravel(), deep=True)
    scalars.SetName("labels")
    volume.GetPointData().SetScalars(scalars)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(volume)
    writer.Write()


random_file = os.path.join(work_dir, f"random-{ranks}.vti")  # one per rank count
write_random_volume(random_file)
local = vtkXMLImageDataReader()
local.SetFileName(random_file)
steps = [multimaterial.vtkMultiMaterialMarchingCubes(), multimaterial.vtkMultiMaterialSmooth(),
         multimaterial.vtkMultiMaterialDecimate()]
steps[0].SetInputConnection(local.GetOutputPort())
for before, step in zip(steps, steps[1:]):
    step.SetInputConnection(before.GetOutputPort())
steps[-1].Update()
serial_random = [step.GetOutput() for step in steps]

image = simple.XMLImageDataReader(FileName=[random_file])
image.UpdatePipeline()
m3c = simple.MultiMaterialMarchingCubes(Input=image)
smooth = simple.MultiMaterialSmooth(Input=m3c)
decimate = simple.MultiMaterialDecimate(Input=smooth)
serial_table = []  # no label table
assert_same_surface(gathered(m3c)[0], serial_random[0], "random volume, extraction")
assert_same_surface(gathered(smooth)[0], serial_random[1], "random volume, smoothing")
merged, piece_cells = gathered(decimate)
assert_decimated_alike(merged, serial_random[1], serial_random[2], "random volume, decimation")
print(f"random volume ({serial_random[0].GetNumberOfCells()} triangles): extraction and "
      f"smoothing = serial, decimated to {merged.GetNumberOfCells()} triangles against "
      f"{serial_random[2].GetNumberOfCells()} in one piece")
