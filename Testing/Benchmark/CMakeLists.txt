# BenchmarkExtraction: a plain timing program (not a test, not registered with ctest) that
# compares M3C with VTK's discrete flying edges on label images.
add_executable(BenchmarkExtraction BenchmarkExtraction.cxx)
target_link_libraries(BenchmarkExtraction
  PRIVATE
    MultiMaterial::FiltersMultiMaterial
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersGeneral # vtkDiscreteFlyingEdges3D
    VTK::IOImage        # NIfTI and MetaImage readers
    VTK::IOXML)         # .vti input
vtk_module_autoinit(
  TARGETS BenchmarkExtraction
  MODULES
    MultiMaterial::FiltersMultiMaterial
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersGeneral
    VTK::IOImage
    VTK::IOXML)
# Documented location: build/bin/BenchmarkExtraction.
set_target_properties(BenchmarkExtraction PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# BenchmarkDecimation: vtkMultiMaterialDecimate against vtkQuadricDecimation, and the
# contract of the 95% result (uses the test suite's mesh checks).
add_executable(BenchmarkDecimation
  BenchmarkDecimation.cxx
  ../Cxx/DecimationChecks.cxx
  ../Cxx/MeshChecks.cxx)
target_include_directories(BenchmarkDecimation PRIVATE ../Cxx)
target_link_libraries(BenchmarkDecimation
  PRIVATE
    MultiMaterial::FiltersMultiMaterial
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersCore  # vtkQuadricDecimation
    VTK::IOImage
    VTK::IOXML)
vtk_module_autoinit(
  TARGETS BenchmarkDecimation
  MODULES
    MultiMaterial::FiltersMultiMaterial
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersCore
    VTK::IOImage
    VTK::IOXML)
set_target_properties(BenchmarkDecimation PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
