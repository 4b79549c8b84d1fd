# End-to-end tests of the m3c command-line tool, run with Debian's Python (python3-vtk9
# and numpy build the input images).
if (TARGET m3c)
  add_test(NAME m3c_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_cli PROPERTIES TIMEOUT 600)
  add_test(NAME m3c_bad_input
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_bad_input.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_bad_input PROPERTIES TIMEOUT 300)
  add_test(NAME m3c_decimate
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_decimate.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_decimate PROPERTIES TIMEOUT 300)
  add_test(NAME m3c_export
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_export.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_export PROPERTIES TIMEOUT 600)
  add_test(NAME m3c_label_table
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_label_table.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_label_table PROPERTIES TIMEOUT 600)
  add_test(NAME m3c_split
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_split.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_split PROPERTIES TIMEOUT 600)
  add_test(NAME m3c_pieces
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_pieces.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_pieces PROPERTIES TIMEOUT 900)
  add_test(NAME m3c_seg_nrrd
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_seg_nrrd.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_seg_nrrd PROPERTIES TIMEOUT 600)
  add_test(NAME m3c_gltf
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_gltf.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_gltf PROPERTIES TIMEOUT 600)
  # Rendering needs an X display: a virtual one, with 24-bit colour.
  find_program(MULTIMATERIAL_XVFB Xvfb REQUIRED)
  add_test(NAME m3c_screenshot
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/Support/virtual-display.sh" 1280x1024x24
      /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_screenshot.py $<TARGET_FILE:m3c>)
  set_tests_properties(m3c_screenshot PROPERTIES TIMEOUT 300)
  # The filters' defaults: the classes (through the Python package), the plugin XML and
  # --help agree.
  if (MULTIMATERIAL_WRAP_PYTHON)
    add_test(NAME m3c_defaults
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_m3c_defaults.py $<TARGET_FILE:m3c>
        ${PROJECT_SOURCE_DIR}/Plugin/MultiMaterial.xml)
    set_tests_properties(m3c_defaults PROPERTIES TIMEOUT 60
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MULTIMATERIAL_PYTHONPATH};LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
  endif ()
endif ()
