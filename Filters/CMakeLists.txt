# The module: thin VTK filter classes over a VTK-free algorithm core (Core/).
set(classes
  vtkMultiMaterialDecimate
  vtkMultiMaterialImageReader
  vtkMultiMaterialMarchingCubes
  vtkMultiMaterialSmooth
  vtkMultiMaterialVolumeMeshWriter)

set(core_sources
  Core/CellCrossings.cxx
  Core/CubeCases.cxx
  Core/Decimation.cxx
  Core/LabelGrid.cxx
  Core/LabelTable.cxx
  Core/MaterialClosure.cxx
  Core/MaterialRegions.cxx
  Core/MeshMeasures.cxx
  Core/NodeClassification.cxx
  Core/SurfaceExtraction.cxx
  Core/SurfaceSmoothing.cxx
  Core/VolumeMeshExport.cxx)

set(core_headers
  Core/CellCrossings.h
  Core/CompressedLists.h
  Core/CubeCases.h
  Core/Decimation.h
  Core/LabelGrid.h
  Core/LabelTable.h
  Core/LargeArrays.h
  Core/MaterialClosure.h
  Core/MaterialRegions.h
  Core/MeshMeasures.h
  Core/NodeClassification.h
  Core/SurfaceExtraction.h
  Core/SurfaceSmoothing.h
  Core/Vector3.h
  Core/VolumeMeshExport.h
  Core/WallClock.h)

# VTK-side helpers: the surface filters' input, the image reader's header checks, the
# label table files and arrays and the text of VTK messages (the last two also used by the
# m3c tool).
set(private_sources
  LabelTableFiles.cxx
  MetaImageHeaderCheck.cxx
  NiftiHeaderCheck.cxx
  NrrdHeaderCheck.cxx
  SurfaceInput.cxx
  VtkMessageText.cxx)
set(private_headers
  ImageHeaderChecks.h
  LabelTableFiles.h
  SurfaceInput.h
  VtkMessageText.h)

vtk_module_add_module(MultiMaterial::FiltersMultiMaterial
  CLASSES ${classes}
  SOURCES ${core_sources} ${private_sources}
  PRIVATE_HEADERS ${core_headers} ${private_headers})

# The core headers are used by the unit tests and the tool from the build tree.
vtk_module_include(MultiMaterial::FiltersMultiMaterial
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
