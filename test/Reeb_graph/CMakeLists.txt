# Tests: few executables (CGAL headers compile slowly), each a ctest.
function(reeb_graph_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE Reeb_graph)
  target_compile_definitions(${name} PRIVATE REEB_GRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

foreach(t test_reeb_graph test_scalar_functions test_input_validation test_reference test_outputs test_persistence test_segmentation test_reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    reeb_graph_test(${t})
  endif()
endforeach()

# Every program of examples/Reeb_graph (the examples and the reeb_graph tool) also runs as a
# test, with its default arguments (a generated mesh or the bundled genus-2 surface).
if(REEB_GRAPH_BUILD_EXAMPLES)
  get_property(reeb_graph_examples DIRECTORY ${PROJECT_SOURCE_DIR}/examples/Reeb_graph PROPERTY BUILDSYSTEM_TARGETS)
  foreach(ex ${reeb_graph_examples})
    get_target_property(type ${ex} TYPE)
    if(type STREQUAL "EXECUTABLE")
      add_test(NAME example_${ex} COMMAND ${ex})
    endif()
  endforeach()
  # The tool's --prune: on the bundled surface with its height, nothing to prune, same graph.
  if(TARGET reeb_graph)
    add_test(NAME example_reeb_graph_prune COMMAND reeb_graph --prune 5%)
    set_tests_properties(example_reeb_graph_prune PROPERTIES PASS_REGULAR_EXPRESSION
      "removed 0 minima and 0 maxima.*reeb graph: 6 nodes, 7 arcs, 2 loops")
    # --quiet is accepted, and the summary ends with the time of each step of the tool
    add_test(NAME example_reeb_graph_quiet COMMAND reeb_graph --quiet)
    set_tests_properties(example_reeb_graph_quiet PROPERTIES PASS_REGULAR_EXPRESSION
      "reeb graph: 6 nodes, 7 arcs, 2 loops.*steps \\(s\\): read [0-9.e-]+, build the mesh [0-9.e-]+, compute [0-9.e-]+, write")
  endif()
endif()

# `cmake --install` into a prefix in the build tree, then a project outside this one built
# against it with find_package(Reeb_graph) and run (one small program: one CGAL compilation).
set(reeb_graph_expect_spectra 0)
if(TARGET Spectra::Spectra)
  set(reeb_graph_expect_spectra 1)
endif()
set(reeb_graph_expect_tbb 0)
if(TARGET TBB::tbb)
  set(reeb_graph_expect_tbb 1)
endif()
set(reeb_graph_expect_tool 0)
if(TARGET reeb_graph)
  set(reeb_graph_expect_tool 1)
endif()
add_test(NAME install_and_find_package
         COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/find_package
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package
                 -DEXPECT_SPECTRA=${reeb_graph_expect_spectra} -DEXPECT_TBB=${reeb_graph_expect_tbb}
                 -DEXPECT_TOOL=${reeb_graph_expect_tool} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package/run_find_package_test.cmake)
