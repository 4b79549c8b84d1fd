"""Checks of the output contract on a vtkPolyData, shared by the Python tests of the VTK
tree (python3-vtk9) and the pvbatch tests of the ParaView plugin (ParaView's VTK)."""

import numpy as np
from vtkmodules.util import numpy_support


def triangles_of(surface):
    cells = surface.GetPolys()
    offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = numpy_support.vtk_to_numpy(cells.GetConnectivityArray())
    assert np.all(np.diff(offsets) == 3), "only triangles expected"
    return connectivity.reshape(-1, 3).astype(np.int64)


def boundary_labels(surface):
    return numpy_support.vtk_to_numpy(surface.GetCellData().GetArray("BoundaryLabels"))


def points_of(surface):
    return numpy_support.vtk_to_numpy(surface.GetPoints().GetData())


def open_edges_by_material(surface):
    """For every material, how far its oriented edges are from being matched by their
    reverses (0 for a closed, consistently oriented surface). Triangles are turned so
    that each normal points out of the material: it points from component 0 into 1."""
    triangles = triangles_of(surface)
    pairs = boundary_labels(surface)
    points = surface.GetNumberOfPoints()
    open_edges = {}
    for material in np.unique(pairs).tolist():
        loops = np.concatenate([triangles[pairs[:, 0] == material],
                                triangles[pairs[:, 1] == material][:, ::-1]])
        starts, ends = loops.ravel(), np.roll(loops, -1, axis=1).ravel()
        forward, backward = np.sort(starts * points + ends), np.sort(ends * points + starts)
        open_edges[material] = int(np.count_nonzero(forward != backward))
    return open_edges


def label_convention_violations(pairs, background):
    """Cells breaking the BoundaryLabels rules: two different labels, component 0 <
    component 1 except that the background is always component 1."""
    ordered = (pairs[:, 0] < pairs[:, 1]) | (pairs[:, 1] == background)
    return int(np.count_nonzero(~ordered | (pairs[:, 0] == background) | (pairs[:, 0] == pairs[:, 1])))


def assert_closed_materials(surface, label_count, background=0):
    """Asserts the BoundaryLabels rules, `label_count` labels (the background included)
    and every material closed; returns the labels."""
    pairs = boundary_labels(surface)
    assert label_convention_violations(pairs, background) == 0
    materials = set(np.unique(pairs).tolist())
    assert len(materials) == label_count, len(materials)
    open_edges = open_edges_by_material(surface)
    assert all(count == 0 for count in open_edges.values()), open_edges
    return materials


def canonical_triangles(surface):
    """The oriented triangles with their labels, independent of point numbering and cell
    order: equal for two surfaces exactly when they have the same triangles."""
    coordinates, canonical_ids = np.unique(points_of(surface), axis=0, return_inverse=True)
    triangles = canonical_ids.reshape(-1)[triangles_of(surface)]
    first = np.argmin(triangles, axis=1)[:, None]
    rotated = np.take_along_axis(triangles, (first + np.arange(3)) % 3, axis=1)
    rows = np.hstack([rotated, boundary_labels(surface).astype(np.int64)])
    return coordinates, rows[np.lexsort(rows.T[::-1])]
