# Reeb_graph: Reeb graphs of scalar functions on triangle meshes by minimal contouring.
cmake_minimum_required(VERSION 3.16...3.29)
project(Reeb_graph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REEB_GRAPH_BUILD_TESTS "Build the tests" ON)
option(REEB_GRAPH_BUILD_EXAMPLES "Build the examples and the reeb_graph tool" ON)
option(REEB_GRAPH_BUILD_BENCHMARK "Build the benchmark" OFF)
option(REEB_GRAPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(REEB_GRAPH_BUILD_PYTHON AUTO CACHE STRING
    "Build the Python module reeb_graph: AUTO (when pybind11 and NumPy are found), ON (required) or OFF")
set_property(CACHE REEB_GRAPH_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(Boost REQUIRED COMPONENTS graph)
find_package(TBB QUIET)
find_package(spectra CONFIG QUIET)

if(REEB_GRAPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The package is header-only: one interface target carries its include path and dependencies.
add_library(Reeb_graph INTERFACE)
add_library(Reeb_graph::Reeb_graph ALIAS Reeb_graph)
target_include_directories(Reeb_graph INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Reeb_graph INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET TBB::tbb)
  target_link_libraries(Reeb_graph INTERFACE TBB::tbb)
  target_compile_definitions(Reeb_graph INTERFACE CGAL_LINKED_WITH_TBB)
endif()
if(TARGET Spectra::Spectra)
  target_link_libraries(Reeb_graph INTERFACE Spectra::Spectra)
  target_compile_definitions(Reeb_graph INTERFACE REEB_GRAPH_HAS_SPECTRA)
endif()

if(REEB_GRAPH_BUILD_EXAMPLES)
  add_subdirectory(examples/Reeb_graph)
endif()
if(REEB_GRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Reeb_graph)
endif()
if(NOT REEB_GRAPH_BUILD_PYTHON STREQUAL "OFF")
  add_subdirectory(python)
endif()
if(REEB_GRAPH_BUILD_BENCHMARK)
  add_subdirectory(benchmark/Reeb_graph)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/doc/Reeb_graph/CMakeLists.txt)
  add_subdirectory(doc/Reeb_graph)
endif()

# `cmake --install`: the headers, the tool, the manual (if built) and the CMake package.
include(cmake/Reeb_graph_install.cmake)
