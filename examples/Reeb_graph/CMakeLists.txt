# Examples and the reeb_graph command-line tool.
set(REEB_GRAPH_BUNDLED_MESH "${CMAKE_CURRENT_SOURCE_DIR}/data/genus2.off")
if(TARGET Spectra::Spectra)
  set(REEB_GRAPH_SPECTRA_EXAMPLES laplacian_eigenfunction_example)
endif()
foreach(ex reeb_graph height_function_example geodesic_distance_example harmonic_function_example persistence_simplification_example
           reeb_graph_example segmentation_example hierarchy_example time_varying_example ${REEB_GRAPH_SPECTRA_EXAMPLES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    add_executable(${ex} ${ex}.cpp)
    target_link_libraries(${ex} PRIVATE Reeb_graph)
    target_compile_definitions(${ex} PRIVATE REEB_GRAPH_BUNDLED_MESH="${REEB_GRAPH_BUNDLED_MESH}")
  endif()
endforeach()
