#!/usr/bin/python3
"""m3c --gltf FILE.gltf: every material in one glTF 2.0 file, a named, coloured mesh each.

Usage: test_m3c_gltf.py /path/to/m3c [unittest options]

The AAL atlas of mricron-data with its table, written with --gltf and --split (STL) in
one run: the .gltf parsed as JSON holds 116 meshes and nodes named as in aal.nii.txt, each
mesh coloured with the table's colour (/255) and holding as many triangles as that
material's STL file, its POSITION bounds those of the STL file; VTK's vtkGLTFReader reads
the same 116 parts with the same triangle counts back. Hand-made names (kept as they are,
unlike file names), transparency and untabled labels (label_N, white); bad uses fail in
one line.
"""

import base64
import json
import os
import sys
import tempfile
import unittest

import numpy as np
import vtk

import test_m3c_split
from test_m3c_label_table import FolderTest, aal_table, write_text
from test_m3c_split import (AAL, expect_one_line_failures, read_surface, run_tool,
                            write_row_of_boxes)


def load(path):
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


def triangle_count(gltf, mesh):
    primitive, = mesh["primitives"]
    assert primitive["mode"] == 4, primitive  # triangles
    return gltf["accessors"][primitive["indices"]]["count"] // 3


def base_colour(gltf, mesh):
    return gltf["materials"][mesh["primitives"][0]["material"]]["pbrMetallicRoughness"][
        "baseColorFactor"]


def read_parts(path):
    """vtkGLTFReader's polydata leaves, in order."""
    reader = vtk.vtkGLTFReader()
    reader.SetFileName(path)
    reader.Update()
    parts = []
    iterator = reader.GetOutput().NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        parts.append(iterator.GetCurrentDataObject())
        iterator.GoToNextItem()
    return parts


class AtlasTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.dir = cls.folder.name
        cls.table = aal_table()
        cls.gltf_path = os.path.join(cls.dir, "aal.gltf")
        cls.result = run_tool(AAL, "-o", os.path.join(cls.dir, "aal.vtp"), "--split",
                              os.path.join(cls.dir, "parts"), "--gltf", cls.gltf_path)
        assert cls.result.returncode == 0, cls.result.stderr
        cls.gltf = load(cls.gltf_path)
        cls.labels = sorted(cls.table)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def stl_of(self, label):
        return read_surface(os.path.join(self.dir, "parts", self.table[label][0] + ".stl"))

    def test_one_file_with_inline_buffers(self):
        self.assertIn(f"gltf       116 meshes in {self.gltf_path}", self.result.stdout)
        self.assertEqual(self.gltf["asset"]["version"], "2.0")
        self.assertEqual(sorted(os.listdir(self.dir)), ["aal.gltf", "aal.vtp", "parts"])
        for buffer in self.gltf["buffers"]:
            prefix = "data:application/octet-stream;base64,"
            self.assertTrue(buffer["uri"].startswith(prefix), buffer["uri"][:60])
            self.assertEqual(len(base64.b64decode(buffer["uri"][len(prefix):])),
                             buffer["byteLength"])

    def test_meshes_and_nodes_named_from_the_table(self):
        names = [self.table[label][0] for label in self.labels]
        self.assertEqual([mesh["name"] for mesh in self.gltf["meshes"]], names)
        nodes = [node for node in self.gltf["nodes"] if "mesh" in node]
        self.assertEqual([node["mesh"] for node in nodes], list(range(116)))
        self.assertEqual([node["name"] for node in nodes], names)

    def test_colours_are_the_tables(self):
        for label, mesh in zip(self.labels, self.gltf["meshes"]):
            with self.subTest(name=mesh["name"]):
                np.testing.assert_allclose(base_colour(self.gltf, mesh),
                                           np.array(self.table[label][1]) / 255, atol=1e-7)

    def test_each_mesh_is_its_split_file(self):
        for label, mesh in zip(self.labels, self.gltf["meshes"]):
            with self.subTest(name=mesh["name"]):
                stl = self.stl_of(label)
                self.assertEqual(triangle_count(self.gltf, mesh), stl.GetNumberOfPolys())
                positions = self.gltf["accessors"][mesh["primitives"][0]["attributes"]["POSITION"]]
                bounds = np.array(stl.GetBounds()).reshape(3, 2)
                self.assertEqual(positions["min"], list(bounds[:, 0]))
                self.assertEqual(positions["max"], list(bounds[:, 1]))

    def test_vtk_reads_the_parts_back(self):
        parts = read_parts(self.gltf_path)
        self.assertEqual(len(parts), 116)
        for label, part in zip(self.labels, parts):
            with self.subTest(label=label):
                stl = self.stl_of(label)
                self.assertEqual(part.GetNumberOfPolys(), stl.GetNumberOfPolys())
                np.testing.assert_allclose(part.GetBounds(), stl.GetBounds(), rtol=0, atol=0)


class HandMadeTest(FolderTest):
    def test_names_as_given_transparency_and_untabled_labels(self):
        write_row_of_boxes(self.path("boxes.vti"), 3)
        write_text(self.path("boxes.label"),
                   '1 255 0 0 1 1 1 "../Left/Right ß"\n2 0 51 255 0.4 1 1 "second"\n')
        result = run_tool(self.path("boxes.vti"), "-o", self.path("boxes.vtp"),
                          "--gltf", self.path("boxes.gltf"), "--split", self.path("parts"))
        self.assertEqual(result.returncode, 0, result.stderr)
        gltf = load(self.path("boxes.gltf"))
        self.assertEqual([mesh["name"] for mesh in gltf["meshes"]],
                         ["../Left/Right ß", "second", "label_3"])
        expected = [([1, 0, 0, 1], "_Left_Right ß"), ([0, 0.2, 1, 0.4], "second"),
                    ([1, 1, 1, 1], "label_3")]
        for mesh, (colour, file) in zip(gltf["meshes"], expected):
            with self.subTest(name=mesh["name"]):
                np.testing.assert_allclose(base_colour(gltf, mesh), colour, atol=1e-7)
                stl = read_surface(self.path(f"parts/{file}.stl"))
                self.assertEqual(triangle_count(gltf, mesh), stl.GetNumberOfPolys())

    def test_bad_uses_fail_in_one_line(self):
        write_row_of_boxes(self.path("boxes.vti"), 2)
        cases = [
            (2, "writes .gltf files", ["--gltf", self.path("boxes.glb")]),
            (2, "--gltf and --stats name the same file",
             ["--gltf", self.path("x.gltf"), "--stats", self.path("x.gltf")]),
            (1, "cannot", ["--gltf", self.path("missing/boxes.gltf")]),
        ]
        expect_one_line_failures(self, cases)


if __name__ == "__main__":
    test_m3c_split.M3C = sys.argv.pop(1)
    unittest.main(verbosity=2)
