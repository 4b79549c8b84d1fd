"""What the pvbatch tests of the plugin share: loading the plugins and opening a NIfTI
label atlas with ParaView's own reader (the AnalyzeNIfTIReaderWriter plugin, which reads
uncompressed .nii only, so a .nii.gz is unpacked into the test's folder first)."""

import gzip
import os
import shutil

from paraview import simple

NIFTI_READER_PLUGIN = "AnalyzeNIfTIReaderWriter/AnalyzeNIfTIReaderWriter.so"


def load_plugins(plugin, paraview_plugins_dir):
    """Loads both plugins; their proxies appear in paraview.simple."""
    simple.LoadPlugin(plugin, remote=False)
    simple.LoadPlugin(os.path.join(paraview_plugins_dir, NIFTI_READER_PLUGIN), remote=False)


def open_atlas(path, work_dir):
    if path.endswith(".gz"):
        unpacked = os.path.join(work_dir, os.path.basename(path)[:-3])
        if not os.path.exists(unpacked):
            with gzip.open(path, "rb") as source, open(unpacked + ".part", "wb") as target:
                shutil.copyfileobj(source, target)
            os.replace(unpacked + ".part", unpacked)
        path = unpacked
    reader = simple.NIfTIVolumereader(FileName=path)
    reader.UpdatePipeline()
    return reader


def stored_counts(counts_file, atlas):
    """(triangles, points) of the atlas in Data/Baseline/atlas-counts.txt."""
    with open(counts_file) as counts:
        for line in counts:
            name, triangles, points = line.split()
            if name == os.path.basename(atlas):
                return int(triangles), int(points)
    raise KeyError(f"no counts for {atlas} in {counts_file}")
