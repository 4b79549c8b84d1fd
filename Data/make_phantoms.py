#!/usr/bin/python3
"""Writes the label-image phantoms used by the regression tests into this folder.

Run with Debian's Python (it has python3-vtk9 and numpy):  /usr/bin/python3 make_phantoms.py
Everything is deterministic, so rerunning gives the same files; the baselines in
Baseline/ were made from these exact images.

Labels are point scalars named "labels"; 0 is the background.
"""

import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

DATA_DIR = os.path.dirname(os.path.abspath(__file__))


def grid(shape):
    """Index arrays k, j, i for an image of shape (nz, ny, nx) (x varies fastest)."""
    return np.indices(shape, dtype=np.float64)


def write_image(name, labels, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0)):
    """labels has shape (nz, ny, nx); written as a compressed, appended-binary .vti."""
    nz, ny, nx = labels.shape
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    array = numpy_to_vtk(np.ascontiguousarray(labels).ravel(order="C"), deep=True)
    array.SetName("labels")
    image.GetPointData().SetScalars(array)

    path = os.path.join(DATA_DIR, name + ".vti")
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        sys.exit("error: could not write " + path)
    present = sorted(int(v) for v in np.unique(labels))
    print("%-16s %3d x %3d x %3d  %-6s labels %s  %6d bytes"
          % (name, nx, ny, nz, labels.dtype, present, os.path.getsize(path)))


def nested_spheres():
    """Outer shell 1 around ball 2, with a small off-centre ball 3 inside 2."""
    n = 40
    k, j, i = grid((n, n, n))
    centre = (n - 1) / 2.0
    radius = np.sqrt((i - centre) ** 2 + (j - centre) ** 2 + (k - centre) ** 2)
    # The small ball is off-centre so that the phantom has no full symmetry to hide in.
    small = np.sqrt((i - centre - 3.0) ** 2 + (j - centre - 1.5) ** 2 + (k - centre) ** 2)
    labels = np.zeros((n, n, n), dtype=np.uint8)
    labels[radius <= 16.0] = 1
    labels[radius <= 10.0] = 2
    labels[small <= 4.0] = 3
    write_image("nested_spheres", labels, spacing=(0.5, 0.5, 0.5), origin=(-9.75, 3.0, 12.5))


def four_junction():
    """A ball cut into octants by the planes x, y, z = centre (between grid points).

    Upper half (z > centre): the four quadrants are labels 1, 2, 3, 4, so four materials
    meet along the upper half of the vertical axis, and five (with the background) where
    that axis leaves the ball. Lower half: labels 1 and 2 alternate diagonally, so the
    squares on the lower axis are ambiguous (1 2 / 2 1) and the connectivity priority
    decides which of 1 and 2 stays connected. All four materials meet at the centre point.
    """
    n = 24
    k, j, i = grid((n, n, n))
    centre = (n - 1) / 2.0
    radius = np.sqrt((i - centre) ** 2 + (j - centre) ** 2 + (k - centre) ** 2)
    high_x = i > centre
    high_y = j > centre
    high_z = k > centre
    upper = 1 + high_x.astype(np.int16) + 2 * high_y.astype(np.int16)
    lower = 1 + (high_x ^ high_y).astype(np.int16)
    labels = np.where(high_z, upper, lower).astype(np.int16)
    labels[radius > 10.5] = 0
    write_image("four_junction", labels, origin=(-11.5, -11.5, -11.5))


def thin_sheet():
    """Block 2 crossed by a one-voxel plane of 5 and a one-voxel diagonal sheet of 7.

    The diagonal sheet (i - j = const) touches itself only across square diagonals, and so
    does the block it splits: every square it crosses is ambiguous.
    """
    nx, ny, nz = 30, 30, 20
    k, j, i = grid((nz, ny, nx))
    labels = np.zeros((nz, ny, nx), dtype=np.uint8)
    block = (i >= 3) & (i <= 26) & (j >= 3) & (j <= 26) & (k >= 3) & (k <= 16)
    labels[block] = 2
    # The plane sticks out of the block into the background on two sides.
    plane = (k == 10) & (i >= 1) & (i <= 28) & (j >= 5) & (j <= 24)
    labels[plane] = 5
    diagonal = (i - j == 2) & (k >= 2) & (k <= 17) & (i >= 2) & (i <= 27)
    labels[diagonal] = 7
    write_image("thin_sheet", labels, spacing=(1.0, 1.0, 1.5))


def slice_2d():
    """One slice (64 x 48 x 1): four quadrant materials meeting at a point inside a frame of
    background, a disk of 5, and a checkerboard patch of 1 and 4 (all squares ambiguous)."""
    nx, ny = 64, 48
    _, j, i = grid((1, ny, nx))
    labels = np.zeros((1, ny, nx), dtype=np.uint8)
    inside = (i >= 2) & (i <= nx - 3) & (j >= 2) & (j <= ny - 3)
    # The quadrant lines run between grid points, so the four-way point is a square centre.
    centre_x, centre_y = 30.5, 22.5
    quadrant = 1 + (i > centre_x).astype(np.uint8) + 2 * (j > centre_y).astype(np.uint8)
    labels[inside] = quadrant[inside]
    disk = (i - 46.0) ** 2 + (j - 34.0) ** 2 <= 6.0 ** 2
    labels[disk] = 5
    checker = (i >= 6) & (i <= 13) & (j >= 6) & (j <= 13)
    labels[checker] = np.where(((i + j) % 2) == 0, 1, 4)[checker]
    write_image("slice_2d", labels, spacing=(0.8, 0.8, 1.0), origin=(5.0, -2.0, 1.25))


def main():
    nested_spheres()
    four_junction()
    thin_sheet()
    slice_2d()


if __name__ == "__main__":
    main()
