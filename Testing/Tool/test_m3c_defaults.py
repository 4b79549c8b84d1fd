#!/usr/bin/python3
"""The filters' defaults agree in the three places users meet them: the classes (their
getters on a new instance), the ParaView plugin's XML (default_values) and m3c --help.

Usage: test_m3c_defaults.py /path/to/m3c /path/to/Plugin/MultiMaterial.xml [unittest options]

Needs the Python package `multimaterial` on PYTHONPATH.
"""

import re
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree

import multimaterial
from vtkmodules.vtkCommonCore import VTK_DOUBLE_MAX

M3C = None  # set from the command line in __main__
PLUGIN_XML = None

SMOOTH_METHODS = {multimaterial.vtkMultiMaterialSmooth.LAPLACIAN: "laplacian",
                  multimaterial.vtkMultiMaterialSmooth.WINDOWED_SINC: "windowed-sinc"}
DECIMATE_METHODS = {multimaterial.vtkMultiMaterialDecimate.VERTEX_REMOVAL: "vertex-removal",
                    multimaterial.vtkMultiMaterialDecimate.EDGE_COLLAPSE: "edge-collapse"}


def help_by_option():
    """m3c --help as {option: its description on one line}."""
    text = subprocess.run([M3C, "--help"], stdout=subprocess.PIPE, check=True,
                          encoding="utf-8").stdout
    options, current = {}, None
    for line in text.splitlines():
        match = re.match(r"  (-\S+)(.*)", line)
        if match:
            current = match.group(1).split(",")[-1]
            options[current] = match.group(2)
        elif current and line.startswith("    "):
            options[current] += " " + line.strip()
        else:
            current = None
    return {option: " ".join(description.split()) for option, description in options.items()}


def tool_default(description):
    """What "(default X)" or "(default X: ...)" says."""
    match = re.search(r"\(default ([^):;]+)", description)
    return match.group(1) if match else None


def filter_default(description):
    """What "filter default X" says."""
    match = re.search(r"filter default ([^);]+)", description)
    return match.group(1) if match else None


class Defaults(unittest.TestCase):
    def test_plugin_xml_defaults_are_the_class_defaults(self):
        checked = 0
        for proxy in ElementTree.parse(PLUGIN_XML).getroot().iter("SourceProxy"):
            instance = getattr(multimaterial, proxy.get("class"))()
            for prop in proxy:
                defaults = prop.get("default_values")
                if not prop.tag.endswith("VectorProperty") or defaults is None:
                    continue
                getter = "Get" + prop.get("command")[len("Set"):]
                value = getattr(instance, getter)()
                with self.subTest(proxy=proxy.get("name"), property=prop.get("name")):
                    self.assertEqual([float(v) for v in defaults.split()], [float(value)])
                checked += 1
        self.assertGreaterEqual(checked, 12)

    def test_help_states_the_class_defaults(self):
        described = help_by_option()
        extract = multimaterial.vtkMultiMaterialMarchingCubes()
        smooth = multimaterial.vtkMultiMaterialSmooth()
        decimate = multimaterial.vtkMultiMaterialDecimate()
        constraint = ("none" if not smooth.GetConstrainMotion() else
                      "auto" if smooth.GetConstraintDistance() == 0 else None)
        expected = {
            "--background": (tool_default, str(extract.GetBackgroundLabel())),
            "--smooth-iterations": (filter_default, str(smooth.GetNumberOfIterations())),
            "--smooth-method": (tool_default, SMOOTH_METHODS[smooth.GetSmoothingMethod()]),
            "--relaxation": (tool_default, smooth.GetRelaxationFactor()),
            "--pass-band": (tool_default, smooth.GetPassBand()),
            "--smooth-constraint": (tool_default, constraint),
            "--decimate": (filter_default, decimate.GetTargetReduction()),
            "--decimate-method": (tool_default, DECIMATE_METHODS[decimate.GetDecimationMethod()]),
            "--max-error": (tool_default,
                            "no bound" if decimate.GetMaximumError() >= VTK_DOUBLE_MAX
                            else decimate.GetMaximumError()),
            "--pieces": (tool_default, str(decimate.GetNumberOfStreamDivisions())),
        }
        for option, (read, value) in expected.items():
            with self.subTest(option=option):
                self.assertIn(option, described)
                stated = read(described[option])
                self.assertIsNotNone(stated, msg=described[option])
                if isinstance(value, float):
                    self.assertEqual(float(stated), value, msg=described[option])
                else:
                    self.assertEqual(stated, value, msg=described[option])

    def test_flags_turn_on_what_the_classes_leave_off(self):
        described = help_by_option()
        extract = multimaterial.vtkMultiMaterialMarchingCubes()
        self.assertIn("--allow-fragmented-labels", described)
        self.assertFalse(extract.GetAllowFragmentedLabels())

    def test_no_label_table_by_default_in_the_class_and_the_plugin(self):
        # m3c looks for one beside its input (--no-label-table turns that off); the class
        # and the plugin read one only when given.
        described = help_by_option()
        self.assertIn("--label-table", described)
        self.assertIn("--no-label-table", described)
        self.assertIsNone(multimaterial.vtkMultiMaterialMarchingCubes().GetLabelTableFileName())
        names = [prop.get("name") for prop in ElementTree.parse(PLUGIN_XML).getroot().iter(
            "StringVectorProperty") if prop.get("command") == "SetLabelTableFileName"]
        self.assertEqual(names, ["LabelTableFileName"])

    def test_smoothing_and_decimation_are_off_by_default_in_the_tool(self):
        described = help_by_option()
        self.assertEqual(tool_default(described["--smooth-iterations"]), "0")
        self.assertEqual(tool_default(described["--decimate"]), "0")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: test_m3c_defaults.py /path/to/m3c /path/to/MultiMaterial.xml")
    M3C, PLUGIN_XML = sys.argv[1:3]
    unittest.main(argv=[sys.argv[0]] + sys.argv[3:], verbosity=2)
