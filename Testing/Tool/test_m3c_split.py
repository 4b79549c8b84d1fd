#!/usr/bin/python3
"""m3c --split DIR: one closed, outward surface file per material.

Usage: test_m3c_split.py /path/to/m3c [unittest options]

The AAL atlas of mricron-data split in each format: 116 files named after aal.nii.txt,
each read back with VTK's own reader, closed (every directed edge matched by its reverse)
and outward (positive volume), its volume the one the --stats JSON gives the material,
and every triangle of the shared surface (the -o .vtp) in the file of its component 0 as
it is and in the file of its component 1 reversed, nothing else: points are identified
by their coordinates, bit for bit (AAL is axis-aligned, so its points are single
precision, which every format here stores exactly, STL included). PLY files carry the
table's colours. Hand-made names check the file-name rule; bad uses fail in one line.
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import vtk
from vtk.util import numpy_support

from test_m3c_label_table import FolderTest, aal_table, write_labels, write_text

M3C = None  # set from the command line in __main__
AAL = "/usr/share/mricron/templates/aal.nii.gz"
READERS = {"stl": vtk.vtkSTLReader, "obj": vtk.vtkOBJReader, "ply": vtk.vtkPLYReader,
           "vtp": vtk.vtkXMLPolyDataReader}


def read_surface(path):
    reader = READERS[os.path.splitext(path)[1][1:]]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def points_of(surface):
    return numpy_support.vtk_to_numpy(surface.GetPoints().GetData())


def triangles_of(surface):
    cells = surface.GetPolys()
    assert cells.IsHomogeneous() == 3, cells.IsHomogeneous()
    return numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 3).astype(np.int64)


def as_keys(points):
    """Each float32 point as one opaque value, for exact lookups."""
    points = np.ascontiguousarray(points, dtype=np.float32)
    assert points.dtype == np.float32
    return points.view(np.dtype((np.void, 12))).ravel()


def canonical(triangles):
    """Triangles rotated to start at their smallest id, orientation kept."""
    start = np.argmin(triangles, axis=1)
    order = (start[:, None] + np.arange(3)[None, :]) % 3
    return np.take_along_axis(triangles, order, axis=1)


def sorted_rows(triangles):
    """The canonical triangles in a fixed order, for comparing as sets."""
    rows = canonical(triangles)
    return rows[np.lexsort(rows.T[::-1])]


def expect_one_line_failures(test, cases):
    """Runs m3c on the test folder's boxes.vti once per (exit status, message fragment,
    options) case: each must fail with that status in one error line and write no -o file
    (also for test_m3c_gltf.py)."""
    for status, fragment, options in cases:
        with test.subTest(options=options):
            result = run_tool(test.path("boxes.vti"), "-o", test.path("out.vtp"), *options)
            test.assertEqual(result.returncode, status, result.stderr)
            test.assertRegex(result.stderr, r"^m3c: error: [^\n]+\n$")
            test.assertIn(fragment, result.stderr)
            test.assertFalse(os.path.exists(test.path("out.vtp")))


class SharedSurface:
    """The -o .vtp: its points by coordinates, its triangles and their labels."""

    def __init__(self, path):
        surface = read_surface(path)
        points = points_of(surface)
        assert points.dtype == np.float32, points.dtype
        keys = as_keys(points)
        self.order = np.argsort(keys)
        self.sorted_keys = keys[self.order]
        assert len(np.unique(self.sorted_keys)) == len(keys), "coincident points"
        self.triangles = triangles_of(surface)
        labels = numpy_support.vtk_to_numpy(
            surface.GetCellData().GetArray("BoundaryLabels")).astype(np.int64)
        # Per component, the triangles sorted by their label there, to slice by label.
        self.by_component = []
        for component in (0, 1):
            order = np.argsort(labels[:, component], kind="stable")
            self.by_component.append((labels[order, component], self.triangles[order]))

    def ids_of(self, points):
        """The shared point id of each point, found by its exact coordinates."""
        keys = as_keys(points)
        at = np.minimum(np.searchsorted(self.sorted_keys, keys), len(self.sorted_keys) - 1)
        found = self.sorted_keys[at] == keys
        assert found.all(), f"{np.count_nonzero(~found)} points not in the shared surface"
        return self.order[at]

    def expected(self, label):
        """Material `label`'s triangles as shared ids, outward."""
        parts = []
        for sorted_labels, triangles in self.by_component:
            begin, end = np.searchsorted(sorted_labels, [label, label + 1])
            parts.append(triangles[begin:end])
        return np.concatenate([parts[0], parts[1][:, [0, 2, 1]]])


def volume_of(points, triangles):
    corners = points.astype(np.float64)[triangles]
    return np.einsum("ij,ij->i", corners[:, 0], np.cross(corners[:, 1], corners[:, 2])).sum() / 6


def unmatched_edges(triangles):
    """Directed edges without their reverse, or repeated."""
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    scale = int(triangles.max()) + 1
    edges = directed[:, 0] * scale + directed[:, 1]
    reverse = directed[:, 1] * scale + directed[:, 0]
    return len(edges) - len(np.unique(edges)) + np.count_nonzero(~np.isin(reverse, edges))


class SplitTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.dir = cls.folder.name
        cls.table = aal_table()
        result = run_tool(AAL, "-o", cls.path("aal.vtp"), "--stats", cls.path("aal.json"))
        assert result.returncode == 0, result.stderr
        cls.shared = SharedSurface(cls.path("aal.vtp"))
        with open(cls.path("aal.json"), encoding="utf-8") as stream:
            cls.volumes = {m["label"]: m["volume"] for m in json.load(stream)["materials"]}

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    @classmethod
    def path(cls, name):
        return os.path.join(cls.dir, name)

    def check_format(self, extension, *options):
        folder = self.path("split-" + extension)
        result = run_tool(AAL, "-o", self.path(f"aal-{extension}.vtp"), "--split", folder, *options)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("split      116 files in", result.stdout)
        names = {label: name for label, (name, _) in self.table.items()}
        self.assertEqual(sorted(os.listdir(folder)), sorted(n + "." + extension for n in names.values()))
        for label, name in sorted(names.items()):
            with self.subTest(format=extension, label=label):
                surface = read_surface(os.path.join(folder, name + "." + extension))
                points = points_of(surface)
                self.assertEqual(points.dtype, np.float32)
                triangles = self.shared.ids_of(points)[triangles_of(surface)]
                self.assertEqual(unmatched_edges(triangles), 0)
                volume = volume_of(points, triangles_of(surface))
                self.assertGreater(volume, 0)
                self.assertAlmostEqual(volume, self.volumes[label], delta=1e-9 * volume)
                expected = self.shared.expected(label)
                self.assertEqual(len(triangles), len(expected))
                self.assertTrue(np.array_equal(sorted_rows(triangles), sorted_rows(expected)))
                if extension == "ply":
                    colours = numpy_support.vtk_to_numpy(surface.GetPointData().GetScalars())
                    self.assertTrue((colours == self.table[label][1]).all(), colours[0])
                if extension == "vtp":
                    shared_ids = numpy_support.vtk_to_numpy(
                        surface.GetPointData().GetArray("SharedPointIds"))
                    self.assertTrue(np.array_equal(shared_ids, self.shared.ids_of(points)))
                    self.assertEqual(surface.GetFieldData().GetArray("MaterialLabel").GetValue(0), label)

    def test_stl_is_the_default(self):
        self.check_format("stl")

    def test_obj(self):
        self.check_format("obj", "--split-format", "obj")

    def test_ply_in_the_table_colours(self):
        self.check_format("ply", "--split-format", "ply")

    def test_vtp_keeps_the_shared_ids(self):
        self.check_format("vtp", "--split-format", "vtp")


def run_tool(*arguments):
    return subprocess.run([M3C, *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          encoding="utf-8", timeout=600)


def write_row_of_boxes(path, count):
    """`count` touching 2 x 2 x 2 boxes in a row along x, labels 1 to count."""
    labels = np.zeros((4, 4, 2 * count + 2), dtype=np.int16)
    for i in range(count):
        labels[1:3, 1:3, 1 + 2 * i:3 + 2 * i] = i + 1
    write_labels(path, labels)


class FileNamesTest(FolderTest):
    def test_names_are_made_safe_and_unique(self):
        names = {1: "../escape", 2: "  .hidden name ", 3: "Left/Right", 4: "Same", 5: "same",
                 6: "CON", 7: "...", 8: "a<b>:c|d?e*f\\g", 9: "Ünïcode_ß"}
        expected = {1: "_escape", 2: "hidden name", 3: "Left_Right", 4: "Same", 5: "same_5",
                    6: "CON_", 7: "label_7", 8: "a_b__c_d_e_f_g", 9: "Ünïcode_ß",
                    10: "label_10"}
        write_row_of_boxes(self.path("boxes.vti"), 10)
        write_text(self.path("boxes.label"), "".join(
            f'{label} 255 0 0 1 1 1 "{name}"\n' for label, name in names.items()))
        # Without -o: the split files are the only output.
        result = run_tool(self.path("boxes.vti"), "--split", self.path("parts"),
                          "--split-format", "vtp")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(result.stdout.startswith("m3c: " + self.path("boxes.vti") + "\n"))
        self.assertEqual(sorted(os.listdir(self.dir)), ["boxes.label", "boxes.vti", "parts"])
        self.assertEqual(sorted(os.listdir(self.path("parts"))),
                         sorted(name + ".vtp" for name in expected.values()))
        for label, name in expected.items():
            surface = read_surface(os.path.join(self.path("parts"), name + ".vtp"))
            self.assertEqual(surface.GetFieldData().GetArray("MaterialLabel").GetValue(0), label)
            self.assertGreater(surface.GetNumberOfPolys(), 0)

    def test_bad_uses_fail_in_one_line(self):
        write_row_of_boxes(self.path("boxes.vti"), 2)
        write_text(self.path("file"), "not a directory")
        result = run_tool(self.path("boxes.vti"))
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(result.stderr, "m3c: error: nothing to write: give -o OUTPUT, or --split, "
                         "--gltf, --stats, --screenshot or an export (see m3c --help)\n")
        cases = [
            (2, "--split-format needs --split", ["--split-format", "ply"]),
            (2, "--split-format: must be", ["--split", self.path("d"), "--split-format", "3mf"]),
            (1, "it is not a directory", ["--split", self.path("file")]),
            (1, "cannot create", ["--split", self.path("missing/parts")]),
        ]
        expect_one_line_failures(self, cases)

    def test_a_2d_image_refuses_stl(self):
        labels = np.zeros((1, 6, 6), dtype=np.int16)
        labels[0, 1:4, 1:4] = 1
        write_labels(self.path("flat.vti"), labels)
        result = run_tool(self.path("flat.vti"), "-o", self.path("flat.vtp"), "--split",
                          self.path("parts"))
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("line segments", result.stderr)
        result = run_tool(self.path("flat.vti"), "-o", self.path("flat.vtp"), "--split",
                          self.path("parts"), "--split-format", "vtp")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(os.listdir(self.path("parts")), ["label_1.vtp"])
        self.assertGreater(read_surface(self.path("parts/label_1.vtp")).GetNumberOfLines(), 0)


if __name__ == "__main__":
    M3C = sys.argv.pop(1)
    unittest.main(verbosity=2)
