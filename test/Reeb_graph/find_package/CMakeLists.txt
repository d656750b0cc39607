# A project that uses an installed Reeb_graph the way another project would (see
# run_find_package_test.cmake, which installs the build and builds this against it).
cmake_minimum_required(VERSION 3.16...3.29)
project(Reeb_graph_consumer CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(Reeb_graph 0.1 REQUIRED)

# The headers must come from the installed prefix, not from the source tree.
get_target_property(include_dirs Reeb_graph::Reeb_graph INTERFACE_INCLUDE_DIRECTORIES)
foreach(dir ${include_dirs})
  string(FIND "${dir}" "${REEB_GRAPH_PREFIX}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "Reeb_graph::Reeb_graph includes ${dir}, outside the installed prefix ${REEB_GRAPH_PREFIX}")
  endif()
endforeach()

add_executable(app app.cpp)
target_link_libraries(app PRIVATE Reeb_graph::Reeb_graph)
target_compile_definitions(app PRIVATE EXPECT_SPECTRA=${EXPECT_SPECTRA} EXPECT_TBB=${EXPECT_TBB})
