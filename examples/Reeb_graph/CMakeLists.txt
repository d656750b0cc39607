# Examples and the reeb_graph command-line tool.
set(REEB_GRAPH_BUNDLED_MESH "${CMAKE_CURRENT_SOURCE_DIR}/data/genus2.off")
foreach(ex reeb_graph persistence_simplification_example)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    add_executable(${ex} ${ex}.cpp)
    target_link_libraries(${ex} PRIVATE Reeb_graph)
    target_compile_definitions(${ex} PRIVATE REEB_GRAPH_BUNDLED_MESH="${REEB_GRAPH_BUNDLED_MESH}")
  endif()
endforeach()
