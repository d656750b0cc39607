# The pytest suite of the Python module, one ctest. It imports the module just built
# (PYTHONPATH) and compares with the reeb_graph tool when it is built (REEB_GRAPH_TOOL).
# pytest's exit status 5 (no test collected) fails the ctest like any other non-zero status.
get_filename_component(python_package_parent "${REEB_GRAPH_PYTHON_OUTPUT_DIR}" DIRECTORY)
set(environment "PYTHONPATH=${python_package_parent}" "PYTHONDONTWRITEBYTECODE=1")
if(TARGET reeb_graph)
  list(APPEND environment "REEB_GRAPH_TOOL=$<TARGET_FILE:reeb_graph>")
endif()
add_test(NAME python_pytest
         COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider -rs "${CMAKE_CURRENT_SOURCE_DIR}"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${environment}")
