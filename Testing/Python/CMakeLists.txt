# The Python package with Debian's /usr/bin/python3 (python3-vtk9), from the build tree.
set(python_environment
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${MULTIMATERIAL_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}"
  "LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")

add_test(NAME python_package
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_python_package.py $<TARGET_FILE:m3c>)
add_test(NAME python_example_mesh_atlas
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh_atlas_example.py
    ${PROJECT_SOURCE_DIR}/Documentation/examples/mesh_atlas.py
    /usr/share/mricron/templates/aal.nii.gz
    ${PROJECT_SOURCE_DIR}/Data/Baseline/atlas-counts.txt
    ${CMAKE_CURRENT_BINARY_DIR}/aal-example.vtp)
add_test(NAME python_example_stream_large_image
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_stream_example.py
    ${PROJECT_SOURCE_DIR}/Documentation/examples/stream_large_image.py
    /usr/share/mricron/templates/aal.nii.gz $<TARGET_FILE:m3c> ${CMAKE_CURRENT_BINARY_DIR}/stream)
set_tests_properties(python_package python_example_mesh_atlas python_example_stream_large_image
  PROPERTIES
  ENVIRONMENT "${python_environment}" TIMEOUT 300 LABELS python)
