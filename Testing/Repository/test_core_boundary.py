"""The algorithm core (Filters/Core) stays plain C++ that uses only vtkSMPTools of VTK.

Usage: python3 test_core_boundary.py SOURCE_DIR CORE_LINKS CORE_ARCHIVE MODULE_LIBRARY

SOURCE_DIR is the repository. CORE_LINKS is a file that the build writes with the core
target's LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES, one property a line. CORE_ARCHIVE
is the core's static library, MODULE_LIBRARY the shared module that links it.

Fails when a file of Filters/Core includes a VTK header other than the SMP ones, or a
header of this project from outside Filters/Core; when the core target links anything but
VTK::CommonCore; or when the shared module exports a symbol defined by the core (programs
that call the core link it themselves; two visible copies trip AddressSanitizer's
one-definition check).
"""

import os
import re
import subprocess
import sys

ALLOWED_VTK_HEADERS = {"vtkSMPTools.h", "vtkSMPThreadLocal.h"}
ALLOWED_LINKS = {"VTK::CommonCore"}

source_dir, core_links, core_archive, module_library = sys.argv[1:]
core = os.path.join(source_dir, "Filters", "Core")
problems = []

include = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.MULTILINE)
core_files = set(os.listdir(core))
for name in sorted(core_files):
    if not name.endswith((".h", ".cxx")):
        continue
    with open(os.path.join(core, name), encoding="utf-8") as stream:
        includes = include.findall(stream.read())
    for delimiter, header in includes:
        if os.path.basename(header).startswith("vtk"):
            if header not in ALLOWED_VTK_HEADERS:
                problems.append(f"Filters/Core/{name} includes {header}")
        elif delimiter == '"' and header not in core_files:
            problems.append(f"Filters/Core/{name} includes {header}, not a core header")

with open(core_links, encoding="utf-8") as stream:
    links = {entry for line in stream for entry in line.strip().split(";") if entry}
for link in sorted(links - ALLOWED_LINKS):
    problems.append(f"the core target links {link}")


def strong_symbols(path, *options):
    """The demangled names of the global symbols that `path` defines, weak ones (inline
    functions and template instances, which every user may define) left out."""
    listing = subprocess.run(["nm", "--defined-only", "--extern-only", "-C", *options, path],
                             check=True, capture_output=True, text=True).stdout
    fields = (line.split(" ", 2) for line in listing.splitlines())
    return {field[2] for field in fields if len(field) == 3 and field[1] in "BDGRST"}


core_symbols = {symbol for symbol in strong_symbols(core_archive) if symbol.startswith("m3c::")}
if not core_symbols:
    problems.append(f"{core_archive} defines no m3c:: symbol (not the core?)")
for symbol in sorted(core_symbols & strong_symbols(module_library, "-D"))[:20]:
    problems.append(f"the module exports the core's {symbol}")

print(f"Filters/Core: {len(core_files)} files; the core target links {sorted(links)}; "
      f"the core archive defines {len(core_symbols)} m3c:: symbols")
for problem in problems:
    print(problem)
sys.exit(1 if problems else 0)
