#!/usr/bin/python3
"""End-to-end tests of m3c --pieces N: the image meshed, smoothed and decimated block by
block gives the serial run's surface.

Usage: test_m3c_pieces.py /path/to/m3c [unittest options]

On a random many-material volume (anisotropic, offset) and on the AAL atlas, against the
run in one piece: extraction and smoothing identical triangle for triangle, point for
point (the bound is 0: seams come out of the same arithmetic in every block); decimation
closed, with the same material pairs and label order, as many triangles removed as in
one piece within 2 points of the target, NodeType classified on the joined surface;
--memory-limit choosing more blocks under a limit below the estimate for one, and
refusing a limit nothing fits.
"""

import os
import re
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import test_m3c as base  # noqa: E402
from mesh_checks import (boundary_labels, canonical_triangles,  # noqa: E402
                         label_convention_violations, open_edges_by_material)
from test_m3c import ToolTestCase, read_surface, write_vti  # noqa: E402

AAL = "/usr/share/mricron/templates/aal.nii.gz"


def random_materials(shape=(30, 27, 34), labels=12, seed=5):
    """Blobs of `labels` materials around random seeds (nearest seed wins), with holes of
    background: many junction curves and corners, cut by every block seam."""
    generator = np.random.default_rng(seed)
    seeds = generator.uniform(0, 1, size=(labels, 3)) * np.array(shape)
    grid = np.stack(np.indices(shape), axis=-1).astype(float)
    distances = np.linalg.norm(grid[..., None, :] - seeds, axis=-1)
    volume = (np.argmin(distances, axis=-1) + 1).astype(np.int16)
    volume[generator.uniform(size=shape) < 0.04] = 0
    return volume


class Pieces(ToolTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.random = os.path.join(cls.inputs, "random.vti")
        write_vti(cls.random, random_materials(), spacing=(0.8, 1.1, 0.6), origin=(-4.0, 7.5, 1.25))

    def surfaces(self, source, name, *extra):
        """The run in one piece and in 2, 3 and 8, as (pieces, surface, figures)."""
        runs = []
        for pieces in (1, 2, 3, 8):
            output, figures, _ = self.mesh(source, f"{name}{pieces}.vtp", "--pieces",
                                           str(pieces), *extra)
            runs.append((pieces, read_surface(output), figures))
        return runs

    def assert_identical(self, runs):
        _, serial, _ = runs[0]
        points, triangles = canonical_triangles(serial)
        for pieces, surface, _ in runs[1:]:
            with self.subTest(pieces=pieces):
                self.assertEqual(surface.GetNumberOfPoints(), serial.GetNumberOfPoints())
                piece_points, piece_triangles = canonical_triangles(surface)
                np.testing.assert_array_equal(piece_points, points)
                np.testing.assert_array_equal(piece_triangles, triangles)

    def test_extraction_is_identical(self):
        self.assert_identical(self.surfaces(self.random, "extracted"))

    def test_smoothing_is_identical(self):
        self.assert_identical(self.surfaces(self.random, "smoothed", "--smooth-iterations", "12"))

    def assert_decimated_alike(self, runs, target, smoothed_triangles):
        _, serial, serial_figures = runs[0]
        serial_pairs = {tuple(pair) for pair in boundary_labels(serial).tolist()}
        serial_reduction = 1 - serial.GetNumberOfPolys() / smoothed_triangles
        for pieces, surface, figures in runs[1:]:
            with self.subTest(pieces=pieces):
                pairs = boundary_labels(surface)
                self.assertEqual({tuple(pair) for pair in pairs.tolist()}, serial_pairs)
                self.assertEqual(label_convention_violations(pairs, 0), 0)
                self.assertEqual(set(open_edges_by_material(surface).values()), {0})
                self.assertEqual(figures["closed_materials"], serial_figures["closed_materials"])
                reduction = 1 - surface.GetNumberOfPolys() / smoothed_triangles
                self.assertAlmostEqual(reduction, serial_reduction, delta=0.02)
                self.assertLessEqual(reduction, target + 0.002)
                types = surface.GetPointData().GetArray("NodeType")
                self.assertEqual(types.GetNumberOfTuples(), surface.GetNumberOfPoints())

    def test_decimation_keeps_the_contract_and_the_target(self):
        smoothed, _, _ = self.mesh(self.random, "smoothed.vtp", "--smooth-iterations", "12")
        runs = self.surfaces(self.random, "decimated", "--smooth-iterations", "12",
                             "--decimate", "0.8", "--check-closure")
        self.assert_decimated_alike(runs, 0.8, read_surface(smoothed).GetNumberOfPolys())

    @unittest.skipUnless(os.path.exists(AAL), "mricron atlases not installed")
    def test_atlas_decimated_by_90_percent(self):
        smoothed, _, _ = self.mesh(AAL, "aal-smoothed.vtp", "--smooth-iterations", "20")
        runs = self.surfaces(AAL, "aal", "--smooth-iterations", "20", "--decimate", "0.9",
                             "--check-closure")
        triangles = read_surface(smoothed).GetNumberOfPolys()
        self.assert_decimated_alike(runs, 0.9, triangles)
        for pieces, surface, _ in runs:
            self.assertAlmostEqual(1 - surface.GetNumberOfPolys() / triangles, 0.9, delta=0.02,
                                   msg=f"{pieces} pieces")

    def test_memory_limit_chooses_the_blocks(self):
        image = os.path.join(self.inputs, "larger.vti")
        write_vti(image, random_materials((64, 60, 90), labels=16, seed=9))
        options = ["--smooth-iterations", "4", "--decimate", "0.8"]

        def planned(limit):
            output = os.path.join(self.out, f"limit{limit}.vtp")
            result = self.run_tool(image, "-o", output, "--memory-limit", str(limit), *options)
            self.assert_success(result)
            match = re.search(r"pieces +(\d+) blocks? for --memory-limit \d+ MiB "
                              r"\(about (\d+) MiB estimated\)", result.stdout)
            self.assertIsNotNone(match, msg=result.stdout)
            return int(match.group(1)), int(match.group(2)), read_surface(output)

        pieces, estimate, whole = planned(100000)
        self.assertEqual(pieces, 1)
        limit = int(0.9 * estimate)
        pieces, estimate, streamed = planned(limit)
        self.assertGreater(pieces, 1)
        self.assertLessEqual(estimate, limit)
        self.assertEqual(set(open_edges_by_material(streamed).values()), {0})
        self.assertAlmostEqual(streamed.GetNumberOfPolys() / whole.GetNumberOfPolys(), 1.0,
                               delta=0.1)
        result = self.run_tool(image, "-o", os.path.join(self.out, "tiny.vtp"),
                               "--memory-limit", "1", *options)
        line = self.assert_single_error(result, 1)
        self.assertIn("--memory-limit 1 MiB", line)
        self.assertFalse(os.path.exists(os.path.join(self.out, "tiny.vtp")))

    def test_bad_piece_counts_fail_cleanly(self):
        cases = [["--pieces", value] for value in ("0", "-2", "many", "1.5")]
        cases += [["--memory-limit", value] for value in ("0", "-5", "lots")]
        cases += [["--pieces", "2", "--memory-limit", "4096"]]
        for extra in cases:
            with self.subTest(options=extra):
                result = self.run_tool(self.random, "-o", os.path.join(self.out, "bad.vtp"),
                                       *extra)
                self.assert_single_error(result, 2)
                self.assertEqual(os.listdir(self.out), [])


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_m3c_pieces.py /path/to/m3c [unittest options]")
    base.M3C = os.path.abspath(sys.argv[1])
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
