# Runs one libFuzzer harness for ctest (see CMakeLists.txt).
#   MODE=fuzz:   copy SEEDS into WORK/corpus, fuzz it for SECONDS.
#   MODE=replay: run every file of REGRESSIONS and SEEDS once.
# Crash inputs go to WORK/artifacts/.
cmake_minimum_required(VERSION 3.16)

file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/artifacts")
set(common -timeout=10 -rss_limit_mb=2048 "-artifact_prefix=${WORK}/artifacts/")
# UBSan reports must stop the run; the harness flags already make them fatal.
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
# Leaks in VTK's readers are not ours to fix; ours still fail the run. The suppressions
# name VTK functions, which Debian builds without frame pointers: unwind allocations the
# slow way so that their stacks reach those functions.
set(ENV{LSAN_OPTIONS} "suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp:print_suppressions=0")
set(ENV{ASAN_OPTIONS} "fast_unwind_on_malloc=0")

if (MODE STREQUAL "fuzz")
  file(GLOB seeds "${SEEDS}/*")
  if (seeds)
    file(COPY ${seeds} DESTINATION "${WORK}/corpus")
  endif ()
  # A fixed seed: from the same seeds a run takes the same path, so CI does not turn red
  # on a finding of its own luck; fuzzing by hand (README.md) explores with random seeds.
  execute_process(
    COMMAND "${FUZZER}" "${WORK}/corpus" -max_total_time=${SECONDS} -seed=1 -print_final_stats=1
      ${common}
    RESULT_VARIABLE result)
elseif (MODE STREQUAL "replay")
  file(GLOB inputs "${REGRESSIONS}/*" "${SEEDS}/*")
  list(FILTER inputs EXCLUDE REGEX "/README[^/]*$")
  if (NOT inputs)
    message(STATUS "No inputs to replay.")
    return()
  endif ()
  # Files given on the command line are run once each, without fuzzing.
  execute_process(COMMAND "${FUZZER}" ${common} ${inputs} RESULT_VARIABLE result)
else ()
  message(FATAL_ERROR "MODE must be fuzz or replay")
endif ()

if (NOT result EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${result}); inputs in ${WORK}/artifacts/")
endif ()
