#!/usr/bin/python3
"""The Python package `multimaterial`, with Debian's VTK 9.1 (/usr/bin/python3) or inside
pvbatch with ParaView's VTK (the plugin tree's build of the package).

Usage: test_python_package.py [/path/to/m3c] [unittest options]

Builds label images with numpy, runs vtkMultiMaterialMarchingCubes (and the smoothing
filter after it) from Python and checks
the output contract: exact counts on an analytic phantom, closedness and orientation of
every material by oriented-edge matching, the BoundaryLabels conventions, and (given
m3c) the same surface as the command-line tool on the same input; a label table's names
and colours through smoothing and decimation, and as the lookup table of
multimaterial.label_names.
"""

import gzip
import os
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import VTK_COLOR_MODE_MAP_SCALARS
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData
from vtkmodules.vtkIOImage import vtkNIFTIImageWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataReader

from mesh_checks import (boundary_labels, label_convention_violations, open_edges_by_material,
                         points_of, triangles_of)
from multimaterial import (vtkMultiMaterialDecimate, vtkMultiMaterialImageReader,
                           vtkMultiMaterialMarchingCubes, vtkMultiMaterialSmooth,
                           vtkMultiMaterialVolumeMeshWriter)
from multimaterial.label_names import label_entries, label_lookup_table

# An m3c path as first argument (unittest's own options start with "-").
M3C = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else None


def to_image(labels, spacing=(1.0, 1.0, 1.0), name="labels"):
    """numpy labels with axes (z, y, x) to a vtkImageData (VTK's x runs fastest)."""
    image = vtkImageData()
    nz, ny, nx = labels.shape
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*spacing)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(labels).ravel(), deep=True)
    array.SetName(name)
    image.GetPointData().SetScalars(array)
    return image


def junction_phantom():
    """Background 5 around two overlapping balls (labels 2 and 7, a three-material
    junction curve), a slab of label 9 through both (four materials meet: corner
    nodes) and a box (label 1) touching the image border: every convention of
    BoundaryLabels is exercised, including the background (5) as component 1 next to
    smaller and larger labels."""
    z, y, x = np.indices((22, 24, 30))
    labels = np.full(z.shape, 5, dtype=np.int16)
    labels[(x - 10) ** 2 + (y - 12) ** 2 + (z - 11) ** 2 <= 36] = 2
    labels[(x - 18) ** 2 + (y - 12) ** 2 + (z - 11) ** 2 <= 36] = 7
    labels[(abs(z - 8) <= 1) & (labels != 5)] = 9
    labels[0:4, 0:5, 24:30] = 1
    return labels


def write_image(path, labels, writer_class=vtkXMLImageDataWriter):
    writer = writer_class()
    writer.SetFileName(path)
    writer.SetInputData(to_image(labels))
    writer.Write()
    assert os.path.getsize(path) > 0, path


def mesh(image, **settings):
    m3c = vtkMultiMaterialMarchingCubes()
    m3c.SetInputData(image)
    for name, value in settings.items():
        getattr(m3c, "Set" + name)(value)
    m3c.Update()
    return m3c, m3c.GetOutput()


class PythonPackageTest(unittest.TestCase):
    def test_smoothing_and_decimation_keep_the_surface_integral(self):
        labels = junction_phantom()
        m3c = vtkMultiMaterialMarchingCubes()
        m3c.SetInputData(to_image(labels, spacing=(0.8, 1.0, 1.2)))
        m3c.SetBackgroundLabel(5)
        smooth = vtkMultiMaterialSmooth()
        smooth.SetInputConnection(m3c.GetOutputPort())
        smooth.Update()
        raw, smoothed = m3c.GetOutput(), smooth.GetOutput()
        self.assertEqual(smooth.GetSmoothingMethod(), vtkMultiMaterialSmooth.WINDOWED_SINC)
        self.assertTrue(np.array_equal(triangles_of(smoothed), triangles_of(raw)))
        self.assertTrue(np.array_equal(boundary_labels(smoothed), boundary_labels(raw)))
        self.assertEqual(label_convention_violations(boundary_labels(smoothed), 5), 0)
        self.assertFalse(any(open_edges_by_material(smoothed).values()))
        moved = np.linalg.norm(points_of(smoothed) - points_of(raw), axis=1)
        self.assertLessEqual(moved.max(), 0.4)  # half the smallest spacing
        self.assertGreater(np.count_nonzero(moved > 1e-6), len(moved) // 2)
        node_types = numpy_support.vtk_to_numpy(smoothed.GetPointData().GetArray("NodeType"))
        self.assertTrue(np.all(moved[node_types == 2] == 0), "corner nodes stay")

        # Decimation after it: the same materials, all still closed, fewer triangles.
        decimate = vtkMultiMaterialDecimate()
        self.assertTrue(decimate.GetPreventIntersections())
        decimate.SetInputConnection(smooth.GetOutputPort())
        decimate.SetTargetReduction(0.5)
        decimate.Update()
        decimated = decimate.GetOutput()
        self.assertGreater(decimate.GetAchievedReduction(), 0.3)
        self.assertLess(decimated.GetNumberOfCells(), raw.GetNumberOfCells())
        self.assertEqual(set(np.unique(boundary_labels(decimated))),
                         set(np.unique(boundary_labels(raw))))
        self.assertEqual(label_convention_violations(boundary_labels(decimated), 5), 0)
        self.assertFalse(any(open_edges_by_material(decimated).values()))

    def test_single_voxel_gives_an_outward_octahedron(self):
        # One point of label 3 inside background 0: each of its 8 cubes cuts off that
        # corner with one triangle through the 3 mid-edge nodes, 6 nodes in all.
        labels = np.zeros((3, 3, 3), dtype=np.uint8)
        labels[1, 1, 1] = 3
        m3c, surface = mesh(to_image(labels, spacing=(2.0, 1.0, 0.5)))
        self.assertEqual(surface.GetNumberOfCells(), 8)
        self.assertEqual(surface.GetNumberOfPoints(), 6)
        self.assertEqual(m3c.GetNumberOfMaterials(), 2)
        self.assertTrue(np.all(boundary_labels(surface) == (3, 0)))
        points = points_of(surface)
        centre = np.array([2.0, 1.0, 0.5])
        half_steps = sorted(map(tuple, np.abs(points - centre).round(6)))
        self.assertEqual(half_steps, sorted([(1.0, 0, 0)] * 2 + [(0, 0.5, 0)] * 2 + [(0, 0, 0.25)] * 2))
        for a, b, c in triangles_of(surface):
            normal = np.cross(points[b] - points[a], points[c] - points[a])
            self.assertGreater(np.dot(normal, (points[a] + points[b] + points[c]) / 3 - centre), 0)

    def test_every_material_is_closed_and_labels_keep_the_conventions(self):
        labels = junction_phantom()
        m3c, surface = mesh(to_image(labels), BackgroundLabel=5)
        pairs = boundary_labels(surface)
        self.assertEqual(m3c.GetNumberOfMaterials(), 5)
        self.assertEqual(set(np.unique(pairs)), {1, 2, 5, 7, 9})
        self.assertEqual(label_convention_violations(pairs, 5), 0)
        self.assertTrue(np.any(pairs[:, 0] > pairs[:, 1]), "phantom has labels above the background")
        self.assertIn((2, 7), set(map(tuple, pairs.tolist())), "the balls share an interface")
        open_edges = open_edges_by_material(surface)
        self.assertEqual(set(open_edges), {1, 2, 5, 7, 9})
        self.assertEqual(open_edges, dict.fromkeys(open_edges, 0))
        self.assertEqual(surface.GetCellData().GetScalars().GetName(), "BoundaryLabels")
        node_types = numpy_support.vtk_to_numpy(surface.GetPointData().GetArray("NodeType"))
        self.assertEqual(node_types.dtype, np.uint8)
        self.assertEqual(set(np.unique(node_types)), {0, 1, 2})

    def test_open_boundary_leaves_border_materials_open(self):
        _, surface = mesh(to_image(junction_phantom()), BackgroundLabel=5, CloseBoundary=False)
        open_edges = open_edges_by_material(surface)
        self.assertGreater(open_edges[1], 0, "the box touches the border")
        self.assertEqual(open_edges[2], 0)

    @unittest.skipUnless(M3C, "no m3c given (the plugin tree builds none)")
    def test_same_surface_as_the_command_line_tool(self):
        labels = junction_phantom()
        _, surface = mesh(to_image(labels), BackgroundLabel=5)
        with tempfile.TemporaryDirectory() as folder:
            image_path = os.path.join(folder, "phantom.vti")
            write_image(image_path, labels)
            surface_path = os.path.join(folder, "phantom.vtp")
            subprocess.run([M3C, image_path, "-o", surface_path, "--background", "5", "--quiet"],
                           check=True)
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(surface_path)
            reader.Update()
            tool_surface = reader.GetOutput()
        self.assertEqual(surface.GetNumberOfPoints(), tool_surface.GetNumberOfPoints())
        np.testing.assert_array_equal(triangles_of(surface), triangles_of(tool_surface))
        np.testing.assert_array_equal(boundary_labels(surface), boundary_labels(tool_surface))
        np.testing.assert_allclose(points_of(surface),
                                   points_of(tool_surface))

    @unittest.skipUnless(M3C, "no m3c given (the plugin tree builds none)")
    def test_volume_mesh_writer_writes_what_the_tool_exports(self):
        labels = junction_phantom()
        m3c, surface = mesh(to_image(labels), BackgroundLabel=5)
        with tempfile.TemporaryDirectory() as folder:
            image_path = os.path.join(folder, "phantom.vti")
            write_image(image_path, labels)
            ours = os.path.join(folder, "python.smesh")
            writer = vtkMultiMaterialVolumeMeshWriter()
            writer.SetInputConnection(m3c.GetOutputPort())  # background 5 from field data
            writer.SetFileName(ours)
            writer.SetFileFormatToTetGen()
            self.assertEqual(writer.Write(), 1)
            tool = os.path.join(folder, "tool.smesh")
            subprocess.run([M3C, image_path, "-o", os.path.join(folder, "tool.vtp"),
                            "--background", "5", "--quiet", "--export-tetgen", tool], check=True)
            with open(ours, encoding="ascii") as a, open(tool, encoding="ascii") as b:
                self.assertEqual(a.read(), b.read())
        pairs = {tuple(pair) for pair in boundary_labels(surface)}
        self.assertEqual(writer.GetNumberOfInterfaces(), len(pairs))
        self.assertGreaterEqual(writer.GetNumberOfRegions(), 4)  # materials 1, 2, 7, 9

    def test_image_reader_reads_back_and_refuses_a_malformed_header(self):
        labels = junction_phantom()
        _, expected = mesh(to_image(labels), BackgroundLabel=5)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "phantom.nii.gz")
            write_image(path, labels, vtkNIFTIImageWriter)
            reader = vtkMultiMaterialImageReader()
            reader.SetFileName(path)
            m3c = vtkMultiMaterialMarchingCubes()
            m3c.SetInputConnection(reader.GetOutputPort())
            m3c.SetBackgroundLabel(5)
            m3c.Update()
            np.testing.assert_array_equal(triangles_of(m3c.GetOutput()), triangles_of(expected))
            # An unknown datatype: VTK's NIfTI reader would run off its type table.
            with gzip.open(path, "rb") as stream:
                header = bytearray(stream.read())
            struct.pack_into("<h", header, 70, 10280)
            malformed = os.path.join(folder, "malformed.nii")
            with open(malformed, "wb") as stream:
                stream.write(header)
            errors = []
            reader = vtkMultiMaterialImageReader()
            reader.AddObserver("ErrorEvent", lambda caller, event: errors.append(event))
            reader.SetFileName(malformed)
            reader.Update()
            self.assertEqual(len(errors), 1)
            self.assertNotEqual(reader.GetErrorCode(), 0)
            self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 0)

    def test_label_array_selection_and_subset(self):
        image = to_image(junction_phantom(), name="tissue")
        other = numpy_support.numpy_to_vtk(np.full(image.GetNumberOfPoints(), 5, dtype=np.int16))
        other.SetName("empty")
        image.GetPointData().AddArray(other)
        image.GetPointData().SetActiveScalars("empty")
        m3c = vtkMultiMaterialMarchingCubes()
        m3c.SetInputData(image)
        m3c.SetBackgroundLabel(5)
        m3c.Update()
        self.assertEqual(m3c.GetOutput().GetNumberOfCells(), 0, "all background")
        m3c.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "tissue")
        m3c.SetNumberOfSelectedLabels(2)
        m3c.SetSelectedLabel(0, 7)
        m3c.SetSelectedLabel(1, 9)
        m3c.Update()
        pairs = boundary_labels(m3c.GetOutput())
        self.assertEqual(set(np.unique(pairs)), {5, 7, 9})
        self.assertEqual(open_edges_by_material(m3c.GetOutput()), {5: 0, 7: 0, 9: 0})

    def test_label_table_names_and_colours_reach_the_lookup_table(self):
        # A 3D Slicer colour table (index name R G B A) naming the phantom's labels but 9,
        # one of them half transparent.
        table = {1: ("Box", (200, 10, 10, 255)), 2: ("Left_ball", (10, 200, 10, 255)),
                 5: ("Outside", (0, 0, 0, 0)), 7: ("Right_ball", (10, 10, 200, 128))}
        with tempfile.TemporaryDirectory() as folder:
            table_file = os.path.join(folder, "phantom.ctbl")
            with open(table_file, "w") as ctbl:
                for label, (name, colour) in table.items():
                    ctbl.write(f"{label} {name} {' '.join(map(str, colour))}\n")
            m3c = vtkMultiMaterialMarchingCubes()
            m3c.SetInputData(to_image(junction_phantom()))
            m3c.SetBackgroundLabel(5)
            m3c.SetLabelTableFileName(table_file)
            smooth = vtkMultiMaterialSmooth()
            smooth.SetInputConnection(m3c.GetOutputPort())
            decimate = vtkMultiMaterialDecimate()
            decimate.SetInputConnection(smooth.GetOutputPort())
            decimate.SetTargetReduction(0.5)
            decimate.Update()
        expected = [(label, name, colour) for label, (name, colour) in sorted(table.items())]
        for stage in (m3c, smooth, decimate):
            self.assertEqual([tuple(entry) for entry in label_entries(stage.GetOutput())],
                             expected, stage.GetClassName())

        surface = decimate.GetOutput()
        lookup = label_lookup_table(surface)
        self.assertTrue(lookup.GetIndexedLookup())
        self.assertEqual(lookup.GetVectorMode(), lookup.COMPONENT)
        self.assertEqual(lookup.GetVectorComponent(), 0)
        self.assertEqual({lookup.GetAnnotatedValue(i).ToInt(): lookup.GetAnnotation(i)
                          for i in range(lookup.GetNumberOfAnnotatedValues())},
                         {label: name for label, name, _ in expected})
        # What a mapper draws: each triangle in the colour of its component-0 material,
        # opacity included; label 9, which the table does not name, in the NaN colour.
        drawn = numpy_support.vtk_to_numpy(lookup.MapScalars(
            surface.GetCellData().GetArray("BoundaryLabels"), VTK_COLOR_MODE_MAP_SCALARS, 0))
        materials = boundary_labels(surface)[:, 0]
        self.assertEqual(set(np.unique(materials)), {1, 2, 7, 9})
        for label, (_, colour) in table.items():
            self.assertTrue(np.all(drawn[materials == label] == colour), label)
        nan_colour = np.round(np.array(lookup.GetNanColor()) * 255)
        self.assertTrue(np.all(drawn[materials == 9] == nan_colour))

        _, unnamed = mesh(to_image(junction_phantom()), BackgroundLabel=5)
        self.assertEqual(label_entries(unnamed), [])
        self.assertIsNone(label_lookup_table(unnamed))


if __name__ == "__main__":
    unittest.main()
