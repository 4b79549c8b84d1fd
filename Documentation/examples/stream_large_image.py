#!/usr/bin/python3
"""Mesh, smooth and decimate a label image block by block: the extractor and the smoother
hold one block at a time, the decimator locks each block's seams, then joins the blocks
and releases them, so the file holds one surface as the run in one piece would.

Usage: stream_large_image.py IMAGE SURFACE.vtp BLOCKS   (build/lib/python3/dist-packages
on PYTHONPATH)
"""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from multimaterial import (vtkMultiMaterialDecimate, vtkMultiMaterialImageReader,
                           vtkMultiMaterialMarchingCubes, vtkMultiMaterialSmooth)

image, surface, blocks = sys.argv[1], sys.argv[2], int(sys.argv[3])
reader = vtkMultiMaterialImageReader()
reader.SetFileName(image)
m3c = vtkMultiMaterialMarchingCubes()
m3c.SetInputConnection(reader.GetOutputPort())
smooth = vtkMultiMaterialSmooth()  # asks each block for the ghost layers it needs
smooth.SetNumberOfIterations(20)
smooth.SetInputConnection(m3c.GetOutputPort())
decimate = vtkMultiMaterialDecimate()
decimate.SetInputConnection(smooth.GetOutputPort())
decimate.SetTargetReduction(0.9)
decimate.SetNumberOfStreamDivisions(blocks)  # asks the pipeline for one block at a time
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(decimate.GetOutputPort())
writer.SetFileName(surface)
if not writer.Write():
    sys.exit(1)
print(f"{surface}: {decimate.GetOutput().GetNumberOfCells()} triangles, "
      f"{100 * decimate.GetAchievedReduction():.1f}% removed in {blocks} blocks")
