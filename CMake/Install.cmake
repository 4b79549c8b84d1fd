# What `cmake --install` and the .deb add to what vtk_module_build installs (the VTK tree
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

# The licence where Debian keeps one per package.
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE"
  DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/multimaterial"
  RENAME copyright
  COMPONENT runtime)

# The .deb (`cpack` in this tree): everything this tree installs, and the plugin with its
# own copy of the module from the plugin tree, built against ParaView's VTK 9.2.
set(MULTIMATERIAL_PARAVIEW_BUILD_DIR "${CMAKE_BINARY_DIR}-paraview" CACHE PATH
  "The plugin tree whose plugin the .deb carries (build-paraview/ next to build/)")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME multimaterial)
set(CPACK_PACKAGE_CONTACT "MultiMaterial maintainers <maintainers@users.noreply.multimaterial.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "multi-material marching cubes (M3C) for VTK 9.1 and ParaView 5.11")
set(CPACK_PACKAGE_DESCRIPTION
  "One shared surface for every label of a segmented image, in which every material is closed and every interface exists once. The VTK module MultiMaterial::FiltersMultiMaterial with its headers and CMake package, the Python package multimaterial for python3-vtk9, the m3c command-line tool and the ParaView plugin MultiMaterial.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_CMAKE_PROJECTS
  "${CMAKE_BINARY_DIR};MultiMaterial;ALL;/"
  "${MULTIMATERIAL_PARAVIEW_BUILD_DIR};MultiMaterialPlugins;paraview_plugins;/")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The module and m3c link Debian's VTK 9.1 (libvtk9.1, the Python package python3-vtk9
# for Python 3.11); the plugin links ParaView 5.11's own libraries (package paraview).
set(multimaterial_package_depends
  "libvtk9.1 (>= 9.1.0)" "libvtk9.1 (<< 9.2)"
  "python3-vtk9 (>= 9.1.0)" "python3-vtk9 (<< 9.2)"
  "python3 (>= 3.11)" "python3 (<< 3.12)"
  "paraview (>= 5.11.0)" "paraview (<< 5.12)"
  libc6 libstdc++6 libgcc-s1)
list(JOIN multimaterial_package_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
# C++ projects that find_package(MultiMaterial) need VTK's CMake files and headers.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS libvtk9-dev)
include(CPack)
