find_package(GTest REQUIRED)
include(GoogleTest)

# The test oracles, a library of their own (Support/).
add_subdirectory(Support)

# One GoogleTest program for the C++ suite: the core (no pipeline) and the filters.
add_executable(MultiMaterialTests
  # The core units, one file each (Filters/Core/<Unit>.cxx)
  Cxx/Core/TestCellCrossings.cxx
  Cxx/Core/TestCompressedLists.cxx
  Cxx/Core/TestCubeCases.cxx
  Cxx/Core/TestDisjointSets.cxx
  Cxx/Core/TestLabelGrid.cxx
  Cxx/Core/TestLabelTable.cxx
  Cxx/Core/TestLargeArrays.cxx
  Cxx/Core/TestMaterialClosure.cxx
  Cxx/Core/TestMaterialRegions.cxx
  Cxx/Core/TestMaterialSurface.cxx
  Cxx/Core/TestSlicerSegmentation.cxx
  Cxx/Core/TestVolumeMeshExport.cxx
  # The VTK classes, one file each, and the topics that span them
  Cxx/Filters/TestAtlases.cxx
  Cxx/Filters/TestBadInput.cxx
  Cxx/Filters/TestIntensityImages.cxx
  Cxx/Filters/TestMultiMaterialDecimate.cxx
  Cxx/Filters/TestMultiMaterialExtractMaterial.cxx
  Cxx/Filters/TestMultiMaterialImageReader.cxx
  Cxx/Filters/TestMultiMaterialMarchingCubes.cxx
  Cxx/Filters/TestMultiMaterialSmooth.cxx
  Cxx/Filters/FilterChain.h
  Cxx/Filters/TestPieces.cxx
  Cxx/Filters/TestRegression.cxx
  Cxx/Filters/TestSurfaceInput.cxx
  # The test oracles of Support/
  Cxx/Support/TestMeshChecks.cxx)
target_link_libraries(MultiMaterialTests
  PRIVATE
    MultiMaterial::FiltersMultiMaterial
    MultiMaterial::Core
    MultiMaterialTestSupport
    GTest::gtest_main
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::IOImage
    VTK::IOXML
    VTK::zlib) # gzip files for the image reader's tests
target_compile_definitions(MultiMaterialTests
  PRIVATE
    "MULTIMATERIAL_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\""
    "MULTIMATERIAL_FUZZ_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/Fuzz\""
    "MULTIMATERIAL_ATLAS_DIR=\"/usr/share/mricron/templates\"")
vtk_module_autoinit(
  TARGETS MultiMaterialTests
  MODULES
    MultiMaterial::FiltersMultiMaterial
    VTK::CommonCore
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::IOImage
    VTK::IOXML)
# The sanitizer build runs 5-10 times slower: the exhaustive case test
# (CubeCases.AllWeakOrderingsCloseEveryMaterial) took 900 s there under load.
if (CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  set(multimaterial_test_timeout 1800)
else ()
  set(multimaterial_test_timeout 900)
endif ()
gtest_discover_tests(MultiMaterialTests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT ${multimaterial_test_timeout})

add_subdirectory(Repository)
add_subdirectory(Tool)
if (TARGET m3c AND TARGET VTK::ParallelMPI)
  add_subdirectory(MPI)
endif ()
if (MULTIMATERIAL_WRAP_PYTHON AND TARGET m3c)
  add_subdirectory(Python) # compares with the tool's output
endif ()
add_subdirectory(Fuzz) # only with MULTIMATERIAL_BUILD_FUZZERS and clang
if (MULTIMATERIAL_BUILD_BENCHMARK)
  add_subdirectory(Benchmark)
endif ()
