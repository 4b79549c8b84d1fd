# The module: thin VTK filter classes over a VTK-free algorithm core (Core/).
set(classes
  vtkMultiMaterialMarchingCubes
  vtkMultiMaterialVolumeMeshWriter)

set(core_sources
  Core/CubeCases.cxx
  Core/LabelGrid.cxx
  Core/MaterialClosure.cxx
  Core/MeshMeasures.cxx
  Core/NodeClassification.cxx
  Core/SurfaceExtraction.cxx
  Core/VolumeMeshExport.cxx)

set(core_headers
  Core/CubeCases.h
  Core/LabelGrid.h
  Core/MaterialClosure.h
  Core/MeshMeasures.h
  Core/NodeClassification.h
  Core/SurfaceExtraction.h
  Core/VolumeMeshExport.h)

vtk_module_add_module(MultiMaterial::FiltersMultiMaterial
  CLASSES ${classes}
  SOURCES ${core_sources}
  PRIVATE_HEADERS ${core_headers})

# The core headers are used by the unit tests and the tool from the build tree.
vtk_module_include(MultiMaterial::FiltersMultiMaterial
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
