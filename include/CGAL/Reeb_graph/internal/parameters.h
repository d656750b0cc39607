// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of this package that CGAL 5.5 does not list.
//
// CGAL's list of named parameters is closed: its chaining members are generated from
// one header. The package's own parameters are therefore free functions in
// `CGAL::parameters` that start a chain, which can then be continued with CGAL's names:
//   CGAL::parameters::vertex_arc_map(arc_of).vertex_point_map(vpm)
// and that take, as a last argument, another chain to put after them:
//   CGAL::parameters::contouring(c, CGAL::parameters::vertex_arc_map(arc_of))

#ifndef CGAL_REEB_GRAPH_INTERNAL_PARAMETERS_H
#define CGAL_REEB_GRAPH_INTERNAL_PARAMETERS_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Reeb_graph_np {
enum vertex_arc_map_t { vertex_arc_map };
enum segmentation_t { segmentation };
enum contouring_t { contouring };
} // namespace Reeb_graph_np

namespace parameters {

/// \ingroup PkgReebGraphRef
/// Output: a writable vertex property map that receives, for every input vertex that is not
/// a node, the patch id of the arc it lies in (`CGAL::no_reeb_arc` for nodes).
template <class VertexArcMap>
Named_function_parameters<VertexArcMap, Reeb_graph_np::vertex_arc_map_t>
vertex_arc_map(const VertexArcMap& m)
{ return Named_function_parameters<VertexArcMap, Reeb_graph_np::vertex_arc_map_t>(m); }

/// \ingroup PkgReebGraphRef
/// `vertex_arc_map(m)` followed by the parameters `rest`.
template <class VertexArcMap, class T, class Tag, class Base>
Named_function_parameters<VertexArcMap, Reeb_graph_np::vertex_arc_map_t, Named_function_parameters<T, Tag, Base> >
vertex_arc_map(const VertexArcMap& m, const Named_function_parameters<T, Tag, Base>& rest)
{ return {m, rest}; }

/// \ingroup PkgReebGraphRef
/// Output: a `CGAL::Reeb_graph_segmentation` object (passed by pointer) that receives the
/// mesh cut along the critical loops and its patches.
template <class Segmentation>
Named_function_parameters<Segmentation*, Reeb_graph_np::segmentation_t>
segmentation(Segmentation* s)
{ return Named_function_parameters<Segmentation*, Reeb_graph_np::segmentation_t>(s); }

/// \ingroup PkgReebGraphRef
/// `segmentation(s)` followed by the parameters `rest`.
template <class Segmentation, class T, class Tag, class Base>
Named_function_parameters<Segmentation*, Reeb_graph_np::segmentation_t, Named_function_parameters<T, Tag, Base> >
segmentation(Segmentation* s, const Named_function_parameters<T, Tag, Base>& rest)
{ return {s, rest}; }

/// \ingroup PkgReebGraphRef
/// Option: which saddles are traced (`CGAL::Reeb_graph_contouring`; default `automatic`).
inline Named_function_parameters<Reeb_graph_contouring, Reeb_graph_np::contouring_t>
contouring(Reeb_graph_contouring c)
{ return Named_function_parameters<Reeb_graph_contouring, Reeb_graph_np::contouring_t>(c); }

/// \ingroup PkgReebGraphRef
/// `contouring(c)` followed by the parameters `rest`.
template <class T, class Tag, class Base>
Named_function_parameters<Reeb_graph_contouring, Reeb_graph_np::contouring_t, Named_function_parameters<T, Tag, Base> >
contouring(Reeb_graph_contouring c, const Named_function_parameters<T, Tag, Base>& rest)
{ return {c, rest}; }

} // namespace parameters
} // namespace CGAL

#endif
