// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Surface_mesh of checked NumPy arrays, built halfedge by halfedge in O(n + m): the sides
// of the faces are bucketed by their smaller vertex (a counting sort), the two sides of an
// edge found in their bucket, and the border halfedges linked at their vertices.
// Surface_mesh::add_face() searches and relinks around each vertex instead: on a 360k-face
// torus it took 110 ms, four times the Reeb graph computation on that mesh.

#include "mesh_arrays.h"

#include "bindings.h"

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdint>
#include <sstream>
#include <vector>

namespace reeb_graph_python {
namespace {

typedef Mesh::size_type Index;
constexpr Index none = Index(-1);

[[noreturn]] void fail(const std::string& what) { throw CGAL::Reeb_graph_error(what); }

// Side c of the faces (c = 3 * face + k) goes from vertex faces[c] to the next corner's vertex.
struct Sides
{
  const std::vector<std::size_t>& faces;
  std::size_t from(std::size_t c) const { return faces[c]; }
  std::size_t to(std::size_t c) const { return faces[c - c % 3 + (c + 1) % 3]; }
  std::size_t low(std::size_t c) const { return (std::min)(from(c), to(c)); }
  std::size_t high(std::size_t c) const { return (std::max)(from(c), to(c)); }
};

void check_distinct_corners(const Mesh_arrays& arrays)
{
  for(std::size_t j = 0; 3 * j < arrays.faces.size(); ++j) {
    const std::size_t* f = &arrays.faces[3 * j];
    if(f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      std::ostringstream os;
      os << "face " << j << " (vertices " << f[0] << ", " << f[1] << ", " << f[2] << ") uses a vertex twice";
      fail(os.str());
    }
  }
}

// A side in the bucket of its smaller vertex: its larger vertex (read without going back to
// the faces: the scan of a bucket is then sequential) and its index.
struct Bucketed_side
{
  Index high, side;
};

// The sides sorted by their smaller vertex: those of vertex a are order[first[a] .. first[a + 1]).
void bucket_sides(const Sides& s, std::size_t n, std::vector<Index>& first, std::vector<Bucketed_side>& order)
{
  const std::size_t count = s.faces.size();
  first.assign(n + 1, 0);
  for(std::size_t c = 0; c < count; ++c) ++first[s.low(c) + 1];
  for(std::size_t a = 0; a < n; ++a) first[a + 1] += first[a];
  std::vector<Index> next(first.begin(), first.end() - 1);
  order.resize(count);
  for(std::size_t c = 0; c < count; ++c) order[next[s.low(c)]++] = Bucketed_side{Index(s.high(c)), Index(c)};
}

[[noreturn]] void fail_edge(const Sides& s, const std::vector<Index>& sides)
{
  std::ostringstream os;
  if(sides.size() > 2) {
    os << "the edge between vertices " << s.low(sides[0]) << " and " << s.high(sides[0]) << " has " << sides.size()
       << " faces (";
    for(std::size_t i = 0; i < sides.size(); ++i) os << (i ? ", " : "") << sides[i] / 3;
    os << "): a non-manifold edge";
  } else {
    os << "faces " << sides[0] / 3 << " and " << sides[1] / 3 << " have the same edge from vertex " << s.from(sides[0])
       << " to vertex " << s.to(sides[0]) << ": the faces are not consistently oriented";
  }
  fail(os.str());
}

// halfedge[c]: the halfedge of side c; the two sides of an edge get halfedges 2e and 2e + 1,
// a side alone gets 2e (2e + 1 is then a border halfedge). Returns the number of edges.
Index pair_sides(const Sides& s, std::size_t n, std::vector<Index>& halfedge)
{
  std::vector<Index> first, same_edge;
  std::vector<Bucketed_side> order;
  bucket_sides(s, n, first, order);
  halfedge.assign(s.faces.size(), none);
  Index edges = 0;
  for(std::size_t a = 0; a < n; ++a)
    for(Index i = first[a]; i < first[a + 1]; ++i) {
      const Index c = order[i].side;
      if(halfedge[c] != none) continue;
      same_edge.assign(1, c);
      for(Index k = i + 1; k < first[a + 1]; ++k)
        if(order[k].high == order[i].high) same_edge.push_back(order[k].side);
      if(same_edge.size() > 2 || (same_edge.size() == 2 && s.from(same_edge[1]) == s.from(c))) fail_edge(s, same_edge);
      halfedge[c] = 2 * edges;
      if(same_edge.size() == 2) halfedge[same_edge[1]] = 2 * edges + 1;
      ++edges;
    }
  return edges;
}

[[noreturn]] void fail_several_fans(std::size_t v)
{
  // the message of the Reeb graph builder for the same mesh
  fail("vertex " + std::to_string(v) + " is not manifold (its faces form several fans)");
}

// Each border halfedge goes to the border halfedge that leaves its target; a vertex with two
// border halfedges leaving it is the apex of several fans.
void link_border(Mesh& mesh, std::size_t n)
{
  std::vector<Index> leaving(n, none);
  for(Index h = 1; h < mesh.number_of_halfedges(); h += 2) {
    const Mesh::Halfedge_index b(h);
    if(!mesh.is_border(b)) continue;
    const std::size_t source = std::size_t(mesh.target(mesh.opposite(b)));
    if(leaving[source] != none) fail_several_fans(source);
    leaving[source] = h;
  }
  std::vector<bool> arrived(n, false);
  for(Index h = 1; h < mesh.number_of_halfedges(); h += 2) {
    const Mesh::Halfedge_index b(h);
    if(!mesh.is_border(b)) continue;
    const std::size_t target = std::size_t(mesh.target(b));
    if(arrived[target] || leaving[target] == none) fail_several_fans(target);
    arrived[target] = true;
    mesh.set_next(b, Mesh::Halfedge_index(leaving[target]));
    mesh.set_halfedge(mesh.target(b), b);   // a border vertex points to its incoming border halfedge
  }
}

} // namespace

Mesh build_mesh(const Mesh_arrays& arrays)
{
  check_distinct_corners(arrays);
  const std::size_t n = arrays.number_of_vertices(), m = arrays.faces.size() / 3;
  const Sides s{arrays.faces};
  std::vector<Index> halfedge;
  const Index edges = pair_sides(s, n, halfedge);

  Mesh mesh;
  mesh.resize(Index(n), edges, Index(m));
  for(std::size_t i = 0; i < n; ++i) {
    const Mesh::Vertex_index v{Index(i)};
    mesh.point(v) = Point(arrays.points[3 * i], arrays.points[3 * i + 1], arrays.points[3 * i + 2]);
    mesh.set_halfedge(v, Mesh::null_halfedge());
  }
  for(Index h = 1; h < 2 * edges; h += 2) mesh.set_face(Mesh::Halfedge_index(h), Mesh::null_face());
  for(std::size_t c = 0; c < 3 * m; ++c) {
    const Mesh::Halfedge_index h(halfedge[c]);
    const Mesh::Vertex_index target{Index(s.to(c))};
    const Mesh::Face_index f{Index(c / 3)};
    mesh.set_target(h, target);
    mesh.set_target(mesh.opposite(h), Mesh::Vertex_index(Index(s.from(c))));
    mesh.set_face(h, f);
    mesh.set_next(h, Mesh::Halfedge_index(halfedge[c - c % 3 + (c + 1) % 3]));
    mesh.set_halfedge(target, h);
    if(c % 3 == 0) mesh.set_halfedge(f, h);
  }
  link_border(mesh, n);
  return mesh;
}

bool built_mesh_is_valid(const py::handle& V, const py::handle& F)
{
  return CGAL::is_valid_polygon_mesh(build_mesh(mesh_arrays_from_numpy(V, F)));
}

} // namespace reeb_graph_python
