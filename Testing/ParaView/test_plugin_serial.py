"""pvbatch: the plugin's filters in a pipeline on a NIfTI atlas read by ParaView.

Usage: pvbatch test_plugin_serial.py PLUGIN PARAVIEW_PLUGINS_DIR ATLAS COUNTS WORK_DIR

Checks the proxy's defaults, the stored counts of the C++ suite (the same triangles as
Debian's VTK 9.1 build), closedness and the BoundaryLabels rules, per-material extraction
with a Threshold on BoundaryLabels and with Multi-Material Extract Material, the automatic
colouring by BoundaryLabels and a screenshot with many colours; the atlas's label table
(LabelTable, the .txt beside the atlas) through smoothing and decimation, and its names
and colours in the legend after multimaterial.label_names.apply_label_names. Writes the
image and the surfaces (with the label table) to WORK_DIR (atlas.vti, serial*.vtp) for
the MPI test.
"""

import os
import sys

import numpy as np
from paraview import servermanager, simple
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
from vtkmodules.vtkIOImage import vtkPNGReader

from label_tables import mricron_table
from mesh_checks import boundary_labels, label_convention_violations, open_edges_by_material
from multimaterial.label_names import apply_label_names, label_entries
from pv_atlas import load_plugins, open_atlas, stored_counts

plugin, paraview_plugins_dir, atlas, counts_file, work_dir = sys.argv[1:]
load_plugins(plugin, paraview_plugins_dir)
reader = open_atlas(atlas, work_dir)

m3c = simple.MultiMaterialMarchingCubes(Input=reader)
assert list(m3c.LabelArray) == ["POINTS", "NIfTIImage"], m3c.LabelArray
assert m3c.BackgroundLabel == 0 and m3c.CloseBoundary == 1
assert len(m3c.SelectedLabels) == 0 and len(m3c.PriorityLabels) == 0
assert m3c.OutputPointsPrecision == "Default"
assert m3c.LabelTable == ""
table_file = atlas[:-len(".gz")] + ".txt" if atlas.endswith(".gz") else atlas + ".txt"
m3c.LabelTable = table_file
m3c.UpdatePipeline()
surface = servermanager.Fetch(m3c)

triangles, points = stored_counts(counts_file, atlas)
assert surface.GetNumberOfPolys() == surface.GetNumberOfCells() == triangles, (
    surface.GetNumberOfCells(), triangles)
assert surface.GetNumberOfPoints() == points, (surface.GetNumberOfPoints(), points)
pairs = boundary_labels(surface)
assert label_convention_violations(pairs, 0) == 0
open_edges = open_edges_by_material(surface)
assert len(open_edges) == 117 and not any(open_edges.values()), open_edges
m3c.UpdatePropertyInformation()
assert m3c.GetProperty("NumberOfMaterials").GetElement(0) == 117

# Per-material extraction, the recipes of Plugin/README.md. ParaView 5.11's Threshold
# reads component 0 of BoundaryLabels: the part of a material's surface where it is
# component 0. The whole closed surface takes a Calculator marking the cells where either
# component is the material (the product of the differences is 0) and a Threshold on it.
material = 37
part = simple.Threshold(Input=m3c, Scalars=["CELLS", "BoundaryLabels"],
                        LowerThreshold=material, UpperThreshold=material)
part.UpdatePipeline()
assert part.GetDataInformation().GetNumberOfCells() == np.count_nonzero(pairs[:, 0] == material)
marked = simple.Calculator(Input=m3c, AttributeType="Cell Data", ResultArrayName="Other",
                           Function=f"abs(BoundaryLabels_X - {material}) * abs(BoundaryLabels_Y - {material})")
whole = simple.Threshold(Input=marked, Scalars=["CELLS", "Other"], LowerThreshold=0,
                         UpperThreshold=0)
extracted = servermanager.Fetch(simple.ExtractSurface(Input=whole))
expected = int(np.count_nonzero((pairs == material).any(axis=1)))
assert extracted.GetNumberOfCells() == expected > 0, (extracted.GetNumberOfCells(), expected)
assert open_edges_by_material(extracted)[material] == 0

# Multi-Material Extract Material: one block per material, named after the surface's
# label table (LabelNames and LabelValues, when the extractor was given one) or label_N,
# material 37's holding the cells of the recipe above, every one closed and outward: each
# directed edge of its triangles matched by the reverse one, and the enclosed volume
# positive.
split = simple.MultiMaterialExtractMaterial(Input=m3c)
assert len(split.SelectedLabels) == 0
blocks = servermanager.Fetch(split)
assert blocks.GetNumberOfBlocks() == 116, blocks.GetNumberOfBlocks()
table_names, table_values = (surface.GetFieldData().GetAbstractArray(name)
                             for name in ("LabelNames", "LabelValues"))
names_by_label = ({int(table_values.GetValue(i)): table_names.GetValue(i)
                   for i in range(table_values.GetNumberOfTuples())} if table_names else {})
for index in range(blocks.GetNumberOfBlocks()):
    block = blocks.GetBlock(index)
    label = index + 1  # AAL's labels are 1 to 116
    expected_name = names_by_label.get(label) or f"label_{label}"
    assert blocks.GetMetaData(index).Get(vtkCompositeDataSet.NAME()) == expected_name
    triangles_of = numpy_support.vtk_to_numpy(block.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    directed = {tuple(edge) for edge in np.concatenate(
        [triangles_of[:, [0, 1]], triangles_of[:, [1, 2]], triangles_of[:, [2, 0]]]).tolist()}
    assert all((b, a) in directed for a, b in directed) and len(directed) == 3 * len(triangles_of)
    corners = numpy_support.vtk_to_numpy(block.GetPoints().GetData()).astype(float)[triangles_of]
    volume = np.einsum("ij,ij->i", corners[:, 0], np.cross(corners[:, 1], corners[:, 2])).sum() / 6
    assert volume > 0, (label, volume)
    if label == material:
        assert block.GetNumberOfCells() == expected, (block.GetNumberOfCells(), expected)
split.SelectedLabels = [material]
assert servermanager.Fetch(split).GetNumberOfBlocks() == 1

# The repeatable label properties reach the filter (SetNumberOfSelectedLabels + indexed
# SetSelectedLabel): two labels, the others treated as background.
m3c.SelectedLabels = [material, 38]
m3c.PriorityLabels = [38]
selected = servermanager.Fetch(m3c)
assert set(np.unique(boundary_labels(selected)).tolist()) == {0, material, 38}
assert not any(open_edges_by_material(selected).values())
m3c.SelectedLabels = []
m3c.PriorityLabels = []
m3c.UpdatePipeline()

# The MPI test meshes the same image in pieces and compares with this surface. It reads
# the image as .vti: ParaView 5.11's NIfTI reader corrupts the heap in parallel runs.
for source, name in ((m3c, "serial.vtp"), (reader, "atlas.vti")):
    simple.SaveData(os.path.join(work_dir, name), proxy=source)

# Multi-Material Smooth in the pipeline: defaults, the same cells and labels, every
# material still closed, points moved but never beyond half a voxel.
smooth = simple.MultiMaterialSmooth(Input=m3c)
assert smooth.SmoothingMethod == "Windowed Sinc" and smooth.NumberOfIterations == 40
assert smooth.ConstrainMotion == 1 and smooth.ConstraintDistance == 0
smoothed = servermanager.Fetch(smooth)
simple.SaveData(os.path.join(work_dir, "serial-smoothed.vtp"), proxy=smooth)  # for the MPI test
assert smoothed.GetNumberOfCells() == surface.GetNumberOfCells()
assert np.array_equal(boundary_labels(smoothed), pairs)
assert not any(open_edges_by_material(smoothed).values())
moved = np.linalg.norm(numpy_support.vtk_to_numpy(smoothed.GetPoints().GetData()).astype(float)
                       - numpy_support.vtk_to_numpy(surface.GetPoints().GetData()), axis=1)
assert moved.max() <= 0.5 and np.count_nonzero(moved > 1e-6) > len(moved) // 2, moved.max()

# Multi-Material Decimate after it: defaults, the reduction reached, the same materials,
# every material still closed, the labels' conventions.
decimate = simple.MultiMaterialDecimate(Input=smooth)
assert decimate.DecimationMethod == "Edge Collapse" and abs(decimate.TargetReduction - 0.9) < 1e-12
assert decimate.PreventIntersections == 1
decimated = servermanager.Fetch(decimate)
simple.SaveData(os.path.join(work_dir, "serial-decimated.vtp"), proxy=decimate)
decimate.UpdatePropertyInformation()
reached = decimate.GetProperty("AchievedReduction").GetElement(0)
# The last step may take a few triangles more than the target leaves (a junction edge's).
assert 0.85 <= reached and reached * surface.GetNumberOfCells() <= 0.9 * surface.GetNumberOfCells() + 8, reached
assert abs(decimated.GetNumberOfCells() - (1 - reached) * surface.GetNumberOfCells()) <= 1
decimated_pairs = boundary_labels(decimated)
assert label_convention_violations(decimated_pairs, 0) == 0
assert set(np.unique(decimated_pairs).tolist()) == set(np.unique(pairs).tolist())
assert not any(open_edges_by_material(decimated).values())

# The label table on every stage's field data: AAL's 116 labels with their names and the
# colours of aal.nii.lut.
table = mricron_table(table_file)
assert len(table) == 116 and table[1][0] == "Precentral_L", (len(table), table.get(1))
for stage in (surface, smoothed, decimated):
    entries = label_entries(stage)
    assert [entry.value for entry in entries] == sorted(table), [e.value for e in entries]
    assert all((entry.name, entry.colour) == table[entry.value] for entry in entries)

# The legend after apply_label_names: BoundaryLabels component 0 (the material of every
# outer triangle) as categories, each label annotated with its name and coloured as in the
# table. Read from the objects that draw: the display's lookup table and the scalar bar's.
legend_view = simple.CreateRenderView(ViewSize=[640, 480])
decimated_display = simple.Show(decimate, legend_view)
colour_map = apply_label_names(decimated_display)
decimated_display.SetScalarBarVisibility(legend_view, True)
assert list(decimated_display.ColorArrayName) == ["CELLS", "BoundaryLabels"]
assert colour_map.VectorMode == "Component" and colour_map.VectorComponent == 0
legend = simple.GetScalarBar(colour_map, legend_view)
legend_table = legend.GetClientSideObject().GetRepresentation().GetScalarBarActor().GetLookupTable()
assert legend_table is decimated_display.LookupTable.GetClientSideObject()
assert legend_table.GetIndexedLookup() and legend_table.GetVectorComponent() == 0
annotated = {legend_table.GetAnnotatedValue(i).ToInt(): legend_table.GetAnnotation(i)
             for i in range(legend_table.GetNumberOfAnnotatedValues())}
assert annotated == {label: name for label, (name, _) in table.items()}, annotated
for label, (_, colour) in table.items():
    drawn = [0.0] * 3
    legend_table.GetColor(float(label), drawn)
    assert np.allclose(drawn, np.array(colour[:3]) / 255), (label, drawn, colour)
simple.ResetCamera(legend_view)
simple.SaveScreenshot(os.path.join(work_dir, "plugin-aal-legend.png"), legend_view,
                      ImageResolution=[640, 480])
unnamed = simple.MultiMaterialMarchingCubes(Input=reader, SelectedLabels=[material])
try:
    apply_label_names(simple.Show(unnamed, legend_view))
    raise AssertionError("a surface without a label table was given names")
except ValueError as error:
    assert "Label Table" in str(error), error

view = simple.CreateRenderView(ViewSize=[640, 480], OrientationAxesVisibility=0)
display = simple.Show(m3c, view)
assert list(display.ColorArrayName) == ["CELLS", "BoundaryLabels"], display.ColorArrayName
simple.ResetCamera(view)
screenshot = os.path.join(work_dir, "plugin-aal.png")
simple.SaveScreenshot(screenshot, view, ImageResolution=[640, 480])

png = vtkPNGReader()
png.SetFileName(screenshot)
png.Update()
image = png.GetOutput()
assert image.GetDimensions()[:2] == (640, 480), image.GetDimensions()
rgb = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
covered = np.count_nonzero(np.any(rgb != rgb[0], axis=1)) / len(rgb)  # corner: background
colours = len(np.unique(rgb, axis=0))
assert covered > 0.1 and colours > 100, (covered, colours)
print(f"{triangles} triangles, {len(open_edges) - 1} closed regions; screenshot {screenshot}: "
      f"{colours} colours, {covered:.0%} covered")
