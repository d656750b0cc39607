# Benchmark of compute_reeb_graph (never part of the tests): scaling in n and in s, peak
# memory, the two graph paths, and side-by-side peers (VTK's vtkReebGraph when Debian's libvtk9-dev is present,
# PMP::connected_components as the yardstick, the paper's incremental shell counting).
# Enabled by -DREEB_GRAPH_BUILD_BENCHMARK=ON; run it with benchmark/Reeb_graph/run_benchmark.sh.

option(REEB_GRAPH_BENCHMARK_WITH_VTK "Compare with VTK's vtkReebGraph when VTK is found" ON)

set(REEB_GRAPH_BENCHMARK_LIBRARY_INCLUDE "" CACHE PATH
    "Benchmark the package headers in this folder (e.g. a snapshot of a commit) instead of include/")

# One file per section of table.md around a shared harness (options, forked children, meshes,
# scalar values, output); the builder is instantiated in harness/graph_job.cpp.
add_executable(reeb_graph_benchmark
  main.cpp
  graph_series.cpp scaling.cpp paths.cpp peers.cpp pruning.cpp parallel.cpp
  functions.cpp frames.cpp profile.cpp
  harness/options.cpp harness/measurement.cpp harness/child_process.cpp harness/format.cpp
  harness/raw_csv.cpp harness/meshes.cpp harness/scalar_values.cpp harness/graph_job.cpp harness/svg.cpp)
target_include_directories(reeb_graph_benchmark PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(reeb_graph_benchmark PRIVATE Reeb_graph)
if(REEB_GRAPH_BENCHMARK_LIBRARY_INCLUDE)
  # Searched before the interface include folder of the Reeb_graph target.
  target_include_directories(reeb_graph_benchmark BEFORE PRIVATE "${REEB_GRAPH_BENCHMARK_LIBRARY_INCLUDE}")
  message(STATUS "Reeb_graph benchmark: package headers from ${REEB_GRAPH_BENCHMARK_LIBRARY_INCLUDE}")
endif()
# Debug information costs nothing at run time and lets perf / callgrind name the functions.
target_compile_options(reeb_graph_benchmark PRIVATE -g)
target_compile_definitions(reeb_graph_benchmark PRIVATE
  REEB_GRAPH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/data/meshes"
  REEB_GRAPH_BUNDLED_MESH="${PROJECT_SOURCE_DIR}/examples/Reeb_graph/data/genus2.off")

if(REEB_GRAPH_BENCHMARK_WITH_VTK)
  # vtkReebGraph lives in the CommonDataModel module in VTK 9.1 (there is no separate
  # Reeb graph module): /usr/include/vtk-9.1/vtkReebGraph.h, listed among the headers of
  # VTK::CommonDataModel in /usr/lib/x86_64-linux-gnu/cmake/vtk-9.1/VTK-vtk-module-properties.cmake.
  find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel)
endif()
if(VTK_FOUND)
  message(STATUS "Reeb_graph benchmark: comparing with vtkReebGraph from VTK ${VTK_VERSION}")
  # The VTK side is its own translation unit: its headers never meet CGAL's.
  add_library(reeb_graph_benchmark_vtk STATIC vtk_peer.cpp)
  target_link_libraries(reeb_graph_benchmark_vtk PRIVATE VTK::CommonCore VTK::CommonDataModel)
  target_compile_options(reeb_graph_benchmark_vtk PRIVATE -g)
  target_link_libraries(reeb_graph_benchmark PRIVATE reeb_graph_benchmark_vtk)
  target_compile_definitions(reeb_graph_benchmark PRIVATE REEB_GRAPH_BENCHMARK_HAS_VTK)
else()
  message(STATUS "Reeb_graph benchmark: VTK not found (apt-get install libvtk9-dev), no vtkReebGraph column")
endif()

# Benchmark "IO": the package's mesh reader against CGAL::IO::read_polygon_mesh, per format.
add_executable(io_benchmark io_benchmark.cpp)
target_link_libraries(io_benchmark PRIVATE Reeb_graph)
target_compile_definitions(io_benchmark PRIVATE REEB_GRAPH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
