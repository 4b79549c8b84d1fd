# The m3c command-line tool: label image in, multi-material surface out. One file per
# job (m3c.cxx lists them); the option parser is CLI11 and the --stats and --gltf
# JSON nlohmann/json (Debian: libcli11-dev, nlohmann-json3-dev, both header-only).
find_package(CLI11 2 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)

add_executable(m3c
  m3c.cxx
  Analysis.cxx
  CommandLine.cxx
  FileOutput.cxx
  GltfOutput.cxx
  Input.cxx
  MemoryPlan.cxx
  Meshing.cxx
  Messages.cxx
  PlainFormats.cxx
  ProgressBar.cxx
  Screenshot.cxx
  SplitOutput.cxx
  StatsJson.cxx
  Summary.cxx
  SurfaceArrays.cxx
  SurfaceWriters.cxx
  VolumeMeshInputs.cxx
  VtkMessages.cxx)
target_compile_definitions(m3c PRIVATE "M3C_VERSION=\"${PROJECT_VERSION}\"")
set(m3c_modules
  MultiMaterial::FiltersMultiMaterial
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::FiltersGeneral # --pieces: vtkPolyDataStreamer
  VTK::IOCore
  VTK::IOLegacy
  VTK::IOGeometry
  VTK::IOXML
  # --screenshot
  VTK::IOImage
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2)
target_link_libraries(m3c PRIVATE ${m3c_modules} MultiMaterial::Core CLI11::CLI11 nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS m3c MODULES ${m3c_modules})

install(TARGETS m3c RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
