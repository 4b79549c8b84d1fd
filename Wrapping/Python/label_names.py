"""Material names in colour legends, from the label table a surface carries.

With a label table (the extractor's LabelTableFileName), a surface's field data holds
LabelValues, LabelNames and LabelColours (Documentation/LabelTables.md). These helpers
turn them into a categorical colour map of BoundaryLabels component 0, the material a
triangle bounds (the background is always component 1, so the outer surface of every
material shows that material):

- label_entries(data): the table as (value, name, colour) entries;
- label_lookup_table(data): a vtkLookupTable for VTK's mappers and scalar bars;
- apply_label_names(display): the same for a ParaView display (pvpython, pvbatch, the
  GUI's Python shell). ParaView 5.11 takes no annotations from data by itself.
"""

from collections import namedtuple

from vtkmodules.vtkCommonCore import vtkLookupTable, vtkVariant

COLOUR_ARRAY = "BoundaryLabels"
COLOUR_COMPONENT = 0

LabelEntry = namedtuple("LabelEntry", "value name colour")
LabelEntry.__doc__ = "One label of the table: its value, name and (r, g, b, a), 0 to 255."


def label_entries(data):
    """The label table on data's field data, in increasing label order; empty when the
    data carries none. Raises ValueError when the three arrays disagree."""
    field_data = data.GetFieldData()
    values = field_data.GetAbstractArray("LabelValues")
    names = field_data.GetAbstractArray("LabelNames")
    colours = field_data.GetAbstractArray("LabelColours")
    if values is None and names is None and colours is None:
        return []
    if values is None or names is None or colours is None:
        raise ValueError("LabelValues, LabelNames and LabelColours must come together")
    count = values.GetNumberOfTuples()
    if (names.GetNumberOfValues() != count or colours.GetNumberOfTuples() != count
            or colours.GetNumberOfComponents() != 4):
        raise ValueError(f"{count} LabelValues but {names.GetNumberOfValues()} LabelNames "
                         f"and {colours.GetNumberOfTuples()} LabelColours of "
                         f"{colours.GetNumberOfComponents()} components (4 expected)")
    return [LabelEntry(int(values.GetTuple1(i)), names.GetValue(i),
                       tuple(int(c) for c in colours.GetTuple4(i))) for i in range(count)]


def label_lookup_table(data):
    """A categorical vtkLookupTable of BoundaryLabels component 0: each label of data's
    table annotated with its name (its value when the table has no names) and drawn in
    its colour, opacity included. None when data carries no table. A mapper needs
    SetColorModeToMapScalars() too: it takes unsigned char labels as colours otherwise."""
    entries = label_entries(data)
    if not entries:
        return None
    table = vtkLookupTable()
    table.SetIndexedLookup(True)
    table.SetVectorModeToComponent()
    table.SetVectorComponent(COLOUR_COMPONENT)
    table.SetNumberOfTableValues(len(entries))
    for index, entry in enumerate(entries):
        table.SetTableValue(index, *(c / 255 for c in entry.colour))
        table.SetAnnotation(vtkVariant(entry.value), legend_text(entry))
    return table


def apply_label_names(display):
    """Colours a ParaView display of a surface by material with the names and colours of
    its label table: BoundaryLabels component 0, categories, one annotation and indexed
    colour per label (ParaView's categorical colours are opaque). The table is read from
    the first rank's piece of the display's input, which travels to the client for it
    (the whole surface in a serial session; every piece carries the table). Returns the
    colour map (shared by every display coloured by BoundaryLabels); show the legend
    with display.SetScalarBarVisibility(view, True)."""
    from paraview import servermanager, simple

    entries = label_entries(servermanager.Fetch(display.Input, 0))
    if not entries:
        raise ValueError("the surface carries no label table (LabelValues, LabelNames, "
                         "LabelColours): set Label Table on Multi-Material Marching Cubes")
    simple.ColorBy(display, ("CELLS", COLOUR_ARRAY, str(COLOUR_COMPONENT)))
    colour_map = simple.GetColorTransferFunction(COLOUR_ARRAY, display)
    colour_map.InterpretValuesAsCategories = 1
    colour_map.Annotations = [text for entry in entries
                              for text in (str(entry.value), legend_text(entry))]
    colour_map.IndexedColors = [c / 255 for entry in entries for c in entry.colour[:3]]
    colour_map.AnnotationsInitialized = 1
    return colour_map


def legend_text(entry):
    """The legend's text for a label: its name, or its value for a palette's entry."""
    return entry.name or str(entry.value)
