# Multi-material surface meshing for segmented images (M3C, Wu & Sullivan 2003).
#
# Standalone build, one of two trees from the same Filters/ sources:
# - the VTK tree (default): Filters/vtk.module as an external VTK module against an
#   installed VTK (Debian's VTK 9.1), its Python package, the m3c tool and the tests;
# - the plugin tree (MULTIMATERIAL_BUILD_PARAVIEW_PLUGIN=ON): the ParaView 5.11 plugin of
#   Plugin/, which builds the module against ParaView's own VTK 9.2, and its tests.
# Inside a VTK source tree the top-level vtk.module (a link to Filters/vtk.module, so the
# two cannot differ) makes this a remote module instead.
#
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)

if (NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # Built by VTK as a remote module: VTK scanned the top-level vtk.module and added this
  # folder; the module's sources live in Filters/.
  add_subdirectory(Filters)
  return()
endif ()

project(MultiMaterial VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

option(BUILD_SHARED_LIBS "Build the module as a shared library (needed by the Python wrapping)" ON)
option(MULTIMATERIAL_BUILD_TESTING "Build the GoogleTest suite" ON)
option(MULTIMATERIAL_BUILD_BENCHMARK "Build the benchmark program" ON)
option(MULTIMATERIAL_BUILD_TOOL "Build the m3c command-line tool" ON)
option(MULTIMATERIAL_BUILD_FUZZERS "Build the libFuzzer harnesses (needs clang; see Testing/Fuzz)" OFF)
option(MULTIMATERIAL_WRAP_PYTHON "Build the Python package `multimaterial`" ON)
option(MULTIMATERIAL_BUILD_PARAVIEW_PLUGIN
  "Make this tree the ParaView plugin tree (set ParaView_DIR) instead of the VTK tree" OFF)

if (MULTIMATERIAL_BUILD_PARAVIEW_PLUGIN)
  # The plugin builds the module itself (paraview_add_plugin scans Filters/vtk.module).
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS multimaterial_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${multimaterial_plugins}
    TARGET MultiMaterialPlugins
    INSTALL_EXPORT MultiMaterialPlugins
    # One component holds the plugin and its copy of the module (what the .deb takes);
    # the module's headers come from the VTK tree.
    PLUGINS_COMPONENT paraview_plugins
    INSTALL_HEADERS OFF
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/multimaterial-paraview"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
  if (MULTIMATERIAL_WRAP_PYTHON) # the same package for pvpython and pvbatch
    set(multimaterial_modules MultiMaterial::FiltersMultiMaterial)
    add_subdirectory(Wrapping/Python)
  endif ()
  if (MULTIMATERIAL_BUILD_TESTING)
    enable_testing()
    add_subdirectory(Testing/ParaView)
  endif ()
  return()
endif ()

set(multimaterial_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath
  FiltersCore FiltersGeneral IOCore IOImage IOXML IOLegacy IOGeometry ParallelCore zlib)
if (MULTIMATERIAL_WRAP_PYTHON)
  list(APPEND multimaterial_vtk_components Python WrappingPythonCore)
endif ()
if (MULTIMATERIAL_BUILD_TOOL)
  list(APPEND multimaterial_vtk_components # m3c --screenshot
    InteractionStyle RenderingCore RenderingFreeType RenderingOpenGL2)
endif ()
find_package(VTK REQUIRED COMPONENTS ${multimaterial_vtk_components}
  OPTIONAL_COMPONENTS ParallelMPI) # the MPI test program

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES MultiMaterial::FiltersMultiMaterial
  PROVIDES_MODULES multimaterial_modules
  ENABLE_TESTS OFF)

vtk_module_build(
  MODULES ${multimaterial_modules}
  INSTALL_EXPORT MultiMaterial
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/multimaterial"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/multimaterial"
  LIBRARY_NAME_SUFFIX ""
  VERSION "${PROJECT_VERSION}"
  SOVERSION "1")

if (MULTIMATERIAL_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

if (MULTIMATERIAL_BUILD_TOOL)
  add_subdirectory(Tools)
endif ()

include(CMake/Install.cmake)

if (MULTIMATERIAL_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
  # Installing needs the whole tree built; the sanitizer and fuzz trees, which build no
  # tool, build only their test programs.
  if (MULTIMATERIAL_BUILD_TOOL)
    add_subdirectory(Testing/Install)
  endif ()
endif ()
