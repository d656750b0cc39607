# `cmake --install <build> --prefix P`: the headers into P/include, the reeb_graph tool into
# P/bin, the manual (when the doc target was built) into P/share/doc/Reeb_graph, and the CMake
# package P/lib/cmake/Reeb_graph, with which another project does
#   find_package(Reeb_graph REQUIRED)
#   target_link_libraries(app PRIVATE Reeb_graph::Reeb_graph)
# The package finds the dependencies of this build again: CGAL, Eigen3, Boost, and TBB and
# Spectra when they were used (the target then carries CGAL_LINKED_WITH_TBB and
# REEB_GRAPH_HAS_SPECTRA, as in this build).

include(CMakePackageConfigHelpers)
set(REEB_GRAPH_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Reeb_graph")

install(DIRECTORY include/CGAL DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS Reeb_graph EXPORT Reeb_graphTargets)
if(TARGET reeb_graph)
  install(TARGETS reeb_graph RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
install(DIRECTORY "${PROJECT_BINARY_DIR}/doc/Reeb_graph/html/" DESTINATION "${CMAKE_INSTALL_DOCDIR}/html" OPTIONAL)

set(REEB_GRAPH_USES_TBB OFF)
if(TARGET TBB::tbb)
  set(REEB_GRAPH_USES_TBB ON)
endif()
set(REEB_GRAPH_USES_SPECTRA OFF)
if(TARGET Spectra::Spectra)
  set(REEB_GRAPH_USES_SPECTRA ON)
endif()
configure_package_config_file(cmake/Reeb_graphConfig.cmake.in "${PROJECT_BINARY_DIR}/Reeb_graphConfig.cmake"
                              INSTALL_DESTINATION "${REEB_GRAPH_INSTALL_CMAKEDIR}")
# Header-only: the package fits any architecture.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/Reeb_graphConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(EXPORT Reeb_graphTargets NAMESPACE Reeb_graph:: DESTINATION "${REEB_GRAPH_INSTALL_CMAKEDIR}")
install(FILES "${PROJECT_BINARY_DIR}/Reeb_graphConfig.cmake" "${PROJECT_BINARY_DIR}/Reeb_graphConfigVersion.cmake"
        DESTINATION "${REEB_GRAPH_INSTALL_CMAKEDIR}")
