# install_downstream: `cmake --install` of this tree into a fresh prefix, then the project
# of Downstream/ configured, built and run against that prefix alone (RunDownstream.cmake).
add_test(NAME install_downstream
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_TREE=${CMAKE_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Downstream"
    "-DVTK_DIR=${VTK_DIR}"
    "-DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    "-DPHANTOM=${PROJECT_SOURCE_DIR}/Data/four_junction.vti"
    "-DBASELINE=${PROJECT_SOURCE_DIR}/Data/Baseline/four_junction.vtp"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDownstream.cmake")
set_tests_properties(install_downstream PROPERTIES TIMEOUT 300 LABELS install)
