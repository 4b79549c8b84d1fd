# The Python package `multimaterial`: the wrapped module plus an __init__.py that exports
# every class of it, so a class added to Filters/CMakeLists.txt needs nothing here, and
# the pure-Python module label_names (material names in colour legends).
# In the build tree the package lands in build/${MULTIMATERIAL_PYTHONPATH} (the folder
# to put on PYTHONPATH); `cmake --install` puts it where VTK keeps its own Python modules
# (Debian: lib/python3/dist-packages).
if (DEFINED VTK_PYTHONPATH)
  set(multimaterial_python_destination "${VTK_PYTHONPATH}")
else ()
  vtk_module_python_default_destination(multimaterial_python_destination)
endif ()
set(MULTIMATERIAL_PYTHONPATH "${multimaterial_python_destination}" CACHE INTERNAL
  "Python module folder, relative to the build tree and to the install prefix")

vtk_module_wrap_python(
  MODULES ${multimaterial_modules}
  TARGET MultiMaterial::Python
  PYTHON_PACKAGE multimaterial
  MODULE_DESTINATION "${multimaterial_python_destination}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  INSTALL_EXPORT MultiMaterialPython)

set(package_dir "${multimaterial_python_destination}/multimaterial")
# The installed extension finds the module library relative to itself, wherever the
# prefix is.
file(RELATIVE_PATH package_to_libdir "/${package_dir}" "/${CMAKE_INSTALL_LIBDIR}")
set_property(TARGET vtkFiltersMultiMaterialPython PROPERTY INSTALL_RPATH "$ORIGIN/${package_to_libdir}")
file(GENERATE
  OUTPUT "${CMAKE_BINARY_DIR}/${package_dir}/__init__.py"
  CONTENT [[
"""Multi-material surface meshing of label images (M3C, Wu and Sullivan 2003) for VTK.

    from multimaterial import vtkMultiMaterialMarchingCubes

multimaterial.label_names puts the names of a label table in VTK's and ParaView's legends.
"""
from .vtkFiltersMultiMaterial import *
]])
configure_file(label_names.py "${CMAKE_BINARY_DIR}/${package_dir}/label_names.py" COPYONLY)
install(FILES "${CMAKE_BINARY_DIR}/${package_dir}/__init__.py"
  "${CMAKE_BINARY_DIR}/${package_dir}/label_names.py" DESTINATION "${package_dir}")
