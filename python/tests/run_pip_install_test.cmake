# The pip test: `pip install --no-build-isolation --no-deps --no-index --target WORK_DIR/site`
# of the source tree SOURCE_DIR (setup.py builds in WORK_DIR/setup-build), then the pytest
# suite TESTS_DIR against that installed module. Run with cmake -P and
#   -DPYTHON=... -DSOURCE_DIR=... -DTESTS_DIR=... -DWORK_DIR=... [-DTOOL=<reeb_graph tool>]

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(ENV{REEB_GRAPH_SETUP_BUILD_DIR} "${WORK_DIR}/setup-build")
run("pip install" "${PYTHON}" -m pip install --no-build-isolation --no-deps --no-index --target "${WORK_DIR}/site"
    "${SOURCE_DIR}")

set(ENV{PYTHONPATH} "${WORK_DIR}/site")
set(ENV{PYTHONDONTWRITEBYTECODE} 1)
run("import" "${PYTHON}" -c "print(__import__('reeb_graph').__file__)")
string(FIND "${output}" "${WORK_DIR}/site/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "imported ${output} instead of the module installed by pip in ${WORK_DIR}/site")
endif()
if(TOOL)
  set(ENV{REEB_GRAPH_TOOL} "${TOOL}")
  set(ENV{REEB_GRAPH_REQUIRE_TOOL} 1)
endif()
run("pytest on the installed module" "${PYTHON}" -m pytest -q -p no:cacheprovider "${TESTS_DIR}")
message(STATUS "${output}")
