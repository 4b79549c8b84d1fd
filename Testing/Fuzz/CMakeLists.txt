# libFuzzer harnesses (clang only): bytes -> label cubes / small volumes / images / image
# files -> the core and the filter, aborting on any violation of Documentation/Conventions.md. ctest
# runs each for a bounded time on a copy of its seed corpus and replays the stored
# regression inputs. See README.md for the build line.
if (NOT MULTIMATERIAL_BUILD_FUZZERS)
  return()
endif ()
if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "MULTIMATERIAL_BUILD_FUZZERS needs clang (libFuzzer); fuzzers not built.")
  return()
endif ()

find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel IOImage IOXML)

set(multimaterial_fuzz_seconds 40 CACHE STRING "Fuzzing time of each fuzz_<name> test")

set(multimaterial_fuzzers
  FuzzCubeCases
  FuzzFilterChain
  FuzzImageReaders)

foreach (name IN LISTS multimaterial_fuzzers)
  add_executable(${name} ${name}.cxx)
  # UBSan must abort (not just print) so that libFuzzer records the input.
  target_compile_options(${name} PRIVATE
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name}
    PRIVATE
      MultiMaterial::FiltersMultiMaterial
      MultiMaterial::Core
      MultiMaterialTestSupport
      VTK::CommonCore
      VTK::CommonDataModel
      VTK::CommonExecutionModel
      VTK::IOImage
      VTK::IOXML)
  vtk_module_autoinit(
    TARGETS ${name}
    MODULES MultiMaterial::FiltersMultiMaterial VTK::IOImage VTK::IOXML)

  set(work "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  # Fuzz a copy of the seed corpus: libFuzzer adds inputs to its corpus directory, and
  # the source tree must stay untouched.
  add_test(NAME fuzz_${name}
    COMMAND ${CMAKE_COMMAND}
      -DMODE=fuzz
      -DFUZZER=$<TARGET_FILE:${name}>
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
      -DWORK=${work}
      -DSECONDS=${multimaterial_fuzz_seconds}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake)
  # Replay the minimised inputs of past findings and the seeds, without fuzzing.
  add_test(NAME fuzz_${name}_regressions
    COMMAND ${CMAKE_COMMAND}
      -DMODE=replay
      -DFUZZER=$<TARGET_FILE:${name}>
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
      -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
      -DWORK=${work}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake)
  math(EXPR timeout "${multimaterial_fuzz_seconds} + 80")
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT ${timeout} LABELS fuzz)
  set_tests_properties(fuzz_${name}_regressions PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach ()
