# pvbatch tests of the plugin and of the Python package built against ParaView's VTK.
# ParaView's Python modules come from the unpacked python3-paraview (ParaView_PREFIX_PATH,
# see Scripts/paraview-prefix.sh); pvbatch needs an X display to render, hence a virtual
# one (Testing/Support/virtual-display.sh); the MPI tests run two and three ranks.
find_program(MULTIMATERIAL_PVBATCH pvbatch REQUIRED)
find_program(MULTIMATERIAL_XVFB Xvfb REQUIRED)
set(virtual_display "${PROJECT_SOURCE_DIR}/Testing/Support/virtual-display.sh")
find_program(MULTIMATERIAL_MPIEXEC mpiexec REQUIRED)
# ParaView_DIR is <libdir>/cmake/paraview-5.11; ParaView's own plugins are in <libdir>.
get_filename_component(paraview_libdir "${ParaView_DIR}/../.." ABSOLUTE)
set(paraview_plugins_dir "${paraview_libdir}/${PARAVIEW_PLUGIN_SUBDIR}")
set(work_dir "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${work_dir}")

add_test(NAME paraview_plugin_serial
  COMMAND "${virtual_display}" 1024x768x24 "${MULTIMATERIAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_serial.py"
    $<TARGET_FILE:MultiMaterial> "${paraview_plugins_dir}"
    /usr/share/mricron/templates/aal.nii.gz "${PROJECT_SOURCE_DIR}/Data/Baseline/atlas-counts.txt"
    "${work_dir}")
set_tests_properties(paraview_plugin_serial PROPERTIES FIXTURES_SETUP paraview_serial_surface)

# On 2 and 3 ranks; --allow-run-as-root: CI runs as root, where Open MPI refuses to start
# without it; --oversubscribe: 3 ranks on the 2 cores CI has.
foreach (ranks IN ITEMS 2 3)
  add_test(NAME paraview_plugin_mpi_${ranks}
    COMMAND "${MULTIMATERIAL_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
      "${MULTIMATERIAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_mpi.py"
      $<TARGET_FILE:MultiMaterial> /usr/share/mricron/templates/aal.nii.txt "${work_dir}")
  set_tests_properties(paraview_plugin_mpi_${ranks} PROPERTIES
    FIXTURES_REQUIRED paraview_serial_surface)
  list(APPEND paraview_mpi_tests paraview_plugin_mpi_${ranks})
endforeach ()

# The checked image reader on the compressed atlas and on a malformed header.
add_test(NAME paraview_plugin_reader
  COMMAND "${MULTIMATERIAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_reader.py"
    $<TARGET_FILE:MultiMaterial> /usr/share/mricron/templates/aal.nii.gz
    "${PROJECT_SOURCE_DIR}/Data/Baseline/atlas-counts.txt" "${work_dir}")

set(paraview_tests paraview_plugin_serial ${paraview_mpi_tests} paraview_plugin_reader)
set(python_path "${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
if (MULTIMATERIAL_WRAP_PYTHON)
  # The package's own test, with ParaView's VTK this time.
  add_test(NAME paraview_python_package
    COMMAND "${MULTIMATERIAL_PVBATCH}" "${PROJECT_SOURCE_DIR}/Testing/Python/test_python_package.py")
  list(APPEND paraview_tests paraview_python_package)
  string(APPEND python_path ":${CMAKE_BINARY_DIR}/${MULTIMATERIAL_PYTHONPATH}")
endif ()
set_tests_properties(${paraview_tests} PROPERTIES
  ENVIRONMENT
    "PYTHONPATH=${python_path}:${CMAKE_CURRENT_SOURCE_DIR}:${PROJECT_SOURCE_DIR}/Testing/Python"
  TIMEOUT 600
  LABELS paraview)
