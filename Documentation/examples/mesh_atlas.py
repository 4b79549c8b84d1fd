#!/usr/bin/python3
"""Mesh a label atlas into one smoothed multi-material surface.

Usage: mesh_atlas.py ATLAS.nii[.gz] SURFACE.vtp   (build/lib/python3/dist-packages on PYTHONPATH)
"""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from multimaterial import (vtkMultiMaterialImageReader, vtkMultiMaterialMarchingCubes,
                           vtkMultiMaterialSmooth)

reader = vtkMultiMaterialImageReader()  # VTK's reader for the extension, header checked
reader.SetFileName(sys.argv[1])
m3c = vtkMultiMaterialMarchingCubes()  # background label 0, every label meshed
m3c.SetInputConnection(reader.GetOutputPort())
smooth = vtkMultiMaterialSmooth()  # windowed sinc, junctions kept, half-voxel bound
smooth.SetInputConnection(m3c.GetOutputPort())
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(smooth.GetOutputPort())
writer.SetFileName(sys.argv[2])
sys.exit(0 if writer.Write() else 1)
