# cmake -P driver of the install_downstream test (see CMakeLists.txt next to it).
#
# SPDX-License-Identifier: BSD-3-Clause
function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result})")
  endif ()
endfunction ()

set(prefix "${WORK_DIR}/prefix")
set(downstream_build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")

run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_TREE}" --prefix "${prefix}")
# CMAKE_PREFIX_PATH as a user sets it; VTK_DIR so that the same VTK is found.
run("configuring the downstream project"
  "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${downstream_build}" -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DVTK_DIR=${VTK_DIR}"
  "-DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER}")
# The module must come from the prefix: not from the build tree, nor from a copy in /usr.
file(STRINGS "${downstream_build}/CMakeCache.txt" found REGEX "^MultiMaterial_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found "${found}")
file(REAL_PATH "${prefix}" real_prefix)
file(REAL_PATH "${found}" found)
string(FIND "${found}" "${real_prefix}/" at)
if (NOT at EQUAL 0)
  message(FATAL_ERROR "find_package(MultiMaterial) found ${found}, not the prefix ${prefix}")
endif ()
run("building the downstream project" "${CMAKE_COMMAND}" --build "${downstream_build}")
# The baseline's counts, from its XML header.
file(STRINGS "${BASELINE}" piece REGEX "<Piece " LIMIT_COUNT 1)
string(REGEX MATCH "NumberOfPoints=\"([0-9]+)\"" _ "${piece}")
set(points "${CMAKE_MATCH_1}")
string(REGEX MATCH "NumberOfPolys=\"([0-9]+)\"" _ "${piece}")
set(triangles "${CMAKE_MATCH_1}")
if (NOT points OR NOT triangles)
  message(FATAL_ERROR "no point and triangle counts in ${BASELINE}")
endif ()
run("the downstream program" "${downstream_build}/downstream" "${PHANTOM}" "${points}" "${triangles}")
