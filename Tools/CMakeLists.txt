# The m3c command-line tool: label image in, multi-material surface out.
# MaterialClosure and MeshMeasures (Filters/Core) come with the module library.
add_executable(m3c m3c.cxx Screenshot.cxx)
target_compile_definitions(m3c PRIVATE "M3C_VERSION=\"${PROJECT_VERSION}\"")
set(m3c_modules
  MultiMaterial::FiltersMultiMaterial
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOImage
  VTK::IOXML
  VTK::IOLegacy
  VTK::IOGeometry
  # --screenshot
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2)
target_link_libraries(m3c PRIVATE ${m3c_modules})
vtk_module_autoinit(TARGETS m3c MODULES ${m3c_modules})

install(TARGETS m3c RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
