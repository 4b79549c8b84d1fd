# Tests of the repository itself, run with Debian's Python.

# Every Markdown document a file cites is in the repository (a clone reads on its own).
add_test(NAME repository_markdown_references
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_markdown_references.py
    ${PROJECT_SOURCE_DIR})
set_tests_properties(repository_markdown_references PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

# One vtk.module, naming every VTK module that the sources include (the installed VTK
# lists each module's headers).
add_test(NAME repository_module_dependencies
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_module_dependencies.py
    ${PROJECT_SOURCE_DIR} "${VTK_DIR}/VTK-vtk-module-properties.cmake")
set_tests_properties(repository_module_dependencies PROPERTIES TIMEOUT 60)

# The core includes only vtkSMPTools of VTK, links only VTK::CommonCore, and the module does
# not re-export it.
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/core-links.txt"
  CONTENT "$<TARGET_PROPERTY:MultiMaterialCore,LINK_LIBRARIES>\n$<TARGET_PROPERTY:MultiMaterialCore,INTERFACE_LINK_LIBRARIES>\n")
add_test(NAME repository_core_boundary
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_core_boundary.py
    ${PROJECT_SOURCE_DIR} "${CMAKE_CURRENT_BINARY_DIR}/core-links.txt"
    $<TARGET_FILE:MultiMaterialCore> $<TARGET_FILE:MultiMaterial::FiltersMultiMaterial>)
set_tests_properties(repository_core_boundary PROPERTIES TIMEOUT 60)
