// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// compute_reeb_graph(): the Reeb graph of a scalar function on a triangle mesh.

#ifndef CGAL_REEB_GRAPH_H
#define CGAL_REEB_GRAPH_H

#include <CGAL/Reeb_graph_traits.h>
#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/Reeb_graph_builder.h>
#include <CGAL/Reeb_graph/Reeb_graph_segmentation.h>
#include <CGAL/Reeb_graph/internal/parameters.h>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef

computes the Reeb graph of the piecewise-linear function `f` on the triangle mesh `tm` by
minimal contouring: the vertices are classified from their links, the level set is traced
only through the saddles, the mesh (a private copy: `tm` and `f` are never modified) is cut
along these critical loops, and each resulting patch becomes one arc between its lower and
its upper critical vertex. Ties in `f` are broken by vertex index (simulation of simplicity).

\tparam ConcurrencyTag `Sequential_tag` (default), `Parallel_tag` or `Parallel_if_available_tag`
\tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
\tparam VertexScalarMap a `ReadablePropertyMap` from the vertices of `tm` to a number type
\tparam ReebGraph `Reeb_graph<TriangleMesh>` (arcs point from lower to upper node)

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the points of the vertices of `tm`}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`} \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map} \cgalParamDescription{vertex ids used by the results}
    \cgalParamDefault{an automatically indexed internal map} \cgalParamNEnd
  \cgalParamNBegin{geom_traits} \cgalParamDescription{an instance of a model of `ReebGraphTraits`}
    \cgalParamDefault{`Reeb_graph_traits` over the kernel of the points} \cgalParamNEnd
  \cgalParamNBegin{vertex_arc_map} \cgalParamDescription{output: a writable vertex property map
    receiving, for every vertex that is not a node, the `patch` id of the arc it lies in, and
    `no_reeb_arc` for nodes; this package's parameter, put it first in a chain}
    \cgalParamDefault{none} \cgalParamNEnd
  \cgalParamNBegin{segmentation} \cgalParamDescription{output: a pointer to a
    `Reeb_graph_segmentation` that receives the cut mesh, its patches and the critical loops;
    this package's parameter, put it first in a chain}
    \cgalParamDefault{none} \cgalParamNEnd
  \cgalParamNBegin{contouring} \cgalParamDescription{a `Reeb_graph_contouring`: which saddles
    are traced. `automatic` takes the cheaper path (with a `segmentation`, which traces every
    saddle anyway, the all-saddle one); both give the same nodes, arcs and `vertex_arc_map`,
    only the arc embeddings differ; this package's parameter, put it first in a chain}
    \cgalParamDefault{`Reeb_graph_contouring::automatic`} \cgalParamNEnd
\cgalNamedParamsEnd

\throws Reeb_graph_error on invalid input: faces that are not triangles, non-manifold
        vertices, values of `f` that are not finite.
*/
template <class ConcurrencyTag = Sequential_tag, class TriangleMesh, class VertexScalarMap, class ReebGraph,
          class NamedParameters = parameters::Default_named_parameters>
void compute_reeb_graph(const TriangleMesh& tm, VertexScalarMap f, ReebGraph& rg,
                        const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<ReebGraph>::edge_descriptor Arc_descriptor;
  typedef typename std::remove_reference<decltype(std::declval<ReebGraph&>()[std::declval<Arc_descriptor>()])>::type Arc;
  typedef typename std::remove_reference<decltype(std::declval<Arc&>().embedding)>::type::value_type Point;
  typedef typename Default_reeb_graph_traits<TriangleMesh>::type Default_traits;
  typedef typename std::conditional<std::is_same<Point, typename Default_traits::Point_3>::value,
                                    Default_traits,
                                    Reeb_graph_traits<typename Kernel_traits<Point>::Kernel> >::type Fallback;
  typedef typename internal_np::Lookup_named_param_def<internal_np::geom_traits_t, NamedParameters, Fallback>::type Traits;

  Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag> builder(tm, np);
  constexpr bool wants_segmentation =
      !parameters::is_default_parameter<NamedParameters, Reeb_graph_np::segmentation_t>::value;
  const Reeb_graph_contouring contouring = parameters::choose_parameter(
      parameters::get_parameter(np, Reeb_graph_np::contouring), Reeb_graph_contouring::automatic);
  // The segmentation traces every saddle anyway: the graph then comes from the same contours.
  builder.set_contouring(wants_segmentation && contouring == Reeb_graph_contouring::automatic
                         ? Reeb_graph_contouring::all_saddles : contouring);
  builder(f, rg);

  auto arc_map = parameters::get_parameter(np, Reeb_graph_np::vertex_arc_map);
  if constexpr(!parameters::is_default_parameter<NamedParameters, Reeb_graph_np::vertex_arc_map_t>::value) {
    auto vim = get_initialized_vertex_index_map(tm, np);
    for(auto v : vertices(tm)) put(arc_map, v, builder.arc_of_vertex(get(vim, v)));
  } else {
    (void)arc_map;
  }
  auto segmentation = parameters::get_parameter(np, Reeb_graph_np::segmentation);
  if constexpr(wants_segmentation)
    segmentation->assign(builder, num_edges(rg));
  else
    (void)segmentation;
}

} // namespace CGAL

#endif
