// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The extension module _reeb_graph: binds the functions of bindings.h. CGAL::Reeb_graph_error
// becomes reeb_graph.ReebGraphError, a subclass of ValueError, with the package's message.
// The public interface, with its documentation, is the Python package reeb_graph.

#include "bindings.h"

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

namespace py = pybind11;
namespace rgp = reeb_graph_python;

PYBIND11_MODULE(_reeb_graph, m)
{
  m.doc() = "Reeb graphs of scalar functions on triangle meshes (the C++ part of the reeb_graph package)";
  py::register_exception<CGAL::Reeb_graph_error>(m, "ReebGraphError", PyExc_ValueError);

  m.def("read_mesh", &rgp::read_mesh, py::arg("path"));
  m.def("height", &rgp::height, py::arg("V"), py::arg("F"), py::arg("direction"));
  m.def("geodesic", &rgp::geodesic, py::arg("V"), py::arg("F"), py::arg("sources"), py::arg("mode"));
  m.def("harmonic", &rgp::harmonic, py::arg("V"), py::arg("F"), py::arg("minima").none(true),
        py::arg("maxima").none(true), py::arg("weights"));
  m.def("eigenfunction", &rgp::eigenfunction, py::arg("V"), py::arg("F"), py::arg("k"), py::arg("generalized"),
        py::arg("mass"));
  m.def("compute", &rgp::compute, py::arg("V"), py::arg("F"), py::arg("f"), py::arg("persistence"),
        py::arg("persistence_percent"), py::arg("contouring"), py::arg("with_segmentation"));
  m.def("_built_mesh_is_valid", &rgp::built_mesh_is_valid, py::arg("V"), py::arg("F"));

#if defined(REEB_GRAPH_HAS_SPECTRA)
  m.attr("has_spectra") = true;
#else
  m.attr("has_spectra") = false;
#endif
#if defined(CGAL_LINKED_WITH_TBB)
  m.attr("has_tbb") = true;
#else
  m.attr("has_tbb") = false;
#endif
}
