"""pvbatch: the installed plugin, loaded by its path, on a phantom of Data/.

Usage: pvbatch installed_plugin.py PLUGIN PHANTOM.vti BASELINE.vtp

The plugin must bring its own build of the module (built against ParaView's VTK, next to
it in the plugin folder), not the VTK 9.1 one the same package puts in the library
folder; its Multi-Material Marching Cubes must give the baseline's counts with every
material closed.
"""

import os
import sys

from paraview import servermanager, simple

from installed_checks import check_surface, read_surface

plugin, phantom, baseline_path = sys.argv[1:]
simple.LoadPlugin(plugin, remote=False)

with open("/proc/self/maps") as maps:
    modules = {line.split()[-1] for line in maps if "libvtkFiltersMultiMaterial" in line}
assert modules == {os.path.join(os.path.dirname(plugin), "libvtkFiltersMultiMaterial.so")}, modules

reader = simple.XMLImageDataReader(FileName=[phantom])
extractor = simple.MultiMaterialMarchingCubes(Input=reader)
surface = servermanager.Fetch(extractor)
check_surface(surface, read_surface(baseline_path), extractor.BackgroundLabel, "pvbatch")
