# The install test: `cmake --install` of the build BUILD_DIR into WORK_DIR/prefix, then the
# project SOURCE_DIR (this directory) configured against that prefix with find_package,
# built and run. Run with cmake -P and
#   -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DEXPECT_SPECTRA=0|1 -DEXPECT_TBB=0|1
#   -DEXPECT_TOOL=0|1 [-DCXX_COMPILER=...] [-DLAUNCHER=ccache]

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

set(expected include/CGAL/Reeb_graph.h include/CGAL/Reeb_graph/Reeb_graph_builder.h
             lib/cmake/Reeb_graph/Reeb_graphConfig.cmake lib/cmake/Reeb_graph/Reeb_graphConfigVersion.cmake
             lib/cmake/Reeb_graph/Reeb_graphTargets.cmake)
if(EXPECT_TOOL)
  list(APPEND expected bin/reeb_graph)
endif()
foreach(f ${expected})
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()
if(EXPECT_TOOL)
  run("the installed reeb_graph --help" "${prefix}/bin/reeb_graph" --help)
endif()

set(options -DCMAKE_PREFIX_PATH=${prefix} -DREEB_GRAPH_PREFIX=${prefix} -DCMAKE_BUILD_TYPE=Release
            -DEXPECT_SPECTRA=${EXPECT_SPECTRA} -DEXPECT_TBB=${EXPECT_TBB})
if(CXX_COMPILER)
  list(APPEND options -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(LAUNCHER)
  list(APPEND options -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring the consumer project" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" ${options})
run("building the consumer project" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("running the consumer" "${WORK_DIR}/build/app")
message(STATUS "${output}")
