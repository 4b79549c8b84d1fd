#!/usr/bin/python3
"""The pictures of Documentation/Pieces.md: AAL smoothed and decimated by 90% in two
blocks, seen from above where the blocks meet, with the triangles' edges drawn: once
with each block decimated alone (phase 1: the seams locked, a band of small triangles
along them), once released (phase 2: the band decimated like the rest).

Usage: xvfb-run -a seam_pictures.py LOCKED.png RELEASED.png
       (build/lib/python3/dist-packages on PYTHONPATH)
"""
import sys

from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
from vtkmodules.vtkIOImage import vtkPNGWriter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window's implementation)
from multimaterial import (vtkMultiMaterialDecimate, vtkMultiMaterialImageReader,
                           vtkMultiMaterialMarchingCubes, vtkMultiMaterialSmooth)

ATLAS = "/usr/share/mricron/templates/aal.nii.gz"
locked_png, released_png = sys.argv[1:]

reader = vtkMultiMaterialImageReader()
reader.SetFileName(ATLAS)
m3c = vtkMultiMaterialMarchingCubes()
m3c.SetInputConnection(reader.GetOutputPort())
smooth = vtkMultiMaterialSmooth()
smooth.SetNumberOfIterations(20)
smooth.SetInputConnection(m3c.GetOutputPort())
decimate = vtkMultiMaterialDecimate()
decimate.SetInputConnection(smooth.GetOutputPort())
decimate.SetTargetReduction(0.9)

# Phase 1 only: each block asked for on its own keeps its seams locked.
append = vtkAppendPolyData()
for piece in range(2):
    decimate.UpdatePiece(piece, 2, 0)
    block = decimate.GetOutput().NewInstance()
    block.DeepCopy(decimate.GetOutput())
    append.AddInputData(block)
locked = vtkCleanPolyData()
locked.SetInputConnection(append.GetOutputPort())
locked.SetTolerance(0.0)
locked.Update()

# Both phases: the decimator streams the two blocks itself and releases the seams.
decimate.SetNumberOfStreamDivisions(2)
decimate.UpdatePiece(0, 1, 0)
released = decimate.GetOutput()


def picture(surface, path):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.93, 0.89, 0.80)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.15, 0.25, 0.45)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(1, 1, 1)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(900, 600)
    window.AddRenderer(renderer)
    # From above, on the middle of the seam between the blocks (the split halves y).
    camera = renderer.GetActiveCamera()
    x, y, z = surface.GetCenter()
    seam_y = 0.5 * sum(surface.GetBounds()[2:4])
    camera.SetFocalPoint(x, seam_y, z)
    camera.SetPosition(x, seam_y, z + 400)
    camera.SetViewUp(1, 0, 0)
    renderer.ResetCameraClippingRange()
    camera.Zoom(5.0)
    window.Render()
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(capture.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


picture(locked.GetOutput(), locked_png)
picture(released, released_png)
print(f"locked seams: {locked.GetOutput().GetNumberOfCells()} triangles, "
      f"released: {released.GetNumberOfCells()} triangles")
