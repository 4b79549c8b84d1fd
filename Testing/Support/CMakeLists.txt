# The test oracles, written apart from the filters so that a test does not grade a filter
# with its own logic: the contract checks (MeshChecks), the decimation measures
# (DecimationChecks), the baseline comparison, the cube-case checks and the test images.
# Used by the GoogleTest program, the decimation benchmark and the fuzzers.
add_library(MultiMaterialTestSupport STATIC
  BaselineCompare.cxx
  DecimationChecks.cxx
  MeshChecks.cxx
  TestImages.cxx)
target_include_directories(MultiMaterialTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MultiMaterialTestSupport
  PUBLIC
    MultiMaterial::Core # MeshChecks.h and CaseChecks.h use core types
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath # vtkMatrix3x3 of TestImages.h
  PRIVATE
    VTK::IOImage # the atlases (NIfTI)
    VTK::IOXML)  # the baselines (.vtp)
target_compile_definitions(MultiMaterialTestSupport
  PRIVATE "MULTIMATERIAL_ATLAS_DIR=\"/usr/share/mricron/templates\"")
