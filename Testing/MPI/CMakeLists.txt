# The filters over MPI ranks through VTK's vtkMPIController (Debian's VTK is built with
# MPI), on 2 and 3 ranks; 3 ranks oversubscribe the 2 cores CI has.
find_program(MULTIMATERIAL_MPIEXEC mpiexec REQUIRED)
add_executable(TestPiecesMPI TestPiecesMPI.cxx)
target_include_directories(TestPiecesMPI PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx/Filters") # FilterChain.h
target_link_libraries(TestPiecesMPI
  PRIVATE
    MultiMaterial::FiltersMultiMaterial
    MultiMaterialTestSupport
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::ParallelCore
    VTK::ParallelMPI)
vtk_module_autoinit(TARGETS TestPiecesMPI MODULES MultiMaterial::FiltersMultiMaterial VTK::ParallelMPI)
foreach (ranks IN ITEMS 2 3)
  # --allow-run-as-root: CI runs as root, where Open MPI refuses to start without it.
  add_test(NAME pieces_mpi_${ranks}
    COMMAND "${MULTIMATERIAL_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
      $<TARGET_FILE:TestPiecesMPI>)
  set_tests_properties(pieces_mpi_${ranks} PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endforeach ()
