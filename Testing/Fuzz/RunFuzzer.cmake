# Runs one libFuzzer harness for ctest (see CMakeLists.txt).
#   MODE=fuzz:   copy SEEDS into WORK/corpus, fuzz it for SECONDS.
#   MODE=replay: run every file of REGRESSIONS and SEEDS once.
# Crash inputs go to WORK/artifacts/.
cmake_minimum_required(VERSION 3.16)

file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/artifacts")
set(common -timeout=10 -rss_limit_mb=2048 "-artifact_prefix=${WORK}/artifacts/")
# UBSan reports must stop the run; the harness flags already make them fatal.
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
# Leaks in VTK's bundled readers are not ours to fix; ours still fail the run.
set(ENV{LSAN_OPTIONS} "suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp:print_suppressions=0")

if (MODE STREQUAL "fuzz")
  file(GLOB seeds "${SEEDS}/*")
  if (seeds)
    file(COPY ${seeds} DESTINATION "${WORK}/corpus")
  endif ()
  execute_process(
    COMMAND "${FUZZER}" "${WORK}/corpus" -max_total_time=${SECONDS} -print_final_stats=1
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
