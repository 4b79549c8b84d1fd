# Plain timing programs (not tests, not registered with ctest), at build/bin/:
# BenchmarkExtraction compares M3C with VTK's discrete flying edges on label images,
# BenchmarkSmoothing the smoothing filter with VTK's windowed-sinc smoother,
# BenchmarkDecimation the decimation filter with vtkQuadricDecimation, BenchmarkPieces the
# surface in pieces (m3c --memory-limit, MPI ranks).
add_library(BenchmarkCommon STATIC BenchmarkCommon.cxx)
target_include_directories(BenchmarkCommon PUBLIC ${PROJECT_SOURCE_DIR}/Tools) # KeepFreedMemory.h
target_link_libraries(BenchmarkCommon
  PUBLIC
    VTK::CommonCore
    VTK::CommonDataModel
  PRIVATE
    VTK::CommonExecutionModel
    VTK::IOImage # NIfTI and MetaImage readers
    VTK::IOXML)  # .vti input

set(benchmark_modules
  MultiMaterial::FiltersMultiMaterial
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::FiltersCore    # vtkWindowedSincPolyDataFilter, vtkQuadricDecimation
  VTK::FiltersGeneral # vtkDiscreteFlyingEdges3D
  VTK::IOImage
  VTK::IOXML)
foreach (benchmark IN ITEMS BenchmarkExtraction BenchmarkSmoothing BenchmarkDecimation)
  add_executable(${benchmark} ${benchmark}.cxx)
  target_link_libraries(${benchmark} PRIVATE BenchmarkCommon MultiMaterial::Core ${benchmark_modules})
  vtk_module_autoinit(TARGETS ${benchmark} MODULES ${benchmark_modules})
  set_target_properties(${benchmark} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endforeach ()
# BenchmarkDecimation audits its results with the test suite's mesh checks.
target_link_libraries(BenchmarkDecimation PRIVATE MultiMaterialTestSupport)

# BenchmarkPieces runs m3c in pieces at scale and the filters on MPI ranks.
if (TARGET VTK::ParallelMPI)
  add_executable(BenchmarkPieces BenchmarkPieces.cxx)
  target_link_libraries(BenchmarkPieces
    PRIVATE BenchmarkCommon MultiMaterialTestSupport ${benchmark_modules} VTK::ParallelCore VTK::ParallelMPI)
  vtk_module_autoinit(TARGETS BenchmarkPieces MODULES ${benchmark_modules} VTK::ParallelMPI)
  set_target_properties(BenchmarkPieces PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif ()
