#!/usr/bin/python3
"""End-to-end tests of m3c's decimation options (--decimate, --max-error,
--decimate-method).

Usage: test_m3c_decimate.py /path/to/m3c [unittest options]

Reuses the images and helpers of test_m3c.py. Checks that decimation removes the
requested share of triangles, keeps the material pairs and closed materials, keeps points
in place with vertex removal, honours --max-error, and that bad values give one
"m3c: error:" line, exit status 2 and no output file.
"""

import os
import sys
import unittest

import numpy as np
import vtk

import test_m3c as base
from test_m3c import ToolTestCase, boundary_labels, read_surface


def material_pairs(surface):
    return {tuple(sorted(pair)) for pair in boundary_labels(surface).tolist()}


def points_of(surface):
    return {tuple(surface.GetPoint(i)) for i in range(surface.GetNumberOfPoints())}


class Decimation(ToolTestCase):
    def setUp(self):
        super().setUp()
        self.full, self.full_figures, _ = self.mesh(self.vti, "full.vtp")
        self.full_surface = read_surface(self.full)

    def test_each_method_reaches_the_target_and_keeps_the_materials(self):
        for method in ("edge-collapse", "vertex-removal"):
            output, figures, result = self.mesh(self.vti, method + ".vtp", "--decimate", "0.7",
                                                "--decimate-method", method)
            surface = read_surface(output)
            kept = surface.GetNumberOfCells() / self.full_surface.GetNumberOfCells()
            self.assertAlmostEqual(kept, 0.3, delta=0.01, msg=method)
            self.assertEqual(material_pairs(surface), material_pairs(self.full_surface))
            self.assertEqual(figures["closed_materials"], len(figures["materials"]))
            self.assertRegex(result.stdout, r"decimated  (69\.[5-9]|70\.[0-4])% of the triangles removed")
            types = surface.GetPointData().GetArray("NodeType")
            self.assertIsNotNone(types, msg="NodeType is kept in .vtp")
            if method == "vertex-removal":
                self.assertTrue(points_of(surface) <= points_of(self.full_surface))

    def test_default_method_is_edge_collapse(self):
        default, _, _ = self.mesh(self.vti, "default.vtp", "--decimate", "0.5")
        explicit, _, _ = self.mesh(self.vti, "explicit.vtp", "--decimate", "0.5",
                                   "--decimate-method", "edge-collapse")
        a, b = read_surface(default), read_surface(explicit)
        self.assertEqual(a.GetNumberOfCells(), b.GetNumberOfCells())
        self.assertEqual(points_of(a), points_of(b))

    def test_max_error_bounds_the_distance(self):
        output, _, _ = self.mesh(self.vti, "bounded.vtp", "--decimate", "0.99",
                                 "--max-error", "0.05")
        surface = read_surface(output)
        distance = vtk.vtkImplicitPolyDataDistance()
        distance.SetInput(self.full_surface)
        worst = max(abs(distance.EvaluateFunction(surface.GetPoint(i)))
                    for i in range(surface.GetNumberOfPoints()))
        self.assertLessEqual(worst, 0.05 + 1e-9)
        self.assertGreater(surface.GetNumberOfCells(),
                           0.01 * self.full_surface.GetNumberOfCells() + 10)

    def test_zero_decimation_changes_nothing(self):
        output, _, result = self.mesh(self.vti, "zero.vtp", "--decimate", "0")
        self.assertEqual(read_surface(output).GetNumberOfCells(),
                         self.full_surface.GetNumberOfCells())
        self.assertNotIn("decimated", result.stdout)

    def test_bad_values_fail_cleanly(self):
        cases = [
            (["--decimate", "1.5"], "a number in [0, 1]"),
            (["--decimate", "-0.1"], "a number in [0, 1]"),
            (["--decimate", "half"], "a number in [0, 1]"),
            (["--decimate", "nan"], "a number in [0, 1]"),
            (["--decimate", "0.5", "--max-error", "-1"], "a distance >= 0"),
            (["--decimate", "0.5", "--decimate-method", "fast"], "edge-collapse or vertex-removal"),
            (["--max-error", "0.5"], "need --decimate"),
            (["--decimate-method", "vertex-removal"], "need --decimate"),
            # CLI11's wording: "--decimate: 1 required R missing".
            (["--decimate"], "--decimate: 1 required R missing"),
        ]
        for extra, message in cases:
            directory = os.path.join(self.out, "case")
            os.mkdir(directory)
            result = self.run_tool(self.vti, "-o", os.path.join(directory, "out.vtp"), *extra)
            line = self.assert_single_error(result, 2)
            self.assertIn(message, line, msg=extra)
            self.assertEqual(os.listdir(directory), [], msg=f"left behind after {extra}")
            os.rmdir(directory)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_m3c_decimate.py /path/to/m3c [unittest options]")
    base.M3C = os.path.abspath(sys.argv[1])
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
