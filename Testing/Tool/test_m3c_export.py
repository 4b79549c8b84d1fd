#!/usr/bin/python3
"""End-to-end tests of m3c's volume-mesh exports (--export-tetgen, --export-medit,
--export-gmsh), meshed by Debian's TetGen.

Usage: test_m3c_export.py /path/to/m3c [unittest options]

For each label image and each surface pipeline the tool's exports are meshed with
`tetgen -pAq`: no intersecting facets (`tetgen -d`), tetrahedra in every material, and
each material's tetrahedra fill its enclosed surface volume (from --stats) within 0.5%.
The three formats must carry the same facets and markers. On the JHU atlas, per-label
vtkDiscreteFlyingEdges3D surfaces are checked the same way for contrast: TetGen finds
thousands of intersecting facet pairs in them and none in ours.
"""

import os
import re
import shutil
import subprocess
import sys
import time
import unittest

import numpy as np
import vtk
from vtk.util import numpy_support

import test_m3c
from test_m3c import JHU_ATLAS, ToolTestCase, two_spheres, write_vti

DATA_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")

# Surface pipelines: name, m3c options, extra TetGen switches. -Y keeps the smoothed
# boundary as given: TetGen 1.5's boundary refinement under -q does not end at the small
# angles smoothing makes along junction curves. The decimated surface is one more line
# once the tool has its option.
PIPELINES = [
    ("raw", [], ""),
    ("smoothed", ["--smooth-iterations", "20"], "Y"),
    ("decimated", ["--smooth-iterations", "20", "--decimate", "0.5"], "Y"),
]


# ---- TetGen ------------------------------------------------------------------------------

def tetgen(switches, path):
    """Runs TetGen in the file's folder; returns its output (TetGen writes FILE.1.*)."""
    result = subprocess.run(["tetgen", switches, path], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, encoding="utf-8", errors="replace",
                            timeout=600)
    if result.returncode != 0:
        raise AssertionError(f"tetgen {switches} {path} failed: {result.stdout[-2000:]}")
    return result.stdout


def intersecting_pairs(path):
    """The number of intersecting facet pairs `tetgen -d` reports."""
    output = tetgen("-d", path)
    if "No faces are intersecting." in output:
        return 0
    found = re.search(r"Found (\d+) pairs of faces are intersecting", output)
    if not found:
        raise AssertionError(f"tetgen -d said neither: {output[-2000:]}")
    return int(found.group(1))


def table(path):
    """Numeric rows of a TetGen file, comments and blank lines left out."""
    with open(path, encoding="ascii") as stream:
        rows = [line.split("#")[0].split() for line in stream]
    return [row for row in rows if row]


def region_volumes(stem):
    """Tetrahedron count and the total volume per region attribute of FILE.1.node/.ele."""
    nodes = table(stem + ".node")
    first = int(nodes[1][0])
    xyz = np.array([[float(v) for v in row[1:4]] for row in nodes[1:]])
    elements = table(stem + ".ele")
    assert int(elements[0][2]) == 1, "expected one attribute per tetrahedron (-A)"
    tets = np.array([[int(v) for v in row[1:5]] for row in elements[1:]]) - first
    attributes = np.array([float(row[5]) for row in elements[1:]]).astype(np.int64)
    corners = xyz[tets]
    volumes = np.abs(np.einsum("ij,ij->i", corners[:, 1] - corners[:, 0],
                               np.cross(corners[:, 2] - corners[:, 0],
                                        corners[:, 3] - corners[:, 0]))) / 6.0
    return len(tets), {int(a): float(volumes[attributes == a].sum())
                       for a in np.unique(attributes)}


# ---- Our files, read back ----------------------------------------------------------------

def smesh_facets(path):
    """(corner triples, markers) of a .smesh with inline nodes."""
    rows = table(path)
    num_nodes = int(rows[0][0])
    num_facets = int(rows[1 + num_nodes][0])
    facets = rows[2 + num_nodes:2 + num_nodes + num_facets]
    return [tuple(map(int, f[1:4])) for f in facets], [int(f[4]) for f in facets]


def smesh_marker_table(path):
    """marker -> (label0, label1) from the leading comments."""
    pairs = {}
    with open(path, encoding="ascii") as stream:
        for line in stream:
            found = re.match(r"#\s+marker (\d+): (-?\d+) (-?\d+)", line)
            if found:
                pairs[int(found.group(1))] = (int(found.group(2)), int(found.group(3)))
    return pairs


def medit_triangles(path):
    with open(path, encoding="ascii") as stream:
        lines = [line.strip() for line in stream if not line.startswith("#")]
    start = lines.index("Triangles")
    count = int(lines[start + 1])
    rows = [line.split() for line in lines[start + 2:start + 2 + count]]
    return [tuple(map(int, r[:3])) for r in rows], [int(r[3]) for r in rows]


def gmsh_triangles(path):
    with open(path, encoding="ascii") as stream:
        lines = [line.strip() for line in stream]
    start = lines.index("$Elements")
    count = int(lines[start + 1])
    rows = [line.split() for line in lines[start + 2:start + 2 + count]]
    assert all(r[1] == "2" and r[2] == "2" for r in rows), "3-node triangles with two tags"
    names = {}
    first_name = lines.index("$PhysicalNames")
    for line in lines[first_name + 2:first_name + 2 + int(lines[first_name + 1])]:
        dim, tag, name = line.split(" ", 2)
        names[int(tag)] = name.strip('"')
    return [tuple(map(int, r[5:8])) for r in rows], [int(r[3]) for r in rows], names


# ---- Per-label flying edges, for contrast --------------------------------------------------

def flying_edges_smesh(image_path, smesh_path):
    """One vtkDiscreteFlyingEdges3D surface per label, appended, as a TetGen .smesh (no
    markers, no regions: only -d is run on it). Returns the triangle count."""
    vtk.vtkObject.GlobalWarningDisplayOff()  # the atlas' s-form/q-form warning
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(image_path)
    reader.Update()
    image = reader.GetOutput()
    labels = np.unique(numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()))
    append = vtk.vtkAppendPolyData()
    for label in labels[labels != 0]:
        surface = vtk.vtkDiscreteFlyingEdges3D()
        surface.SetInputData(image)
        surface.SetValue(0, float(label))
        surface.ComputeNormalsOff()
        surface.ComputeGradientsOff()
        surface.ComputeScalarsOff()
        surface.Update()
        copy = vtk.vtkPolyData()
        copy.DeepCopy(surface.GetOutput())
        append.AddInputData(copy)
    append.Update()
    output = append.GetOutput()
    points = numpy_support.vtk_to_numpy(output.GetPoints().GetData()).astype(np.float64)
    triangles = numpy_support.vtk_to_numpy(output.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    with open(smesh_path, "w", encoding="ascii") as stream:
        stream.write(f"{len(points)} 3 0 0\n")
        np.savetxt(stream, np.column_stack([np.arange(1, len(points) + 1), points]),
                   fmt="%d %.17g %.17g %.17g")
        stream.write(f"{len(triangles)} 0\n")
        np.savetxt(stream, np.column_stack([np.full(len(triangles), 3), triangles + 1]), fmt="%d")
        stream.write("0\n0\n")
    return len(triangles)


# ---- Tests -------------------------------------------------------------------------------

@unittest.skipUnless(shutil.which("tetgen"), "tetgen is not installed (apt-get install tetgen)")
class TetGenMeshing(ToolTestCase):
    def export_and_mesh(self, source, name, pipeline_options, switches):
        stem = os.path.join(self.out, name)
        smesh, medit, gmsh = stem + ".smesh", stem + ".mesh", stem + ".msh"
        _, figures, result = self.mesh(source, name + ".vtp", *pipeline_options,
                                       "--export-tetgen", smesh, "--export-medit", medit,
                                       "--export-gmsh", gmsh)
        self.assertRegex(result.stdout, r"export +\d+ material regions, \d+ holes")

        # The same facets and markers in the three formats; markers name real pairs.
        facets, markers = smesh_facets(smesh)
        self.assertEqual(medit_triangles(medit), (facets, markers))
        gmsh_facets, gmsh_markers, names = gmsh_triangles(gmsh)
        self.assertEqual((gmsh_facets, gmsh_markers), (facets, markers))
        pairs = smesh_marker_table(smesh)
        self.assertEqual(set(markers), set(pairs))
        self.assertEqual(names, {m: f"interface {a} {b}" for m, (a, b) in pairs.items()})
        self.assertEqual(len(set(tuple(sorted(f)) for f in facets)), len(facets),
                         "every triangle once")

        self.assertEqual(intersecting_pairs(smesh), 0)
        start = time.monotonic()
        tetgen(switches + "Q", smesh)
        seconds = time.monotonic() - start
        tetrahedra, volumes = region_volumes(stem + ".1")
        self.assertGreater(tetrahedra, 0)
        materials = {m["label"]: m["volume"] for m in figures["materials"]}
        self.assertEqual(set(volumes), set(materials), "one region attribute per material")
        errors = {label: abs(volumes[label] - volume) / volume
                  for label, volume in materials.items()}
        worst = max(errors.values())
        self.assertLess(worst, 0.005, msg=f"volume errors {errors}")
        print(f"\n  {name}: {len(facets)} facets, tetgen {switches} {seconds:.2f} s, "
              f"{tetrahedra} tetrahedra, worst volume error {worst:.2g}", end=" ")

    def test_phantoms(self):
        spheres = os.path.join(self.inputs, "spheres.vti")
        for pipeline, options, switches in PIPELINES:
            for source in (spheres, os.path.join(DATA_DIR, "nested_spheres.vti"),
                           os.path.join(DATA_DIR, "four_junction.vti")):
                name = pipeline + "-" + os.path.basename(source).split(".")[0]
                with self.subTest(pipeline=pipeline, image=source):
                    self.export_and_mesh(source, name, options, "-pAq" + switches)

    @unittest.skipUnless(os.path.exists(JHU_ATLAS), "mricron atlases not installed")
    def test_jhu_atlas(self):
        for pipeline, options, switches in PIPELINES:
            with self.subTest(pipeline=pipeline):
                # -q1.4: about 2 s on the project's 2-core machines.
                self.export_and_mesh(JHU_ATLAS, pipeline + "-jhu", options, "-pAq1.4" + switches)

    @unittest.skipUnless(os.path.exists(JHU_ATLAS), "mricron atlases not installed")
    def test_per_label_flying_edges_intersect_where_m3c_does_not(self):
        ours = os.path.join(self.out, "m3c.smesh")
        self.mesh(JHU_ATLAS, "m3c.vtp", "--export-tetgen", ours)
        theirs = os.path.join(self.out, "flying-edges.smesh")
        triangles = flying_edges_smesh(JHU_ATLAS, theirs)
        their_pairs = intersecting_pairs(theirs)
        self.assertEqual(intersecting_pairs(ours), 0)
        self.assertGreater(their_pairs, 1000)
        print(f"\n  JHU 2 mm: per-label flying edges {triangles} triangles, "
              f"{their_pairs} intersecting facet pairs; m3c 0", end=" ")


class ExportErrors(ToolTestCase):
    def check_error(self, arguments, exit_code, expect_in_message):
        result = self.run_tool(*arguments)
        line = self.assert_single_error(result, exit_code)
        self.assertIn(expect_in_message, line)
        self.assertEqual(os.listdir(self.out), [], msg=f"left behind after {line!r}")

    def test_wrong_extension(self):
        self.check_error([self.vti, "-o", os.path.join(self.out, "s.vtp"), "--export-tetgen",
                          os.path.join(self.out, "s.poly")], 2, ".smesh")

    def test_same_file_twice(self):
        same = os.path.join(self.out, "s.mesh")
        self.check_error([self.vti, "-o", os.path.join(self.out, "s.vtp"), "--export-medit",
                          same, "--export-medit", same], 2, "written already")

    def test_two_dimensional_image(self):
        flat = os.path.join(self.out, "..", "flat-export.vti")
        write_vti(flat, two_spheres()[10:11])
        self.check_error([flat, "-o", os.path.join(self.out, "s.vtp"), "--export-gmsh",
                          os.path.join(self.out, "s.msh")], 1, "2D image")

    def test_unwritable_export_leaves_nothing(self):
        self.check_error([self.vti, "-o", os.path.join(self.out, "s.vtp"), "--export-tetgen",
                          os.path.join(self.out, "missing", "s.smesh")], 1, "s.smesh")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: test_m3c_export.py /path/to/m3c [unittest options]")
    test_m3c.M3C = os.path.abspath(sys.argv[1])
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
