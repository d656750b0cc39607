# The pytest suite of the Python module, two ctests:
# - python_pytest: on the module just built (PYTHONPATH);
# - python_pip_install: `pip install --no-build-isolation` of the source tree into a directory
#   of the build tree, then the same suite on that installed module.
# Both compare with the reeb_graph tool when it is built (REEB_GRAPH_TOOL; the comparisons may
# then not be skipped). pytest's exit status 5 (no test collected) fails the ctest like any
# other non-zero status.
get_filename_component(python_package_parent "${REEB_GRAPH_PYTHON_OUTPUT_DIR}" DIRECTORY)
set(environment "PYTHONPATH=${python_package_parent}" "PYTHONDONTWRITEBYTECODE=1")
set(tool_option "")
if(TARGET reeb_graph)
  list(APPEND environment "REEB_GRAPH_TOOL=$<TARGET_FILE:reeb_graph>" "REEB_GRAPH_REQUIRE_TOOL=1")
  set(tool_option "-DTOOL=$<TARGET_FILE:reeb_graph>")
endif()
add_test(NAME python_pytest
         COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider -rs "${CMAKE_CURRENT_SOURCE_DIR}"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${environment}")

add_test(NAME python_pip_install
         COMMAND "${CMAKE_COMMAND}" -DPYTHON=${Python_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DTESTS_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pip ${tool_option}
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/run_pip_install_test.cmake")

# The example script, on the bundled mesh (it writes its picture when matplotlib is installed).
add_test(NAME python_example_segmentation_picture
         COMMAND "${Python_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/python/examples/segmentation_picture.py"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/segmentation.png")
set_tests_properties(python_example_segmentation_picture PROPERTIES ENVIRONMENT "${environment}"
                     PASS_REGULAR_EXPRESSION "6 nodes: 1 minima, 4 saddles, 1 maxima; 7 arcs, 2 loops")
