# The algorithm core: plain C++ on arrays, no VTK pipeline; only vtkSMPTools (VTK::CommonCore)
# for its threads. A static library of position-independent code, linked into the module
# and by every program that calls the core itself (the tests, the benchmarks, m3c).
# Testing/Repository/test_core_boundary.py keeps its includes and links to these.
add_library(MultiMaterialCore STATIC
  CellCrossings.cxx
  CubeCases.cxx
  Decimation.cxx
  DecimationCosts.cxx
  DecimationGuard.cxx
  DecimationMesh.cxx
  DecimationRegions.cxx
  DecimationRules.cxx
  LabelGrid.cxx
  LabelTable.cxx
  MaterialClosure.cxx
  MaterialRegions.cxx
  MaterialSurface.cxx
  MeshMeasures.cxx
  NodeClassification.cxx
  SlicerSegmentation.cxx
  SurfaceExtraction.cxx
  SurfaceSmoothing.cxx
  TriangleContact.cxx
  VolumeMeshExport.cxx)
add_library(MultiMaterial::Core ALIAS MultiMaterialCore)
target_include_directories(MultiMaterialCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(MultiMaterialCore PUBLIC VTK::CommonCore)
target_compile_features(MultiMaterialCore PUBLIC cxx_std_17)
# Hidden symbols: the module links the core privately and does not re-export it, so a
# program that links both the module and the core holds one visible copy of each core
# symbol (its own), and AddressSanitizer's one-definition check stays quiet.
set_target_properties(MultiMaterialCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The module's install export names its private static dependency (for a static module
# build, where consumers link the core too), so the core joins the module's export set.
_vtk_module_install(MultiMaterialCore)
