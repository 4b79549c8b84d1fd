# What `cmake --install` adds to what vtk_module_build installs (the VTK tree
# only; see Documentation/Installing.md).
#
# SPDX-License-Identifier: BSD-3-Clause

# find_package(MultiMaterial): vtk_module_build installs the module's targets and
# properties but no package config file. The VTK modules to find are read from the
# module itself, so vtk.module stays the one list of them.
include(CMakePackageConfigHelpers)
set(multimaterial_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/multimaterial")
set(multimaterial_vtk_dependencies)
foreach (kind IN ITEMS depends private_depends)
  vtk_module_get_property(MultiMaterial::FiltersMultiMaterial
    PROPERTY "INTERFACE_vtk_module_${kind}"
    VARIABLE modules)
  list(TRANSFORM modules REPLACE "^VTK::" "")
  list(APPEND multimaterial_vtk_dependencies ${modules})
endforeach ()
list(JOIN multimaterial_vtk_dependencies " " multimaterial_vtk_dependencies)
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/MultiMaterialConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${multimaterial_cmake_destination}/MultiMaterialConfig.cmake"
  INSTALL_DESTINATION "${multimaterial_cmake_destination}"
  NO_SET_AND_CHECK_MACRO)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${multimaterial_cmake_destination}/MultiMaterialConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${multimaterial_cmake_destination}/MultiMaterialConfig.cmake"
    "${CMAKE_BINARY_DIR}/${multimaterial_cmake_destination}/MultiMaterialConfigVersion.cmake"
  DESTINATION "${multimaterial_cmake_destination}"
  COMPONENT development)
