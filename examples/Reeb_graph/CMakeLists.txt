# Examples and the reeb_graph command-line tool.
foreach(ex reeb_graph)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    add_executable(${ex} ${ex}.cpp)
    target_link_libraries(${ex} PRIVATE Reeb_graph)
  endif()
endforeach()
