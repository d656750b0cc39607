# The manual of the package (doxygen): `cmake --build <build> --target doc`.
# Output: <build>/doc/Reeb_graph/html/index.html. The target fails on any doxygen warning
# (the warnings are printed and kept in <build>/doc/Reeb_graph/doxygen_warnings.log).
# It is never part of the default build (`all`).

find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Reeb_graph manual: doxygen not found (apt-get install doxygen), no 'doc' target")
  return()
endif()

set(REEB_GRAPH_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(REEB_GRAPH_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(REEB_GRAPH_DOC_WARNING_LOG "${CMAKE_CURRENT_BINARY_DIR}/doxygen_warnings.log")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

# Runs doxygen, then fails if it failed or if its warning log is not empty.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/run_doxygen.cmake" [=[
file(REMOVE "${LOG}")
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" RESULT_VARIABLE status)
set(warnings "")
if(EXISTS "${LOG}")
  file(READ "${LOG}" warnings)
endif()
string(STRIP "${warnings}" warnings)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${status})\n${warnings}")
endif()
if(NOT warnings STREQUAL "")
  string(REGEX MATCHALL "warning:" found "${warnings}")
  list(LENGTH found count)
  message(FATAL_ERROR "${warnings}\nReeb_graph manual: ${count} doxygen warning(s), see ${LOG}")
endif()
message(STATUS "Reeb_graph manual: 0 doxygen warnings; open ${HTML}/index.html")
]=])

add_custom_target(doc
  COMMAND "${CMAKE_COMMAND}" -DDOXYGEN=${DOXYGEN_EXECUTABLE}
          -DDOXYFILE=${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
          -DLOG=${REEB_GRAPH_DOC_WARNING_LOG}
          -DHTML=${CMAKE_CURRENT_BINARY_DIR}/html
          -P "${CMAKE_CURRENT_BINARY_DIR}/run_doxygen.cmake"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Building the Reeb_graph manual with doxygen"
  VERBATIM)
