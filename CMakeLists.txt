# Multi-material surface meshing for segmented images (M3C, Wu & Sullivan 2003).
#
# Standalone build: scans Filters/vtk.module and builds it as an external VTK module
# against an installed VTK (Debian's VTK 9.1, or ParaView 5.11's VTK 9.2 for the plugin).
# Inside a VTK source tree the top-level vtk.module makes this a remote module instead.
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

find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath
  FiltersCore FiltersGeneral IOCore IOImage IOXML IOLegacy IOGeometry)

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

if (MULTIMATERIAL_BUILD_TOOL)
  add_subdirectory(Tools)
endif ()

if (MULTIMATERIAL_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
