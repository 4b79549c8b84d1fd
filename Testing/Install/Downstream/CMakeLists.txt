# A project outside this repository's build, as a user writes one: it finds the installed
# module with find_package (CMAKE_PREFIX_PATH = the install prefix) and nothing else, so
# the package config file alone must bring the VTK the module needs (vtk_module_autoinit
# included).
#
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(MultiMaterialDownstream LANGUAGES C CXX)

find_package(MultiMaterial 0.1 REQUIRED)

add_executable(downstream main.cxx)
target_compile_features(downstream PRIVATE cxx_std_17)
target_link_libraries(downstream PRIVATE MultiMaterial::FiltersMultiMaterial)
vtk_module_autoinit(TARGETS downstream MODULES MultiMaterial::FiltersMultiMaterial)
