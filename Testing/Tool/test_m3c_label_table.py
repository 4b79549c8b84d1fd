#!/usr/bin/python3
"""m3c and label tables: --label-table, the table found beside the input, --no-label-table.

Usage: test_m3c_label_table.py /path/to/m3c [unittest options]

The AAL atlas of mricron-data meshes with the names of its aal.nii.txt and the colours of
its aal.nii.lut (read here independently of the tool) in the stats JSON and the .vtp's
field data; hand-made tables next to small images check the explicit option, the warning
for labels a table does not list, and the one-line errors for malformed tables.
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

M3C = None  # set from the command line in __main__
ATLASES = "/usr/share/mricron/templates"


def write_labels(path, labels):
    """A .vti of the labels (a z, y, x array) as point scalars "labels"."""
    image = vtk.vtkImageData()
    image.SetDimensions(*reversed(labels.shape))
    scalars = numpy_support.numpy_to_vtk(labels.ravel(), deep=True)
    scalars.SetName("labels")
    image.GetPointData().SetScalars(scalars)
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    assert writer.Write() == 1, path


def write_boxes(path, second=2):
    """Two touching boxes, labels 1 and `second`, in background 0."""
    labels = np.zeros((7, 8, 9), dtype=np.int16)
    labels[1:4, 1:4, 1:4] = 1
    labels[1:4, 1:4, 4:7] = second
    write_labels(path, labels)


def write_text(path, text):
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(text)


def read_field_table(path):
    """{label: (name, rgba)} from a .vtp's LabelValues, LabelNames and LabelColours."""
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    fields = reader.GetOutput().GetFieldData()
    values, names, colours = (fields.GetAbstractArray(name)
                              for name in ("LabelValues", "LabelNames", "LabelColours"))
    if values is None:
        return None
    return {int(values.GetValue(i)): (names.GetValue(i), list(colours.GetTuple4(i)))
            for i in range(values.GetNumberOfTuples())}


def aal_table():
    """{label: (name, [r, g, b, 255])}: aal.nii.txt's names, aal.nii.lut's planar palette."""
    with open(os.path.join(ATLASES, "aal.nii.lut"), "rb") as stream:
        palette = stream.read()
    table = {}
    with open(os.path.join(ATLASES, "aal.nii.txt"), encoding="ascii") as stream:
        for line in stream:
            if line.strip():
                label, name = line.split()[:2]
                label = int(label)
                table[label] = (name, [palette[label], palette[256 + label],
                                       palette[512 + label], 255])
    return table


class FolderTest(unittest.TestCase):
    """A temporary folder for each test (also for test_m3c_split.py and test_m3c_gltf.py)."""

    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)
        self.dir = self.folder.name

    def path(self, name):
        return os.path.join(self.dir, name)


class ToolRunTest(FolderTest):
    """m3c runs writing out.vtp and a stats JSON into the folder (also for
    test_m3c_seg_nrrd.py)."""

    def run_tool(self, source, *arguments, stats="out.json"):
        return subprocess.run([M3C, source, "-o", self.path("out.vtp"), "--stats",
                               self.path(stats), *arguments], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, encoding="utf-8", timeout=600)

    def stats(self, source, *arguments, stats="out.json"):
        result = self.run_tool(source, *arguments, stats=stats)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(self.path(stats), encoding="utf-8") as stream:
            return json.load(stream), result.stderr

    def assert_refused(self, result, status, *fragments):
        self.assertEqual(result.returncode, status, result.stderr)
        self.assertRegex(result.stderr, r"^m3c: error: [^\n]+\n$")
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)
        self.assertFalse(os.path.exists(self.path("out.vtp")))
        self.assertFalse(os.path.exists(self.path("out.json")))


class LabelTableTest(ToolRunTest):
    def test_aal_names_and_colours_are_found_beside_the_atlas(self):
        expected = aal_table()
        self.assertEqual(len(expected), 116)
        figures, stderr = self.stats(os.path.join(ATLASES, "aal.nii.gz"))
        self.assertEqual(stderr, "")
        self.assertEqual(figures["label_table"], os.path.join(ATLASES, "aal.nii.txt"))
        materials = {material["label"]: material for material in figures["materials"]}
        self.assertEqual(sorted(materials), sorted(expected))
        for label, (name, colour) in expected.items():
            self.assertEqual(materials[label]["name"], name)
            self.assertEqual(materials[label]["colour"], colour)
        self.assertEqual(materials[37]["name"], "Hippocampus_L")
        self.assertEqual(read_field_table(self.path("out.vtp")),
                         {label: (name, colour) for label, (name, colour) in expected.items()})

    def test_no_label_table_leaves_names_out(self):
        write_boxes(self.path("boxes.vti"))
        write_text(self.path("boxes.txt"), "1 left\n2 right\n")
        figures, _ = self.stats(self.path("boxes.vti"), "--no-label-table")
        self.assertIsNone(figures["label_table"])
        self.assertEqual([(m["name"], m["colour"]) for m in figures["materials"]],
                         [(None, None), (None, None)])
        self.assertIsNone(read_field_table(self.path("out.vtp")))

    def test_discovered_names_file_without_palette(self):
        write_boxes(self.path("boxes.vti"))
        write_text(self.path("boxes.txt"), "1 left box\n2 right box\n")
        figures, _ = self.stats(self.path("boxes.vti"))
        summary = self.run_tool(self.path("boxes.vti")).stdout
        self.assertIn("  names      '%s'\n" % self.path("boxes.txt"), summary)
        self.assertEqual(figures["label_table"], self.path("boxes.txt"))
        self.assertEqual([(m["label"], m["name"], m["colour"]) for m in figures["materials"]],
                         [(1, "left box", [128, 128, 128, 255]),
                          (2, "right box", [128, 128, 128, 255])])

    def test_explicit_table_of_each_text_format(self):
        write_boxes(self.path("boxes.vti"))
        tables = {
            "colours.ctbl": "# Slicer\n0 Background 0 0 0 0\n1 left 255 0 0 255\n"
                            "2 right 0 0 255 255\n",
            "FreeSurferColorLUT.txt": "#No. Label Name: R G B A\n1 left 255 0 0 0\n"
                                      "2 right 0 0 255 0\n",
            "snap.label": "# ITK-SnAP\n 1 255 0 0 1 1 1 \"left\"\n 2 0 0 255 1 1 1 \"right\"\n",
        }
        for name, text in tables.items():
            with self.subTest(table=name):
                write_text(self.path(name), text)
                figures, _ = self.stats(self.path("boxes.vti"), "--label-table", self.path(name))
                self.assertEqual(figures["label_table"], self.path(name))
                self.assertEqual([(m["name"], m["colour"]) for m in figures["materials"]],
                                 [("left", [255, 0, 0, 255]), ("right", [0, 0, 255, 255])])

    def test_unlisted_label_is_named_in_a_warning(self):
        write_boxes(self.path("boxes.vti"), second=7)
        write_text(self.path("names.txt"), "1 left\n")
        figures, stderr = self.stats(self.path("boxes.vti"), "--label-table",
                                     self.path("names.txt"))
        self.assertEqual(stderr, "m3c: warning: The label table '%s' has no entry for the "
                         "labels 7 of the image; they have no name.\n" % self.path("names.txt"))
        self.assertEqual([(m["label"], m["name"]) for m in figures["materials"]],
                         [(1, "left"), (7, None)])
        quiet = self.run_tool(self.path("boxes.vti"), "--label-table", self.path("names.txt"),
                              "-q")
        self.assertEqual((quiet.returncode, quiet.stderr), (0, ""))

    def test_bad_tables_are_one_line_errors(self):
        write_boxes(self.path("boxes.vti"))
        cases = {
            "twice.txt": ("1 left\n1 again\n", "line 2: label 1 is listed again (first on line 1)"),
            "garbage.txt": ("1 left\n<html>\n", "line 2: expected a label and a name"),
            "colour.ctbl": ("1 left 255 0 0 255\n2 right 0 0 256 255\n",
                            "line 2: the colour value \"256\" is not an integer from 0 to 255"),
            "junk.lut": ("\x00\x01" * 100, "binary data, not a label table"),
        }
        for name, (text, message) in cases.items():
            with self.subTest(table=name):
                write_text(self.path(name), text)
                self.assert_refused(
                    self.run_tool(self.path("boxes.vti"), "--label-table", self.path(name)), 1,
                    "'%s'" % self.path(name), message)
        self.assert_refused(self.run_tool(self.path("boxes.vti"), "--label-table",
                                          self.path("missing.txt")), 1, "no such file")

    def test_bad_discovered_table_points_to_no_label_table(self):
        write_boxes(self.path("boxes.vti"))
        write_text(self.path("boxes.txt"), "1 left\n1 again\n")
        self.assert_refused(self.run_tool(self.path("boxes.vti")), 1, "--no-label-table")
        figures, _ = self.stats(self.path("boxes.vti"), "--no-label-table")
        self.assertIsNone(figures["label_table"])

    def test_label_table_and_no_label_table_exclude_each_other(self):
        write_boxes(self.path("boxes.vti"))
        write_text(self.path("names.txt"), "1 left\n")
        self.assert_refused(self.run_tool(self.path("boxes.vti"), "--label-table",
                                          self.path("names.txt"), "--no-label-table"), 2)


if __name__ == "__main__":
    M3C = sys.argv.pop(1)
    unittest.main(verbosity=2)
