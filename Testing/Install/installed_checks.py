"""What the smoke tests of the installed package check on a surface, with python3-vtk9
(installed_python.py) or inside pvbatch with ParaView's VTK (installed_plugin.py)."""

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from mesh_checks import open_edges_by_material


def read_surface(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def check_surface(surface, baseline, background, what):
    """The baseline's point and triangle counts, and every material but the background
    closed; prints what was checked."""
    counts = (surface.GetNumberOfPoints(), surface.GetNumberOfPolys())
    expected = (baseline.GetNumberOfPoints(), baseline.GetNumberOfPolys())
    assert counts == expected, (what, counts, expected)
    open_edges = open_edges_by_material(surface)
    assert not any(count for material, count in open_edges.items() if material != background), (
        what, open_edges)
    print(f"{what}: {counts[0]} points, {counts[1]} triangles, every material closed")
