// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The node and arc bundles of the Reeb graph, the graph type and the error type.

#ifndef CGAL_REEB_GRAPH_REEB_GRAPH_TYPES_H
#define CGAL_REEB_GRAPH_REEB_GRAPH_TYPES_H

#include <CGAL/Reeb_graph_traits.h>
#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// The kind of critical point a node of the Reeb graph stands for.
enum class Critical_point_type : unsigned char { minimum, saddle, maximum, regular };

/// \ingroup PkgReebGraphRef
/// Name of a critical point type: "minimum", "saddle", "maximum" or "regular".
inline const char* to_string(Critical_point_type t)
{
  switch(t) {
    case Critical_point_type::minimum: return "minimum";
    case Critical_point_type::saddle:  return "saddle";
    case Critical_point_type::maximum: return "maximum";
    default:                           return "regular";
  }
}

/// \ingroup PkgReebGraphRef
/// Which saddles the graph is computed from (named parameter `contouring`).
enum class Reeb_graph_contouring
{
  /// the cheaper of the two below, chosen from the number of saddles after the classification
  /// (always the all-saddle path on a mesh of 2^31 vertices or more)
  automatic,
  /// the paper's path: trace the level set through every saddle, cut the mesh along all these
  /// critical loops and make each patch one arc (the arc embeddings go through the loops)
  all_saddles,
  /// trace only the saddles that the join and split sweeps leave open (two per loop of the
  /// graph on a closed surface), cut along them, and take the rest from the contour trees of the
  /// pieces: the same graph and vertex arcs at a cost that does not grow with the contours
  /// (its node numbers have 31 bits: on a mesh of 2^31 vertices or more it throws
  /// `Reeb_graph_error`)
  loop_saddles
};

/// \ingroup PkgReebGraphRef
/// Thrown by the functions of this package on invalid input; the message names the problem.
class Reeb_graph_error : public std::runtime_error
{
public:
  /// constructs the exception with the message `what`
  explicit Reeb_graph_error(const std::string& what) : std::runtime_error(what) {}
};

/// \ingroup PkgReebGraphRef
/// The traits class used when none is given: `Reeb_graph_traits` over the kernel of the
/// mesh's point type.
template <class TriangleMesh>
struct Default_reeb_graph_traits
{
  /// \cond SKIP_IN_MANUAL
  typedef typename boost::property_map<TriangleMesh, boost::vertex_point_t>::const_type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;
  /// \endcond
  /// the traits class: `Reeb_graph_traits<K>`, with `K` the kernel of the point type of the mesh
  typedef Reeb_graph_traits<typename Kernel_traits<Point>::Kernel> type;
};

/*!
\ingroup PkgReebGraphRef
The bundle of a node of the Reeb graph: one critical vertex of the input mesh.
*/
template <class TriangleMesh, class Traits>
struct Reeb_graph_node
{
  /// the vertex type of the input mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  // (The small members come together: a noisy function's graph has a node per 5 vertices.)
  /// the critical vertex of the input mesh
  vertex_descriptor vertex;
  /// minimum, saddle or maximum
  Critical_point_type type = Critical_point_type::regular;
  /// whether the vertex lies on the border of the mesh
  bool on_border = false;
  /// 1 for extrema; for a saddle whose link has 2(k+1) sign changes, k (a monkey saddle has 2)
  int multiplicity = 0;
  /// its index in the vertex index map of the input mesh (the file order for meshes read from a file)
  std::size_t vertex_index = 0;
  /// the function value at the vertex
  typename Traits::FT value;
  /// the position of the vertex
  typename Traits::Point_3 point;
};

/*!
\ingroup PkgReebGraphRef
The bundle of an arc of the Reeb graph: one patch of the mesh cut along the critical loops.
*/
template <class Traits>
struct Reeb_graph_arc
{
  /// the id of the patch swept by the arc, in `[0, num_edges(rg))`
  std::size_t patch = 0;
  /// polyline from the lower node through the barycenters of the critical loops that bound
  /// the patch to the upper node
  std::vector<typename Traits::Point_3> embedding;
};

/*!
\ingroup PkgReebGraphRef
The Reeb graph: a `boost::adjacency_list` whose arcs point upward in function value.
*/
template <class TriangleMesh, class Traits = Default>
using Reeb_graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::bidirectionalS,
    Reeb_graph_node<TriangleMesh,
                    typename Default::Get<Traits, typename Default_reeb_graph_traits<TriangleMesh>::type>::type>,
    Reeb_graph_arc<typename Default::Get<Traits, typename Default_reeb_graph_traits<TriangleMesh>::type>::type> >;

/// \ingroup PkgReebGraphRef
/// Value of the `vertex_arc_map` output for a vertex that is a node (or lies on no face).
constexpr std::size_t no_reeb_arc = (std::numeric_limits<std::size_t>::max)();

/// \ingroup PkgReebGraphRef
/// The number of independent cycles of the graph: arcs - nodes + connected components.
template <class ReebGraph>
std::size_t number_of_loops(const ReebGraph& rg)
{
  if(num_vertices(rg) == 0) return 0;
  // Components of the undirected graph, by union-find over the arcs.
  std::vector<std::size_t> parent(num_vertices(rg));
  for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&parent](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  std::size_t components = parent.size();
  for(auto [e, end] = edges(rg); e != end; ++e) {
    const std::size_t a = find(source(*e, rg)), b = find(target(*e, rg));
    if(a != b) { parent[a] = b; --components; }
  }
  return num_edges(rg) + components - num_vertices(rg);
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_REEB_GRAPH_TYPES_H
