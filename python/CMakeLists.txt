# The Python module reeb_graph: the pure-Python package python/reeb_graph around the pybind11
# extension _reeb_graph. Built into <build>/python/reeb_graph (importable with
# PYTHONPATH=<build>/python); REEB_GRAPH_PYTHON_OUTPUT_DIR overrides that directory (setup.py
# builds the extension straight into its own build tree).
#
# REEB_GRAPH_BUILD_PYTHON: AUTO builds the module when pybind11 (Debian: pybind11-dev) and
# NumPy (python3-numpy) are found for the Python found first (-DPython_EXECUTABLE=... picks
# another one); ON makes them required.

set(python_required "")
if(REEB_GRAPH_BUILD_PYTHON STREQUAL "ON")
  set(python_required REQUIRED)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy ${python_required})
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG ${python_required})
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Reeb_graph Python module: not built (needs pybind11 and NumPy for the Python found, "
                 "${Python_EXECUTABLE}; Debian: pybind11-dev python3-dev python3-numpy)")
  return()
endif()

set(REEB_GRAPH_PYTHON_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/reeb_graph" CACHE PATH
    "Where the Python package reeb_graph is assembled (the extension and the .py files)")

# NO_EXTRAS: no link-time optimization (it would compile the CGAL code a second time at link).
pybind11_add_module(_reeb_graph NO_EXTRAS
  src/module.cpp src/mesh_arrays.cpp src/build_mesh.cpp src/read_mesh.cpp src/scalar_functions.cpp src/reeb_graph_computation.cpp)
target_link_libraries(_reeb_graph PRIVATE Reeb_graph)
set_target_properties(_reeb_graph PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${REEB_GRAPH_PYTHON_OUTPUT_DIR}")

# The pure-Python files next to the extension (copied again whenever they change).
file(GLOB package_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/reeb_graph" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/reeb_graph/*.py")
foreach(f ${package_files})
  configure_file(reeb_graph/${f} "${REEB_GRAPH_PYTHON_OUTPUT_DIR}/${f}" COPYONLY)
endforeach()
message(STATUS "Reeb_graph Python module: built into ${REEB_GRAPH_PYTHON_OUTPUT_DIR} for ${Python_EXECUTABLE}")

if(REEB_GRAPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
