#!/usr/bin/python3
"""End-to-end tests of the m3c command-line tool.

Usage: test_m3c.py /path/to/m3c [unittest options]

Builds small label images with numpy and VTK, runs the tool on them and checks the
output contract: formats, --stats figures, label selection, quiet mode, and that every
failure gives one "m3c: error:" line, a non-zero exit status and no file left behind.
"""

import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import vtk
from vtk.util import numpy_support

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from mesh_checks import open_edges_by_material  # noqa: E402 (an independent closure check)

M3C = None  # set from the command line in __main__

JHU_ATLAS = "/usr/share/mricron/templates/JHU-WhiteMatter-labels-2mm.nii.gz"
TEMP_MARKER = ".m3c-tmp-"


# ---- Images ------------------------------------------------------------------------------

def two_spheres(shape=(20, 22, 26)):
    """Labels 1 and 2: two overlapping balls (a three-material junction), label 3: a
    separate small box. Array axes are (z, y, x), VTK's x runs fastest."""
    z, y, x = np.indices(shape)
    labels = np.zeros(shape, dtype=np.uint8)
    labels[(x - 8) ** 2 + (y - 11) ** 2 + (z - 10) ** 2 <= 25] = 1
    labels[(x - 15) ** 2 + (y - 11) ** 2 + (z - 10) ** 2 <= 25] = 2
    labels[2:5, 2:5, 20:24] = 3
    return labels


def separate_spheres(shape=(16, 16, 28)):
    """Two balls that touch nothing but the background."""
    z, y, x = np.indices(shape)
    labels = np.zeros(shape, dtype=np.int16)
    labels[(x - 7) ** 2 + (y - 8) ** 2 + (z - 8) ** 2 <= 16] = 5
    labels[(x - 20) ** 2 + (y - 8) ** 2 + (z - 8) ** 2 <= 16] = 9
    return labels


def to_vtk_image(labels, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0)):
    image = vtk.vtkImageData()
    nz, ny, nx = labels.shape
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(labels).ravel(), deep=True)
    scalars.SetName("labels")
    image.GetPointData().SetScalars(scalars)
    return image


def write_vti(path, labels, **kwargs):
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(to_vtk_image(labels, **kwargs))
    assert writer.Write() == 1


def write_mha(path, labels, **kwargs):
    writer = vtk.vtkMetaImageWriter()
    writer.SetFileName(path)
    writer.SetCompression(False)
    writer.SetInputData(to_vtk_image(labels, **kwargs))
    writer.Write()


def write_nifti(path, labels, **kwargs):
    writer = vtk.vtkNIFTIImageWriter()
    writer.SetFileName(path)
    writer.SetInputData(to_vtk_image(labels, **kwargs))
    writer.Write()


def write_nrrd(path, labels, spacing=(1.0, 1.0, 1.0)):
    nrrd_types = {np.uint8: "uint8", np.int16: "int16", np.int32: "int32"}
    nz, ny, nx = labels.shape
    header = (
        "NRRD0004\n"
        f"type: {nrrd_types[labels.dtype.type]}\n"
        "dimension: 3\n"
        f"sizes: {nx} {ny} {nz}\n"
        f"spacings: {spacing[0]} {spacing[1]} {spacing[2]}\n"
        "encoding: raw\n"
        "endian: little\n"
        "\n"
    )
    with open(path, "wb") as stream:
        stream.write(header.encode("ascii"))
        stream.write(np.ascontiguousarray(labels).astype(labels.dtype.newbyteorder("<")).tobytes())


# ---- Surfaces ----------------------------------------------------------------------------

def read_surface(path):
    readers = {
        ".vtp": vtk.vtkXMLPolyDataReader,
        ".vtk": vtk.vtkPolyDataReader,
        ".ply": vtk.vtkPLYReader,
        ".stl": vtk.vtkSTLReader,
        ".obj": vtk.vtkOBJReader,
    }
    reader = readers[os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def boundary_labels(surface):
    array = surface.GetCellData().GetArray("BoundaryLabels")
    return numpy_support.vtk_to_numpy(array).reshape(-1, 2).astype(np.int64)


# ---- Test cases --------------------------------------------------------------------------

class ToolTestCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix="m3c-test-")
        cls.inputs = os.path.join(cls.root, "inputs")
        os.mkdir(cls.inputs)
        cls.labels = two_spheres()
        cls.vti = os.path.join(cls.inputs, "spheres.vti")
        write_vti(cls.vti, cls.labels, spacing=(0.5, 0.75, 1.25), origin=(10.0, -3.0, 2.0))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def setUp(self):
        # A fresh directory per test, so "nothing left behind" can be checked exactly.
        self.out = tempfile.mkdtemp(dir=self.root, prefix=self._testMethodName + "-")

    def run_tool(self, *arguments):
        # UTF-8 explicitly: ctest may run with an ASCII locale.
        return subprocess.run([M3C, *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              encoding="utf-8", errors="replace", timeout=600)

    def assert_success(self, result):
        self.assertEqual(result.returncode, 0, msg=f"stderr: {result.stderr!r}")
        self.assertEqual(result.stderr, "", msg="no stderr output on success off a terminal")

    def assert_no_temporaries(self, directory):
        leftovers = [name for name in os.listdir(directory) if TEMP_MARKER in name]
        self.assertEqual(leftovers, [], msg=f"temporary files left in {directory}")

    def assert_single_error(self, result, exit_code=None):
        self.assertNotEqual(result.returncode, 0)
        if exit_code is not None:
            self.assertEqual(result.returncode, exit_code, msg=result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, msg=f"stderr: {result.stderr!r}")
        self.assertTrue(lines[0].startswith("m3c: error: "), msg=lines[0])
        self.assertGreater(len(lines[0]), len("m3c: error: ") + 5)
        self.assertEqual(result.stdout, "")
        return lines[0]

    def mesh(self, source, name="out.vtp", *extra):
        output = os.path.join(self.out, name)
        stats = os.path.join(self.out, name + ".json")
        result = self.run_tool(source, "-o", output, "--stats", stats, *extra)
        self.assert_success(result)
        with open(stats, encoding="utf-8") as stream:
            figures = json.load(stream)
        self.assert_no_temporaries(self.out)
        return output, figures, result


class InputFormats(ToolTestCase):
    def test_each_input_format_reads(self):
        write_mha(os.path.join(self.inputs, "spheres.mha"), self.labels)
        write_nifti(os.path.join(self.inputs, "spheres.nii.gz"), self.labels)
        write_nifti(os.path.join(self.inputs, "spheres.nii"), self.labels)
        write_nrrd(os.path.join(self.inputs, "spheres.nrrd"), self.labels)
        reference = None
        for name in ("spheres.vti", "spheres.mha", "spheres.nii.gz", "spheres.nii",
                     "spheres.nrrd"):
            with self.subTest(input=name):
                output, figures, _ = self.mesh(os.path.join(self.inputs, name),
                                               name.replace(".", "_") + ".vtp")
                nz, ny, nx = self.labels.shape
                self.assertEqual(figures["dimensions"], [nx, ny, nz])
                self.assertGreater(figures["triangles"], 0)
                # The same labels give the same mesh whatever the container.
                if reference is None:
                    reference = figures["triangles"]
                self.assertEqual(figures["triangles"], reference)
                self.assertEqual(read_surface(output).GetNumberOfCells(), reference)

    def test_metaimage_with_detached_data(self):
        path = os.path.join(self.inputs, "detached.mhd")
        write_mha(path, self.labels)
        output, figures, _ = self.mesh(path)
        self.assertEqual(len(figures["materials"]), 3)

    def test_signed_and_wide_label_types(self):
        for dtype in (np.int16, np.int32, np.int64, np.uint16, np.float32):
            with self.subTest(dtype=dtype.__name__):
                path = os.path.join(self.inputs, f"typed_{dtype.__name__}.vti")
                write_vti(path, self.labels.astype(dtype))
                _, figures, _ = self.mesh(path, f"typed_{dtype.__name__}.vtp")
                self.assertEqual([m["label"] for m in figures["materials"]], [1, 2, 3])


class OutputFormats(ToolTestCase):
    def test_each_output_format_writes(self):
        _, reference, _ = self.mesh(self.vti, "reference.vtp")
        for extension in (".vtp", ".vtk", ".ply", ".stl", ".obj"):
            with self.subTest(output=extension):
                output = os.path.join(self.out, "surface" + extension)
                result = self.run_tool(self.vti, "-o", output, "--quiet")
                self.assert_success(result)
                self.assertEqual(result.stdout, "")
                surface = read_surface(output)
                self.assertGreater(surface.GetNumberOfCells(), 0)
                self.assertEqual(surface.GetNumberOfPolys(), reference["triangles"])
                self.assert_no_temporaries(self.out)

    def test_vtp_and_vtk_keep_boundary_labels(self):
        for extension in (".vtp", ".vtk"):
            with self.subTest(output=extension):
                output = os.path.join(self.out, "labels" + extension)
                self.assert_success(self.run_tool(self.vti, "-o", output, "-q"))
                surface = read_surface(output)
                pairs = boundary_labels(surface)
                self.assertEqual(len(pairs), surface.GetNumberOfCells())
                self.assertEqual(set(np.unique(pairs)), {0, 1, 2, 3})
                self.assertIsNotNone(surface.GetPointData().GetArray("NodeType"))

    def test_output_is_replaced(self):
        output = os.path.join(self.out, "again.vtp")
        with open(output, "w") as stream:
            stream.write("old contents")
        self.assert_success(self.run_tool(self.vti, "-o", output, "-q"))
        self.assertGreater(read_surface(output).GetNumberOfCells(), 0)
        self.assertEqual(sorted(os.listdir(self.out)), ["again.vtp"])

    def test_output_in_current_directory(self):
        result = subprocess.run([M3C, self.vti, "-o", "plain.stl", "-q"], cwd=self.out,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                encoding="utf-8", errors="replace", timeout=600)
        self.assert_success(result)
        self.assertEqual(sorted(os.listdir(self.out)), ["plain.stl"])


class Statistics(ToolTestCase):
    def test_stats_figures(self):
        output, figures, _ = self.mesh(self.vti)
        nz, ny, nx = self.labels.shape
        self.assertEqual(figures["input"], self.vti)
        self.assertEqual(figures["dimensions"], [nx, ny, nz])
        self.assertEqual(figures["spacing"], [0.5, 0.75, 1.25])
        self.assertEqual(figures["background"], 0)
        surface = read_surface(output)
        self.assertEqual(figures["triangles"], surface.GetNumberOfCells())
        self.assertEqual(figures["points"], surface.GetNumberOfPoints())

        materials = figures["materials"]
        self.assertEqual([m["label"] for m in materials], [1, 2, 3])
        self.assertEqual(figures["material_count"], 3)
        # A triangle between two materials bounds both, so it counts for each of them.
        pairs = boundary_labels(surface)
        shared = int(np.count_nonzero((pairs[:, 0] != 0) & (pairs[:, 1] != 0)))
        self.assertGreater(shared, 0)
        self.assertEqual(sum(m["triangles"] for m in materials), figures["triangles"] + shared)

        voxel_volume = 0.5 * 0.75 * 1.25
        for material in materials:
            label = material["label"]
            voxels = int(np.count_nonzero(self.labels == label))
            self.assertEqual(material["voxels"], voxels)
            self.assertAlmostEqual(material["voxel_volume"], voxels * voxel_volume, places=6)
            self.assertTrue(material["closed"], msg=f"label {label}")
            self.assertEqual(material["unmatched_edges"], 0)
            self.assertGreater(material["area"], 0.0)
            # Mid-edge nodes bound about the voxels' volume.
            self.assertGreater(material["volume"], 0.0)
            self.assertLess(abs(material["volume"] - material["voxel_volume"]),
                            0.35 * material["voxel_volume"], msg=f"label {label}")
            self.assertEqual(material["triangles"],
                             int(np.count_nonzero((pairs == label).any(axis=1))))
        self.assertEqual(figures["closed_materials"], 3)
        for key in ("read", "mesh", "write"):
            self.assertGreaterEqual(figures["seconds"][key], 0.0)

    def test_separate_materials_sum_to_total(self):
        path = os.path.join(self.inputs, "separate.vti")
        write_vti(path, separate_spheres())
        _, figures, _ = self.mesh(path)
        self.assertEqual([m["label"] for m in figures["materials"]], [5, 9])
        self.assertEqual(sum(m["triangles"] for m in figures["materials"]),
                         figures["triangles"])
        self.assertTrue(all(m["closed"] for m in figures["materials"]))

    def test_names_are_escaped(self):
        odd = os.path.join(self.inputs, 'we"ird \\ näme\t.vti')
        shutil.copy(self.vti, odd)
        _, figures, _ = self.mesh(odd, 'out "quoted".vtp')
        self.assertEqual(figures["input"], odd)
        self.assertTrue(figures["output"].endswith('out "quoted".vtp'))

    def test_stats_alone(self):
        _, with_surface, _ = self.mesh(self.vti, "with-surface.vtp")
        stats = os.path.join(self.out, "alone.json")
        result = self.run_tool(self.vti, "--stats", stats)
        self.assert_success(result)
        with open(stats, encoding="utf-8") as stream:
            figures = json.load(stream)
        self.assertIsNone(figures["output"])
        self.assertEqual(figures["materials"], with_surface["materials"])
        self.assertEqual(sorted(os.listdir(self.out)),
                         ["alone.json", "with-surface.vtp", "with-surface.vtp.json"])

    def test_summary(self):
        output = os.path.join(self.out, "summary.vtp")
        result = self.run_tool(self.vti, "-o", output)
        self.assert_success(result)
        text = result.stdout
        self.assertIn("26 x 22 x 20", text)
        self.assertIn("triangles", text)
        self.assertIn("3 of 3 materials", text)
        for word in ("read", "mesh", "write"):
            self.assertIn(word, text)

    def test_two_dimensional_image(self):
        labels = self.labels[10:11].copy()  # one z slice: a 2D image
        path = os.path.join(self.inputs, "slice.vti")
        write_vti(path, labels)
        output, figures, result = self.mesh(path, "slice.vtp")
        self.assertIn("segments", result.stdout)
        self.assertEqual(figures["image_dimension"], 2)
        surface = read_surface(output)
        self.assertEqual(surface.GetNumberOfPolys(), 0)
        self.assertEqual(surface.GetNumberOfLines(), figures["segments"])
        for material in figures["materials"]:
            self.assertTrue(material["closed"], msg=str(material))
            self.assertEqual(material["voxels"], int(np.count_nonzero(labels == material["label"])))
            self.assertGreater(material["area"], 0.0)
        for extension in (".vtk", ".obj"):
            output = os.path.join(self.out, "slice" + extension)
            self.assert_success(self.run_tool(path, "-o", output, "-q"))
            self.assertEqual(read_surface(output).GetNumberOfLines(), figures["segments"])


class Options(ToolTestCase):
    def test_labels_restrict_materials(self):
        output, figures, _ = self.mesh(self.vti, "only2.vtp", "--labels", "2")
        self.assertEqual([m["label"] for m in figures["materials"]], [2])
        self.assertEqual(set(np.unique(boundary_labels(read_surface(output)))), {0, 2})
        self.assertTrue(figures["materials"][0]["closed"])

        output, figures, _ = self.mesh(self.vti, "only13.vtp", "--labels=3,1")
        self.assertEqual([m["label"] for m in figures["materials"]], [1, 3])

    def test_background_and_priority(self):
        _, figures, _ = self.mesh(self.vti, "bg.vtp", "--background", "3")
        self.assertEqual(figures["background"], 3)
        self.assertEqual([m["label"] for m in figures["materials"]], [0, 1, 2])
        self.assertTrue(all(m["closed"] for m in figures["materials"]))
        _, figures, _ = self.mesh(self.vti, "prio.vtp", "--priority", "2,1")
        self.assertTrue(all(m["closed"] for m in figures["materials"]))

    def test_thread_count_does_not_change_output(self):
        meshes = []
        for threads in ("1", "0", "3"):
            output = os.path.join(self.out, f"threads{threads}.vtp")
            self.assert_success(self.run_tool(self.vti, "-o", output, "--threads", threads, "-q"))
            surface = read_surface(output)
            meshes.append((numpy_support.vtk_to_numpy(surface.GetPoints().GetData()),
                           numpy_support.vtk_to_numpy(surface.GetPolys().GetConnectivityArray()),
                           boundary_labels(surface)))
        for other in meshes[1:]:
            for reference_array, array in zip(meshes[0], other):
                np.testing.assert_array_equal(reference_array, array)

    def test_quiet_prints_nothing(self):
        output = os.path.join(self.out, "quiet.vtp")
        result = self.run_tool(self.vti, "-o", output, "--quiet",
                               "--stats", os.path.join(self.out, "quiet.json"))
        self.assert_success(result)
        self.assertEqual(result.stdout, "")
        self.assertTrue(os.path.exists(output))

    def test_help_and_version(self):
        result = self.run_tool("--help")
        self.assert_success(result)
        self.assertIn("usage: m3c INPUT -o OUTPUT", result.stdout)
        result = self.run_tool("--version")
        self.assert_success(result)
        self.assertTrue(result.stdout.startswith("m3c "))


class Errors(ToolTestCase):
    def check_error(self, arguments, exit_code=None, expect_in_message=None, output_name="out.vtp"):
        output = os.path.join(self.out, output_name)
        result = self.run_tool(*[output if a == "OUT" else a for a in arguments])
        line = self.assert_single_error(result, exit_code)
        if expect_in_message:
            self.assertIn(expect_in_message, line)
        self.assertEqual(os.listdir(self.out), [], msg=f"left behind after {line!r}")
        return line

    def corrupt(self, name, data):
        path = os.path.join(self.out, "..", "corrupt-" + name)
        with open(path, "wb") as stream:
            stream.write(data)
        return os.path.abspath(path)

    def test_missing_input(self):
        self.check_error([os.path.join(self.inputs, "missing.nii.gz"), "-o", "OUT"], 1,
                         "missing.nii.gz")

    def test_corrupt_images(self):
        garbage = bytes(range(256)) * 40
        cases = {
            "garbage.nii.gz": garbage,
            "garbage.nii": garbage,
            "garbage.vti": b"<VTKFile type='ImageData'><broken",
            "garbage.mha": b"ObjectType = Image\nNDims = 3\nDimSize = 10 10 10\n"
                           b"ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + b"\x01" * 17,
            "garbage.nrrd": b"NRRD0004\ntype: banana\n\n" + garbage,
            "empty.vti": b"",
        }
        with open(self.vti, "rb") as stream:
            cases["truncated.vti"] = stream.read()[:-400]
        for name, data in cases.items():
            with self.subTest(input=name):
                self.check_error([self.corrupt(name, data), "-o", "OUT"], 1)

    def test_unknown_extensions(self):
        self.check_error([self.vti, "-o", "OUT"], 2, ".xyz", output_name="out.xyz")
        self.check_error([self.vti, "-o", "OUT"], 2, output_name="noextension")
        png = os.path.join(self.inputs, "image.png")
        shutil.copy(self.vti, png)
        self.check_error([png, "-o", "OUT"], 2, "image.png")

    def test_non_label_image(self):
        path = os.path.join(self.inputs, "float.vti")
        write_vti(path, self.labels.astype(np.float32) * 0.5)
        self.check_error([path, "-o", "OUT"], 1)

    def test_multi_component_image(self):
        path = os.path.join(self.inputs, "rgb.vti")
        image = to_vtk_image(self.labels)
        rgb = np.repeat(self.labels.ravel()[:, None], 3, axis=1)
        image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(rgb, deep=True))
        writer = vtk.vtkXMLImageDataWriter()
        writer.SetFileName(path)
        writer.SetInputData(image)
        writer.Write()
        self.check_error([path, "-o", "OUT"], 1)

    def test_nothing_to_mesh(self):
        path = os.path.join(self.inputs, "empty_labels.vti")
        write_vti(path, np.zeros((4, 5, 6), dtype=np.uint8))
        self.check_error([path, "-o", "OUT"], 1)
        self.check_error([self.vti, "-o", "OUT", "--labels", "7"], 1, "7")

    def test_usage_errors(self):
        cases = [
            [self.vti, "-o", "OUT", "--frobnicate"],
            [self.vti, "-o", "OUT", "--labels", "1,x"],
            [self.vti, "-o", "OUT", "--labels", "1,,2"],
            [self.vti, "-o", "OUT", "--labels", "1.5"],
            [self.vti, "-o", "OUT", "--priority", ""],
            [self.vti, "-o", "OUT", "--threads", "-1"],
            [self.vti, "-o", "OUT", "--threads", "two"],
            [self.vti, "-o", "OUT", "--background", "abc"],
            [self.vti, "-o", "OUT", "--background", "99999999999999999999999"],
            [self.vti, "-o", "OUT", "--threads"],
            [self.vti, "-o", "OUT", "--quiet=yes"],
            [self.vti, "-o", "OUT", "--labels", "0"],
            [self.vti, "-o", "OUT", "--smooth-iterations", "-1"],
            [self.vti, "-o", "OUT", "--smooth-iterations", "ten"],
            [self.vti, "-o", "OUT", "--smooth-method", "gaussian"],
            [self.vti, "-o", "OUT", "--relaxation", "0"],
            [self.vti, "-o", "OUT", "--relaxation", "1.5"],
            [self.vti, "-o", "OUT", "--pass-band", "2"],
            [self.vti, "-o", "OUT", "--pass-band", "nan"],
            [self.vti, "-o", "OUT", "--smooth-constraint", "-1"],
            [self.vti, "-o", "OUT", "--smooth-constraint", "far"],
            [self.vti, "OUT"],
            [self.vti],
            ["-o", "OUT"],
            [],
        ]
        for arguments in cases:
            with self.subTest(arguments=arguments):
                self.check_error(arguments, 2)

    def test_unwritable_output(self):
        for output in ("/nonexistent-m3c-dir/out.vtp", "/etc/passwd/out.vtp"):
            with self.subTest(output=output):
                result = self.run_tool(self.vti, "-o", output)
                self.assert_single_error(result, 1)
                self.assertFalse(os.path.exists(output))
        # An existing directory in the output's place.
        directory = os.path.join(self.out, "taken.vtp")
        os.mkdir(directory)
        result = self.run_tool(self.vti, "-o", directory)
        self.assert_single_error(result, 1)
        self.assertEqual(os.listdir(self.out), ["taken.vtp"])
        self.assertEqual(os.listdir(directory), [])

    def test_unwritable_stats(self):
        self.check_error([self.vti, "-o", "OUT", "--stats", "/nonexistent-m3c-dir/s.json"], 1,
                         "s.json")

    def test_failed_write_leaves_nothing(self):
        # A file size limit makes writes fail (EFBIG) like a full disk, without root.
        path = os.path.join(self.inputs, "large.vti")
        write_vti(path, two_spheres((60, 64, 70)))
        limit = 4096

        def limit_file_size():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

        for extension in (".vtp", ".vtk", ".ply", ".stl", ".obj"):
            with self.subTest(output=extension):
                output = os.path.join(self.out, "big" + extension)
                result = subprocess.run([M3C, path, "-o", output], stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, encoding="utf-8",
                                        errors="replace", timeout=600,
                                        preexec_fn=limit_file_size)
                self.assert_single_error(result, 1)
                self.assertEqual(os.listdir(self.out), [])
        # Without the limit the same run works, so the limit was what failed.
        self.assert_success(self.run_tool(path, "-o", os.path.join(self.out, "big.vtp"), "-q"))
        self.assertGreater(os.path.getsize(os.path.join(self.out, "big.vtp")), limit)

    def test_two_dimensional_to_stl(self):
        path = os.path.join(self.inputs, "slice2.vti")
        write_vti(path, self.labels[10:11].copy())
        self.check_error([path, "-o", "OUT"], 1, output_name="slice.stl")

    def test_failure_keeps_existing_output(self):
        path = os.path.join(self.inputs, "float2.vti")
        write_vti(path, self.labels.astype(np.float32) + 0.25)
        output = os.path.join(self.out, "keep.vtp")
        stats = os.path.join(self.out, "keep.json")
        for name in (output, stats):
            with open(name, "w") as stream:
                stream.write("previous")
        result = self.run_tool(path, "-o", output, "--stats", stats)
        self.assert_single_error(result, 1)
        for name in (output, stats):
            with open(name) as stream:
                self.assertEqual(stream.read(), "previous")
        self.assertEqual(sorted(os.listdir(self.out)), ["keep.json", "keep.vtp"])


class Smoothing(ToolTestCase):
    def test_smoothing_moves_points_and_keeps_every_material_closed(self):
        raw, raw_figures, _ = self.mesh(self.vti, "raw.vtp")
        for method in ("windowed-sinc", "laplacian"):
            with self.subTest(method=method):
                smoothed, figures, _ = self.mesh(self.vti, method + ".vtp", "--smooth-iterations",
                                                 "20", "--smooth-method", method)
                self.assertEqual(figures["closed_materials"], 3)
                self.assertEqual(figures["triangles"], raw_figures["triangles"])
                before = read_surface(raw)
                after = read_surface(smoothed)
                self.assertEqual(boundary_labels(after).tolist(), boundary_labels(before).tolist())
                moved = 0
                limit = 0.5 * min(0.5, 0.75, 1.25)
                for p in range(before.GetNumberOfPoints()):
                    a = np.array(before.GetPoint(p))
                    b = np.array(after.GetPoint(p))
                    self.assertLessEqual(np.linalg.norm(a - b), limit + 1e-5)  # float output
                    moved += np.linalg.norm(a - b) > 1e-6
                self.assertGreater(moved, before.GetNumberOfPoints() // 4)
        # An explicit bound; none at all.
        tight, _, _ = self.mesh(self.vti, "tight.vtp", "--smooth-iterations", "20",
                                "--smooth-constraint", "0.05")
        surface = read_surface(tight)
        before = read_surface(raw)
        worst = max(np.linalg.norm(np.array(surface.GetPoint(p)) - np.array(before.GetPoint(p)))
                    for p in range(before.GetNumberOfPoints()))
        self.assertLessEqual(worst, 0.05 + 1e-5)
        _, free, _ = self.mesh(self.vti, "free.vtp", "--smooth-iterations", "20",
                               "--smooth-constraint", "none", "--pass-band", "0.3")
        self.assertEqual(free["closed_materials"], 3)


class Closure(ToolTestCase):
    """m3c reports closedness from the filters' guarantee unless --check-closure; both
    must say what an independent check of the written surface finds."""

    def figures(self, source, name, *extra):
        output, figures, _ = self.mesh(source, name, *extra)
        return read_surface(output), figures

    def test_guaranteed_closure_is_what_the_check_finds(self):
        flat = os.path.join(self.inputs, "closure-slice.vti")
        write_vti(flat, self.labels[10:11].copy())
        runs = [(self.vti, []), (self.vti, ["--smooth-iterations", "10"]),
                (self.vti, ["--decimate", "0.6"]), (self.vti, ["--labels", "1,3"]),
                (flat, []), (flat, ["--smooth-iterations", "10"])]
        for number, (source, extra) in enumerate(runs):
            with self.subTest(source=os.path.basename(source), options=extra):
                surface, guaranteed = self.figures(source, f"guaranteed{number}.vtp", *extra)
                _, checked = self.figures(source, f"checked{number}.vtp", "--check-closure",
                                          *extra)
                self.assertFalse(guaranteed["closure_checked"])
                self.assertTrue(checked["closure_checked"])
                summary = [(m["label"], m["closed"], m["unmatched_edges"])
                           for m in guaranteed["materials"]]
                self.assertEqual(summary, [(m["label"], m["closed"], m["unmatched_edges"])
                                           for m in checked["materials"]])
                self.assertEqual(guaranteed["closed_materials"], len(summary))
                if surface.GetNumberOfPolys() > 0:
                    open_edges = open_edges_by_material(surface)
                    self.assertEqual({label: 0 for label, _, _ in summary},
                                     {label: count for label, count in open_edges.items()
                                      if label != guaranteed["background"]})


@unittest.skipUnless(os.path.exists(JHU_ATLAS), "mricron atlases not installed")
class Atlas(ToolTestCase):
    def test_jhu_white_matter_atlas_is_closed(self):
        output, figures, result = self.mesh(JHU_ATLAS, "jhu.vtp")
        # The reader's SForm/QForm warning must not reach the terminal.
        self.assertEqual(result.stderr, "")
        self.assertGreater(len(figures["materials"]), 40)
        open_labels = [m["label"] for m in figures["materials"] if not m["closed"]]
        self.assertEqual(open_labels, [])
        self.assertEqual(figures["closed_materials"], len(figures["materials"]))
        self.assertGreater(read_surface(output).GetNumberOfCells(), 0)
        self.assertIn(f"{len(figures['materials'])} of {len(figures['materials'])} materials",
                      result.stdout)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_m3c.py /path/to/m3c [unittest options]")
    M3C = os.path.abspath(sys.argv[1])
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
