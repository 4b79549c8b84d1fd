#!/usr/bin/python3
"""The bad-input matrix of the m3c command-line tool.

Usage: test_m3c_bad_input.py /path/to/m3c [unittest options]

Every degenerate, extreme or malformed input or option either gives a correct surface
(exit 0, nothing on stderr, every material closed) or a clear error: a non-zero exit,
exactly one stderr line starting "m3c: error:", and neither the output file nor a
temporary file left behind. Never a crash (signal) or a hang (timeout).
"""

import gzip
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import vtk
from vtk.util import numpy_support

M3C = None  # set from the command line in __main__

TEMP_MARKER = ".m3c-tmp-"
TIME_BOUND = 60  # seconds per run; every case here takes well under one


# ---- Images ------------------------------------------------------------------------------

def three_boxes(dtype, a, b, c, background=0, shape=(7, 8, 9)):
    """Two touching boxes (a, b) and a separate voxel (c) in `background`; (z, y, x)."""
    labels = np.full(shape, background, dtype=dtype)
    labels[1:4, 1:4, 1:4] = a
    labels[1:4, 1:4, 4:7] = b
    labels[5, 6, 6] = c
    return labels


def to_vtk_image(labels):
    image = vtk.vtkImageData()
    nz, ny, nx = labels.shape
    image.SetDimensions(nx, ny, nz)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(labels).ravel(), deep=True)
    scalars.SetName("labels")
    image.GetPointData().SetScalars(scalars)
    return image


def write_image(path, image):
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    assert writer.Write() == 1, path


def write_vti(path, labels):
    write_image(path, to_vtk_image(labels))


def write_nifti(path, labels, version=1):
    writer = vtk.vtkNIFTIImageWriter()
    writer.SetNIFTIVersion(version)
    writer.SetFileName(path)
    writer.SetInputData(to_vtk_image(labels))
    writer.Write()
    assert os.path.getsize(path) > 0, path


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def boundary_labels(surface):
    array = surface.GetCellData().GetArray("BoundaryLabels")
    values = numpy_support.vtk_to_numpy(array).reshape(-1, 2)
    return values, array.GetDataType()


# ---- Test cases --------------------------------------------------------------------------

class BadInputCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix="m3c-bad-input-")
        cls.inputs = os.path.join(cls.root, "inputs")
        os.mkdir(cls.inputs)
        cls.good = os.path.join(cls.inputs, "good.vti")
        write_vti(cls.good, three_boxes(np.uint8, 1, 2, 3))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def setUp(self):
        # A fresh directory per test, so "nothing left behind" is exact.
        self.out = tempfile.mkdtemp(dir=self.root, prefix=self._testMethodName + "-")

    def input_path(self, name):
        return os.path.join(self.inputs, self._testMethodName + "-" + name)

    def run_tool(self, *arguments):
        # A hang shows as TimeoutExpired, a crash as a negative return code.
        return subprocess.run([M3C, *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              encoding="utf-8", errors="replace", timeout=TIME_BOUND)

    def assert_no_temporaries(self, *directories):
        for directory in directories:
            leftovers = [n for n in os.listdir(directory) if TEMP_MARKER in n]
            self.assertEqual(leftovers, [], msg=f"temporary files left in {directory}")

    def fresh_directory(self):
        # One per run, so subtests cannot see each other's files.
        return tempfile.mkdtemp(dir=self.out)

    def assert_error(self, arguments, exit_code=None, output_name="out.vtp", mentions=None):
        """Runs with OUT replaced by a path in a fresh directory; checks the error."""
        directory = self.fresh_directory()
        output = os.path.join(directory, output_name)
        result = self.run_tool(*[output if a == "OUT" else a for a in arguments])
        self.assertGreater(result.returncode, 0, msg=f"exit {result.returncode}, "
                           f"stdout {result.stdout!r}, stderr {result.stderr!r}")
        if exit_code is not None:
            self.assertEqual(result.returncode, exit_code, msg=result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, msg=f"stderr: {result.stderr!r}")
        self.assertTrue(lines[0].startswith("m3c: error: "), msg=lines[0])
        self.assertGreater(len(lines[0]), len("m3c: error: ") + 5)
        self.assertEqual(result.stdout, "")
        if mentions:
            self.assertIn(mentions, lines[0])
        self.assertEqual(os.listdir(directory), [], msg=f"left behind after {lines[0]!r}")
        self.assert_no_temporaries(self.inputs)
        return lines[0]

    def assert_surface(self, source, *extra):
        """Meshes source into a .vtp with --stats; checks success and closedness."""
        directory = self.fresh_directory()
        output = os.path.join(directory, "out.vtp")
        stats = os.path.join(directory, "stats.json")
        result = self.run_tool(source, "-o", output, "--stats", stats, *extra)
        self.assertEqual(result.returncode, 0, msg=f"stderr: {result.stderr!r}")
        self.assertEqual(result.stderr, "")
        self.assertEqual(sorted(os.listdir(directory)), ["out.vtp", "stats.json"])
        with open(stats, encoding="utf-8") as stream:
            figures = json.load(stream)
        self.assertEqual(figures["closed_materials"], figures["material_count"])
        self.assertTrue(all(m["closed"] for m in figures["materials"]))
        return read_vtp(output), figures


class UnreadableInputs(BadInputCase):
    def test_empty_files(self):
        for extension in (".nii", ".nii.gz", ".vti", ".mha", ".mhd", ".nrrd"):
            with self.subTest(extension=extension):
                path = self.input_path("empty" + extension)
                open(path, "wb").close()
                self.assert_error([path, "-o", "OUT"], 1)

    def test_truncated_nifti(self):
        # Noise, so that the compressed stream is long enough to cut in several places.
        labels = np.random.default_rng(7).integers(0, 5, size=(20, 20, 20)).astype(np.int16)
        whole = self.input_path("whole.nii")
        write_nifti(whole, labels)
        with open(whole, "rb") as stream:
            data = stream.read()
        compressed = gzip.compress(data)
        self.assertGreater(len(compressed), 2000)
        cases = {
            # Compressed: cut inside the deflate stream, data or header missing.
            "cut-data.nii.gz": compressed[: len(compressed) // 2],
            "cut-early.nii.gz": compressed[:200],
            "cut-late.nii.gz": compressed[:-100],
            "header-only.nii.gz": gzip.compress(data[:352]),
            "half-data.nii.gz": gzip.compress(data[: len(data) // 2]),
            "cut-header.nii.gz": gzip.compress(data[:100]),
            # Uncompressed.
            "half-data.nii": data[: len(data) // 2],
            "header-only.nii": data[:352],
        }
        for name, content in cases.items():
            with self.subTest(input=name):
                path = self.input_path(name)
                with open(path, "wb") as stream:
                    stream.write(content)
                self.assert_error([path, "-o", "OUT"], 1)

    def test_corrupt_nifti_headers(self):
        # VTK 9.1's reader runs off its datatype table on an unknown datatype (SIGBUS or
        # SIGSEGV) and allocates what the dimensions announce before reading; m3c's reader
        # checks the header first (Filters/NiftiHeaderCheck.cxx). Fields patched into
        # valid files: (format, byte offset, struct format, value, what the error line
        # names).
        labels = three_boxes(np.int16, 1, 2, 3)
        originals = {}
        for version in (1, 2):
            path = self.input_path(f"valid-{version}.nii")
            write_nifti(path, labels, version)
            with open(path, "rb") as stream:
                originals[version] = stream.read()
            with self.subTest(valid=version):
                self.assert_surface(path)
        nan = float("nan")
        cases = {
            "unknown-datatype": (1, 70, "<h", 10280, "datatype 10280"),
            "float128": (1, 70, "<hh", (1536, 128), "datatype 1536"),
            "bitpix": (1, 72, "<h", 8, "bitpix"),
            "no-dimensions": (1, 40, "<h", 0, "dimensions"),
            "zero-size": (1, 44, "<h", 0, "dimension 2"),
            "negative-size": (1, 42, "<h", -5, "dimension 1"),
            "huge-size": (1, 42, "<hhh", (32767, 32767, 32767), "shorter"),
            "negative-vox-offset": (1, 108, "<f", -16.0, "vox_offset"),
            "nan-vox-offset": (1, 108, "<f", nan, "vox_offset"),
            "far-vox-offset": (1, 108, "<f", 1e9, "shorter"),
            "sizeof-hdr": (1, 0, "<i", 349, "sizeof_hdr"),
            "nifti2-unknown-datatype": (2, 12, "<h", 10280, "datatype 10280"),
            "nifti2-int64-size": (2, 24, "<q", 1 << 40, "dimension 1"),
            "nifti3-signature": (2, 6, "<c", b"3", "signature"),
        }
        inputs = {}
        for name, (version, offset, layout, value, mentions) in cases.items():
            data = bytearray(originals[version])
            struct.pack_into(layout, data, offset, *(value if isinstance(value, tuple) else (value,)))
            inputs[name + ".nii"] = (bytes(data), mentions)
        inputs["unknown-datatype.nii.gz"] = (gzip.compress(inputs["unknown-datatype.nii"][0]),
                                             "datatype 10280")
        # The fuzzer's find (its first byte picks the format).
        sample = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Fuzz",
                              "regressions", "FuzzImageReaders", "nifti-unknown-datatype-sigbus")
        with open(sample, "rb") as stream:
            inputs["fuzzed.nii"] = (stream.read()[1:], "datatype 10280")
        for name, (content, mentions) in inputs.items():
            with self.subTest(input=name):
                path = self.input_path(name)
                with open(path, "wb") as stream:
                    stream.write(content)
                self.assert_error([path, "-o", "OUT"], 1, mentions=mentions)

    def test_nrrd_headers_the_reader_crashes_on(self):
        # VTK 9.1's NRRD reader reads through a null stream unless the header leaves 2 or
        # 3 image axes of size >= 1, and misuses empty or patterned data file names; m3c
        # checks the header first (Filters/NrrdHeaderCheck.cxx).
        data = bytes(10 * 10 * 10)
        cases = {
            "no-fields": (b"", "without sizes"),
            "one-axis": (b"dimension: 1\nsizes: 1000\n", "1 axes"),
            # A first size of at most 9 is taken for vector components.
            "vector-and-one-axis": (b"dimension: 2\nsizes: 4 250\n", "1 axes"),
            "zero-size": (b"dimension: 3\nsizes: 10 0 10\n", "size below 1"),
            "sizes-before-dimension": (b"sizes: 10 10 10\ndimension: 3\n", "dimension"),
            "empty-data-file": (b"dimension: 3\nsizes: 10 10 10\ndata file: \n",
                                "empty data file"),
            "data-file-pattern": (b"dimension: 3\nsizes: 10 10 10\ndata file: %s%s 1 9 1\n",
                                  "several files"),
        }
        for name, (fields, mentions) in cases.items():
            with self.subTest(input=name):
                path = self.input_path(name + ".nrrd")
                with open(path, "wb") as stream:
                    stream.write(b"NRRD0004\ntype: uint8\nencoding: raw\n" + fields + b"\n" + data)
                self.assert_error([path, "-o", "OUT"], 1, mentions=mentions)

    def test_metaimage_headers_metaio_overflows_on(self):
        # MetaIO copies a field name of up to 500 characters into 255 bytes, reads
        # NDims values per array field into 255 slots and formats a data file name
        # pattern unchecked; m3c checks the header first
        # (Filters/MetaImageHeaderCheck.cxx).
        data = bytes(10 * 10 * 10)
        cases = {
            "long-name": (b"X" * 300 + b" = 1\nNDims = 3\n", b"LOCAL", "254 characters"),
            "many-dimensions": (b"NDims = 300\n", b"LOCAL", "NDims"),
            "data-file-pattern": (b"NDims = 3\n", b"slice%\x01.raw 1 10 1", "pattern"),
        }
        for name, (fields, data_file, mentions) in cases.items():
            with self.subTest(input=name):
                path = self.input_path(name + ".mha")
                with open(path, "wb") as stream:
                    stream.write(b"ObjectType = Image\n" + fields + b"DimSize = 10 10 10\n"
                                 b"ElementType = MET_UCHAR\nElementDataFile = " + data_file +
                                 b"\n" + data)
                self.assert_error([path, "-o", "OUT"], 1, mentions=mentions)

    def test_directory_as_input(self):
        for name in ("plain-directory", "looks-like.vti", "looks-like.nii.gz"):
            with self.subTest(name=name):
                path = self.input_path(name)
                os.mkdir(path)
                if name == "plain-directory":
                    # No known extension: a usage error or a read error, one line either way.
                    self.assert_error([path, "-o", "OUT"])
                else:
                    self.assert_error([path, "-o", "OUT"], 1, mentions="directory")


class NonLabelImages(BadInputCase):
    def test_vti_without_scalars(self):
        image = vtk.vtkImageData()
        image.SetDimensions(5, 5, 5)
        path = self.input_path("bare.vti")
        write_image(path, image)
        self.assert_error([path, "-o", "OUT"], 1)

    def test_vti_with_an_array_that_is_not_the_scalars(self):
        image = vtk.vtkImageData()
        image.SetDimensions(5, 5, 5)
        array = numpy_support.numpy_to_vtk(np.ones(125, dtype=np.uint8), deep=True)
        array.SetName("labels")
        image.GetPointData().AddArray(array)
        path = self.input_path("unmarked.vti")
        write_image(path, image)
        self.assert_error([path, "-o", "OUT"], 1)

    def test_vti_with_non_integral_float_labels(self):
        for dtype in (np.float32, np.float64):
            for bad in (0.5, 2.75, np.nan, np.inf, -np.inf, 1e20):
                with self.subTest(dtype=dtype.__name__, value=bad):
                    labels = three_boxes(dtype, 1, 2, 3)
                    labels[2, 2, 2] = bad
                    path = self.input_path(f"{dtype.__name__}-{bad}.vti")
                    write_vti(path, labels)
                    self.assert_error([path, "-o", "OUT"], 1)

    def test_vti_with_integral_float_labels(self):
        path = self.input_path("integral.vti")
        write_vti(path, three_boxes(np.float32, -3.0, 2.0, 1e6))
        surface, _ = self.assert_surface(path)
        values, _ = boundary_labels(surface)
        self.assertEqual(set(np.unique(values).tolist()), {-3.0, 0.0, 2.0, 1e6})

    def test_uint64_above_int64_max(self):
        for value in (2 ** 63, 2 ** 64 - 1):
            with self.subTest(value=value):
                path = self.input_path(f"u64-{value}.vti")
                write_vti(path, three_boxes(np.uint64, 1, value, 2))
                self.assert_error([path, "-o", "OUT"], 1)

    def test_degenerate_spacing(self):
        # Zero spacing collapses every triangle: no valid surface exists.
        for spacing in ((1.0, 0.0, 1.0), (0.0, 0.0, 0.0)):
            with self.subTest(spacing=spacing):
                image = to_vtk_image(three_boxes(np.uint8, 1, 2, 3))
                image.SetSpacing(*spacing)
                path = self.input_path("flat-%g-%g-%g.vti" % spacing)
                write_image(path, image)
                self.assert_error([path, "-o", "OUT"], 1)

    def test_background_outside_the_label_type(self):
        # uint8 labels, background -1: the surface must not label the background 255
        # (which is also a real label here) - a correct surface or an error.
        path = self.input_path("uint8.vti")
        write_vti(path, three_boxes(np.uint8, 255, 1, 0, background=0))
        directory = self.fresh_directory()
        output = os.path.join(directory, "out.vtp")
        result = self.run_tool(path, "-o", output, "--background", "-1")
        if result.returncode == 0:
            values, _ = boundary_labels(read_vtp(output))
            self.assertFalse(np.any(values[:, 0] == values[:, 1]),
                             msg="cells with the same label on both sides")
            self.assertIn(-1, set(values.ravel().tolist()))
        else:
            self.assertEqual(len(result.stderr.splitlines()), 1, msg=result.stderr)
            self.assertTrue(result.stderr.startswith("m3c: error: "))
            self.assertEqual(os.listdir(directory), [])

    def test_empty_image(self):
        image = vtk.vtkImageData()
        image.SetDimensions(0, 0, 0)
        image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(np.zeros(0, np.uint8)))
        path = self.input_path("nothing.vti")
        write_image(path, image)
        self.assert_error([path, "-o", "OUT"], 1)

    def test_single_point_and_line(self):
        for shape in ((1, 1, 1), (1, 1, 9), (9, 1, 1)):
            with self.subTest(shape=shape):
                path = self.input_path("x".join(map(str, shape)) + ".vti")
                write_vti(path, np.ones(shape, dtype=np.uint8))
                self.assert_error([path, "-o", "OUT"], 1)

    def test_all_background(self):
        path = self.input_path("zeros.vti")
        write_vti(path, np.zeros((5, 6, 7), dtype=np.uint8))
        self.assert_error([path, "-o", "OUT"], 1, mentions="background")


class IntensityImages(BadInputCase):
    """An MRI given instead of its segmentation: refused after the extractor's first pass,
    meshed with --allow-fragmented-labels."""

    T1 = "/usr/share/mricron/templates/ch2.nii.gz"

    def setUp(self):
        super().setUp()
        if not os.path.exists(self.T1):
            self.fail(f"{self.T1} is missing: install Debian's mricron-data")

    def test_t1_template_is_refused(self):
        line = self.assert_error([self.T1, "-o", "OUT"], 1,
                                 mentions="--allow-fragmented-labels")
        self.assertIn("249 distinct labels", line)
        self.assertIn("83759441 triangles", line)
        self.assertIn("per cube the surface crosses", line)

    def test_block_of_the_template_is_meshed_when_allowed(self):
        reader = vtk.vtkNIFTIImageReader()
        reader.SetFileName(self.T1)
        reader.Update()
        nx, ny, nz = reader.GetOutput().GetDimensions()
        t1 = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
        block = t1.reshape(nz, ny, nx)[74:106, 92:124, 74:106]  # 32^3 inside the head
        path = self.input_path("t1-block.vti")
        write_vti(path, block)
        self.assert_error([path, "-o", "OUT"], 1, mentions="--allow-fragmented-labels")
        _, figures = self.assert_surface(path, "--quiet", "--allow-fragmented-labels")
        self.assertEqual(figures["material_count"], len(set(block.ravel().tolist()) - {0}))


class ExtremeButValidImages(BadInputCase):
    def test_one_material_fills_the_volume(self):
        path = self.input_path("full.vti")
        write_vti(path, np.full((5, 6, 7), 3, dtype=np.uint8))
        surface, figures = self.assert_surface(path)
        self.assertEqual([m["label"] for m in figures["materials"]], [3])
        # The box's edges and corners are chamfered (marching cubes), so a little less
        # than the 5 x 6 x 7 voxel volume.
        volume = figures["materials"][0]["volume"]
        self.assertLess(volume, 5 * 6 * 7)
        self.assertGreater(volume, 0.9 * 5 * 6 * 7)
        self.assertEqual(surface.GetNumberOfPolys(), surface.GetNumberOfCells())

    def test_one_slice_along_each_axis(self):
        for flat in range(3):
            with self.subTest(flat_axis=flat):
                shape = [9, 10, 11]  # (z, y, x)
                shape[2 - flat] = 1
                labels = np.zeros(shape, dtype=np.uint8)
                # Overlapping squares in the plane; the flat axis takes its one index.
                first = [slice(1, 5)] * 3
                second = [slice(3, 7)] * 3
                first[2 - flat] = second[2 - flat] = slice(None)
                labels[tuple(first)] = 1
                labels[tuple(second)] = 2
                path = self.input_path(f"slice-{flat}.vti")
                write_vti(path, labels)
                surface, figures = self.assert_surface(path)
                self.assertEqual(figures["image_dimension"], 2)
                self.assertEqual(surface.GetNumberOfLines(), surface.GetNumberOfCells())
                self.assertGreater(surface.GetNumberOfLines(), 0)
                self.assertEqual(sorted(m["label"] for m in figures["materials"]), [1, 2])

    def test_64_bit_extremes_are_kept_exactly(self):
        low, high = -(2 ** 63) + 1, 2 ** 63 - 1
        cases = [(np.int64, low, high), (np.uint64, 2 ** 63 - 2, high)]
        for dtype, a, b in cases:
            with self.subTest(dtype=dtype.__name__):
                path = self.input_path(f"{dtype.__name__}.vti")
                write_vti(path, three_boxes(dtype, a, b, 1))
                surface, figures = self.assert_surface(path)
                values, _ = boundary_labels(surface)
                # Compare as Python integers: float64 cannot tell these values apart.
                found = {int(v) for v in values.ravel()}
                self.assertEqual(found, {0, 1, a, b})
                self.assertEqual(sorted(m["label"] for m in figures["materials"]),
                                 sorted([1, a, b]))

    def test_negative_labels_and_background(self):
        path = self.input_path("negative.vti")
        write_vti(path, three_boxes(np.int16, -5, 0, 7, background=-1))
        surface, figures = self.assert_surface(path, "--background", "-1")
        values, _ = boundary_labels(surface)
        self.assertEqual(set(values.ravel().tolist()), {-5, -1, 0, 7})
        # The background is always component 1.
        self.assertFalse(np.any(values[:, 0] == -1))
        self.assertTrue(np.any(values[:, 1] == -1))

    def test_background_not_in_the_image(self):
        labels = np.ones((4, 5, 6), dtype=np.uint8)
        labels[:, :, 3:] = 2
        path = self.input_path("no-zero.vti")
        write_vti(path, labels)
        _, figures = self.assert_surface(path)
        self.assertEqual(sorted(m["label"] for m in figures["materials"]), [1, 2])
        _, figures = self.assert_surface(path, "--background", "42")
        self.assertEqual(sorted(m["label"] for m in figures["materials"]), [1, 2])

    def test_many_labels(self):
        for n, distinct in ((20, 384), (30, 10000)):
            with self.subTest(labels=distinct):
                index = np.arange(n ** 3, dtype=np.int64)
                labels = ((index * 7919) % distinct + 1).astype(np.int32).reshape(n, n, n)
                path = self.input_path(f"confetti-{distinct}.vti")
                write_vti(path, labels)
                # Confetti is fragmented on purpose.
                _, figures = self.assert_surface(path, "--quiet", "--allow-fragmented-labels")
                self.assertEqual(figures["material_count"], distinct)

    def test_label_lists_naming_absent_labels(self):
        # Priority: absent labels change nothing.
        surface, figures = self.assert_surface(self.good, "--priority", "99,-4,2")
        self.assertEqual(sorted(m["label"] for m in figures["materials"]), [1, 2, 3])
        # Selection: a present label among absent ones is meshed, and the absent are named.
        output = os.path.join(self.fresh_directory(), "selected.vtp")
        result = self.run_tool(self.good, "-o", output, "--labels", "7,2")
        self.assertEqual(result.returncode, 0, msg=result.stderr)
        self.assertIn("missing", result.stdout)
        self.assertIn("7", result.stdout)
        values, _ = boundary_labels(read_vtp(output))
        self.assertEqual(set(values.ravel().tolist()), {0, 2})
        os.remove(output)
        # Only absent labels: nothing to mesh, an error naming them.
        self.assert_error([self.good, "-o", "OUT", "--labels", "7,8"], 1, mentions="7")


class BadOutputs(BadInputCase):
    def test_output_in_a_missing_directory(self):
        output = os.path.join(self.out, "missing", "out.vtp")
        result = self.run_tool(self.good, "-o", output)
        self.assertEqual(result.returncode, 1, msg=result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, msg=result.stderr)
        self.assertTrue(lines[0].startswith("m3c: error: "))
        self.assertEqual(os.listdir(self.out), [])

    def test_output_is_a_directory(self):
        for name in ("taken.vtp", "taken.stl"):
            with self.subTest(output=name):
                directory = os.path.join(self.out, name)
                os.mkdir(directory)
                result = self.run_tool(self.good, "-o", directory)
                self.assertEqual(result.returncode, 1, msg=result.stderr)
                lines = result.stderr.splitlines()
                self.assertEqual(len(lines), 1, msg=result.stderr)
                self.assertTrue(lines[0].startswith("m3c: error: "))
                self.assertIn("directory", lines[0])
                self.assertEqual(os.listdir(directory), [])
                self.assertEqual(os.listdir(self.out), [name])
                os.rmdir(directory)

    def test_stats_is_a_directory(self):
        directory = os.path.join(self.out, "stats.json")
        os.mkdir(directory)
        result = self.run_tool(self.good, "-o", os.path.join(self.out, "out.vtp"),
                               "--stats", directory)
        self.assertEqual(result.returncode, 1, msg=result.stderr)
        self.assertEqual(len(result.stderr.splitlines()), 1, msg=result.stderr)
        self.assertEqual(os.listdir(self.out), ["stats.json"])
        self.assertEqual(os.listdir(directory), [])

    def test_output_with_a_trailing_slash(self):
        self.assert_error([self.good, "-o", os.path.join(self.out, "out.vtp") + "/"])


class BadOptions(BadInputCase):
    def test_usage_errors(self):
        cases = [
            ["--frobnicate"],
            ["-x"],
            ["--threads", "-1"],
            ["--threads=-1"],
            ["--threads", "1e3"],
            ["--labels", "junk"],
            ["--labels", "1,x"],
            ["--labels", "1;2"],
            ["--labels", "1 2"],
            ["--labels", " 1"],
            ["--labels", "0x10"],
            ["--labels", "2.0"],
            ["--labels", ""],
            ["--labels", "99999999999999999999"],
            ["--priority", "1,,2"],
            ["--priority", ",1"],
            ["--priority", "1,"],
            ["--priority", ","],
            ["--background", "abc"],
            ["--background", ""],
            ["--background", "1.5"],
            ["--background", "--threads"],
        ]
        for extra in cases:
            with self.subTest(arguments=extra):
                self.assert_error([self.good, "-o", "OUT", *extra], 2)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_m3c_bad_input.py /path/to/m3c [unittest options]")
    M3C = os.path.abspath(sys.argv[1])
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
