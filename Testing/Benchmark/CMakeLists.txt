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
