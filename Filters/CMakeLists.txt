# The module: thin VTK filter classes over a VTK-free algorithm core (Core/).
set(classes
  vtkMultiMaterialDecimate
  vtkMultiMaterialExtractMaterial
  vtkMultiMaterialImageReader
  vtkMultiMaterialMarchingCubes
  vtkMultiMaterialSmooth
  vtkMultiMaterialVolumeMeshWriter)

# The algorithm core, its own target (Core/CMakeLists.txt); the module links it privately.
add_subdirectory(Core)

# VTK-side helpers: the surface filters' input, the image reader's header checks and NRRD
# reader, the label table files and arrays and the text of VTK messages (the last two also
# used by the m3c tool).
set(private_sources
  LabelTableFiles.cxx
  MetaImageHeaderCheck.cxx
  NiftiHeaderCheck.cxx
  NrrdDeclaredShapeReader.cxx
  NrrdHeaderCheck.cxx
  PieceGhosts.cxx
  PieceSeams.cxx
  SurfaceInput.cxx
  VtkMessageText.cxx)
set(private_headers
  ImageHeaderChecks.h
  LabelList.h
  LabelTableFiles.h
  NrrdDeclaredShapeReader.h
  PieceGhosts.h
  PieceSeams.h
  SurfaceInput.h
  VtkMessageText.h)

vtk_module_add_module(MultiMaterial::FiltersMultiMaterial
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(MultiMaterial::FiltersMultiMaterial PRIVATE MultiMaterial::Core)
