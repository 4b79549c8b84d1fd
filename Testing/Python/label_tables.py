"""The label tables of the mricron atlases read by the tests themselves, as the
expectation for what the module carries on its surfaces (beside mesh_checks.py, so that
the Python tests of the VTK tree can share it with the pvbatch tests of the plugin)."""


def mricron_table(names_file):
    """{label: (name, (r, g, b, 255))} of a mricron names file (`label name [code]` lines)
    and the 768-byte palette of the same name with extension .lut beside it (the reds of
    labels 0 to 255, then the greens, then the blues)."""
    with open(names_file.rsplit(".", 1)[0] + ".lut", "rb") as palette_file:
        palette = palette_file.read()
    assert len(palette) == 768, len(palette)
    table = {}
    with open(names_file) as names:
        for line in names:
            if line.strip():
                label, name = line.split()[:2]
                label = int(label)
                table[label] = (name, (palette[label], palette[256 + label],
                                       palette[512 + label], 255))
    return table
