#!/usr/bin/python3
"""m3c --screenshot and --cut-away, run on a virtual X display (Debian's VTK renders through X).

Usage: test_m3c_screenshot.py /path/to/m3c [unittest options]

Meshes the JHU white-matter atlas (48 labels) and checks the pictures: the promised size,
the surface covering a good part of the frame without touching its border (the camera
frames all of it), many materials in distinct hues, a different picture with the cut,
and one error line, a non-zero exit and no file for the failures. Two boxes with a label
table beside them come out in the table's red and blue.
"""

import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

M3C = None  # set from the command line in __main__
ATLAS = "/usr/share/mricron/templates/JHU-WhiteMatter-labels-2mm.nii.gz"
WIDTH, HEIGHT = 1200, 900


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    rgb = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    return rgb.reshape(height, width, 3).astype(float) / 255.0


def hues_of(pixels):
    """Hue in [0, 1) of saturated pixels; diffuse shading scales a colour, keeping it."""
    high, low = pixels.max(axis=1), pixels.min(axis=1)
    saturated = (high - low) > 0.25 * high
    r, g, b = pixels[saturated].T
    return (np.arctan2(np.sqrt(3) * (g - b), 2 * r - g - b) / (2 * np.pi)) % 1.0


class ScreenshotTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)

    def run_tool(self, *arguments, env=None):
        return subprocess.run([M3C, ATLAS, "-o", os.path.join(self.folder.name, "surface.vtp"),
                               "-q", *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              encoding="utf-8", env=env)

    def screenshot(self, name, *arguments):
        path = os.path.join(self.folder.name, name)
        result = self.run_tool("--screenshot", path, *arguments)
        self.assertEqual(result.returncode, 0, result.stderr)
        return read_png(path)

    def test_whole_surface_in_distinct_material_colours(self):
        picture = self.screenshot("whole.png")
        self.assertEqual(picture.shape, (HEIGHT, WIDTH, 3))
        background = picture[0, 0]
        covered = np.any(np.abs(picture - background) > 0.02, axis=2)
        self.assertGreater(covered.mean(), 0.1)
        border = np.concatenate([covered[0], covered[-1], covered[:, 0], covered[:, -1]])
        self.assertFalse(border.any(), "the camera frames the whole surface")
        hues = hues_of(picture[covered])
        counts = np.bincount((hues * 36).astype(int), minlength=36)
        self.assertGreaterEqual(np.count_nonzero(counts > 0.002 * covered.sum()), 10)

    def test_label_table_colours(self):
        labels = np.zeros((12, 12, 14), dtype=np.int16)
        labels[2:10, 2:10, 2:7] = 1
        labels[2:10, 2:10, 7:12] = 2
        image = vtkImageData()
        image.SetDimensions(14, 12, 12)
        image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(labels.ravel(), deep=True))
        source = os.path.join(self.folder.name, "boxes.vti")
        writer = vtkXMLImageDataWriter()
        writer.SetFileName(source)
        writer.SetInputData(image)
        self.assertEqual(writer.Write(), 1)
        with open(os.path.join(self.folder.name, "boxes.ctbl"), "w") as stream:
            stream.write("1 red 255 0 0 255\n2 blue 0 0 255 255\n")
        path = os.path.join(self.folder.name, "boxes.png")
        result = subprocess.run([M3C, source, "-o", os.path.join(self.folder.name, "boxes.vtp"),
                                 "-q", "--screenshot", path], stderr=subprocess.PIPE,
                                encoding="utf-8")
        self.assertEqual(result.returncode, 0, result.stderr)
        picture = read_png(path)
        covered = np.any(np.abs(picture - picture[0, 0]) > 0.02, axis=2)
        hues = hues_of(picture[covered])
        self.assertGreater(len(hues), 0.5 * covered.sum())  # shaded, still saturated
        red = np.count_nonzero((hues < 0.02) | (hues > 0.98))
        blue = np.count_nonzero(np.abs(hues - 2.0 / 3.0) < 0.02)
        self.assertGreater(red + blue, 0.98 * len(hues))
        self.assertGreater(min(red, blue), 0.1 * len(hues))

    def test_cut_away_shows_a_different_picture(self):
        whole = self.screenshot("whole.png")
        cut = self.screenshot("cut.png", "--cut-away")
        self.assertEqual(cut.shape, whole.shape)
        changed = np.any(np.abs(cut - whole) > 0.02, axis=2)
        self.assertGreater(changed.mean(), 0.02)

    def test_failures_leave_no_file(self):
        path = os.path.join(self.folder.name, "shot.png")
        no_display = {name: value for name, value in os.environ.items() if name != "DISPLAY"}
        for arguments, env, status in (
                (["--screenshot", path], no_display, 1),
                (["--screenshot", path[:-4] + ".jpg"], None, 2),
                (["--cut-away"], None, 2)):
            result = self.run_tool(*arguments, env=env)
            self.assertEqual(result.returncode, status, arguments)
            self.assertRegex(result.stderr, r"^m3c: error: [^\n]+\n$")
            self.assertEqual(os.listdir(self.folder.name), [], arguments)


if __name__ == "__main__":
    M3C = sys.argv.pop(1)
    unittest.main()
