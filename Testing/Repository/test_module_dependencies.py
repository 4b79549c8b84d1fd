"""The module's vtk.module is one file and names every VTK module its sources include.

Usage: python3 test_module_dependencies.py SOURCE_DIR VTK_MODULE_PROPERTIES

SOURCE_DIR is the repository; VTK_MODULE_PROPERTIES is the installed VTK's
VTK-vtk-module-properties.cmake, which lists each VTK module's headers. The top-level
vtk.module, which a VTK source tree scans when it builds this project as a remote module,
must be a link to Filters/vtk.module, which the standalone and plugin builds scan, so the
two cannot drift. Every VTK header that a file of Filters/ includes must belong to a module
the file lists: a public header's (Filters/vtk*.h) in DEPENDS, any other's in DEPENDS or
PRIVATE_DEPENDS; and every listed module must be used.
"""

import os
import re
import sys

source_dir, properties = sys.argv[1:]
filters = os.path.join(source_dir, "Filters")
module_file = os.path.join(filters, "vtk.module")
top_level = os.path.join(source_dir, "vtk.module")
problems = []

if not os.path.islink(top_level) or os.path.realpath(top_level) != os.path.realpath(module_file):
    problems.append("vtk.module is not a link to Filters/vtk.module")


def sections(path):
    """The keys of a vtk.module file, each with the values indented under it."""
    keys, key = {}, None
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            if line.strip() and not line[0].isspace():
                key = line.strip()
                keys[key] = []
            elif line.strip():
                keys[key].append(line.strip())
    return keys


declared = sections(module_file)
public_modules = set(declared.get("DEPENDS", []))
private_modules = set(declared.get("PRIVATE_DEPENDS", []))

# Each installed header's module, from lines such as
# set_property(TARGET "VTK::IOXML" PROPERTY "INTERFACE_vtk_module_headers" "a.h;b.h");
# a third-party module (VTK::zlib) lists none but is included through vtk_<name>.h.
module_of = {}
with open(properties, encoding="utf-8") as stream:
    text = stream.read()
for module, listed in re.findall(
        r'TARGET "([^"]+)" PROPERTY "INTERFACE_vtk_module_headers" "([^"]*)"', text):
    for header in listed.split(";"):
        module_of.setdefault(os.path.basename(header), module)
for module in re.findall(r'TARGET "([^"]+)" PROPERTY "INTERFACE_vtk_module_third_party" "1"', text):
    module_of.setdefault(f"vtk_{module.split('::')[-1]}.h", module)

include = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.MULTILINE)
used = set()
for folder, _, files in os.walk(filters):
    for name in sorted(files):
        if not name.endswith((".h", ".cxx")):
            continue
        path = os.path.join(folder, name)
        public = folder == filters and name.startswith("vtk") and name.endswith(".h")
        allowed = public_modules if public else public_modules | private_modules
        with open(path, encoding="utf-8") as stream:
            headers = include.findall(stream.read())
        for header in headers:
            module = module_of.get(os.path.basename(header))
            if module is None:
                continue  # not VTK's: the standard library or this module
            used.add(module)
            if module not in allowed:
                where = "DEPENDS" if public else "DEPENDS or PRIVATE_DEPENDS"
                problems.append(
                    f"{os.path.relpath(path, source_dir)} includes {header} of {module}, "
                    f"which vtk.module does not list in {where}")

for module in sorted((public_modules | private_modules) - used):
    problems.append(f"vtk.module lists {module}, which no file of Filters/ includes")

print(f"{len(module_of)} VTK headers known; Filters/ uses {len(used)} VTK modules: "
      + ", ".join(sorted(used)))
for problem in problems:
    print(problem)
sys.exit(1 if problems else 0)
