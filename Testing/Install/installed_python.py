#!/usr/bin/python3
"""The installed package from Debian's /usr/bin/python3, outside every build tree: meshes a
phantom of Data/ with the installed module and, given a surface that the installed m3c
wrote from the same phantom, checks that one too.

Usage: installed_python.py PHANTOM.vti BASELINE.vtp [M3C_SURFACE.vtp]

Both surfaces must have the baseline's point and triangle counts and every material
closed; the package must be the one under /usr/lib/python3/dist-packages.
"""

import os
import sys

import multimaterial
from installed_checks import check_surface, read_surface

INSTALLED = "/usr/lib/python3/dist-packages/multimaterial/"

phantom, baseline_path = sys.argv[1:3]
assert os.path.realpath(multimaterial.__file__).startswith(INSTALLED), multimaterial.__file__
baseline = read_surface(baseline_path)

reader = multimaterial.vtkMultiMaterialImageReader()
reader.SetFileName(phantom)
extractor = multimaterial.vtkMultiMaterialMarchingCubes()
extractor.SetInputConnection(reader.GetOutputPort())
extractor.Update()
check_surface(extractor.GetOutput(), baseline, extractor.GetBackgroundLabel(), "python3")
if len(sys.argv) > 3:
    check_surface(read_surface(sys.argv[3]), baseline, extractor.GetBackgroundLabel(), "m3c")
