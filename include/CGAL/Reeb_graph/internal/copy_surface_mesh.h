// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Setup of the data flow: a copy of a mesh's connectivity, element by element with indices
// kept, into a Surface_mesh whose buffers are reused from one copy to the next.

#ifndef CGAL_REEB_GRAPH_INTERNAL_COPY_SURFACE_MESH_H
#define CGAL_REEB_GRAPH_INTERNAL_COPY_SURFACE_MESH_H

#include <CGAL/Surface_mesh.h>

#include <cstddef>

namespace CGAL {
namespace Reeb_graph_internal {

// Makes `to` a copy of `from` (a Surface_mesh without removed elements) whose vertex v is at
// `point_of(v)`, with room for `extra_vertices` more vertices (and the edges and faces that a
// cut adds with them). Much cheaper than add_face(), which searches and relinks around every
// vertex, and than operator=, which clones every property of `from` and leaves no room to
// grow. The property maps of `to` are kept, their values reset to their defaults.
template <class SourceMesh, class P, class PointOf>
void copy_surface_mesh(const SourceMesh& from, Surface_mesh<P>& to, PointOf point_of,
                       std::size_t extra_vertices = 0, std::size_t extra_edges = 0, std::size_t extra_faces = 0)
{
  typedef Surface_mesh<P> Mesh;
  typedef typename Mesh::size_type size_type;
  const std::size_t nv = num_vertices(from), ne = num_edges(from), nf = num_faces(from);
  to.resize(0, 0, 0);   // keeps the capacity; the values below are written anew
  to.reserve(size_type(nv + extra_vertices), size_type(ne + extra_edges), size_type(nf + extra_faces));
  to.resize(size_type(nv), size_type(ne), size_type(nf));
  for(auto h : halfedges(from)) {
    const typename Mesh::Halfedge_index g{size_type(h)};
    to.set_target(g, typename Mesh::Vertex_index(size_type(target(h, from))));
    to.set_next(g, typename Mesh::Halfedge_index(size_type(next(h, from))));
    to.set_face(g, is_border(h, from) ? Mesh::null_face() : typename Mesh::Face_index(size_type(face(h, from))));
  }
  for(auto v : vertices(from)) {
    const typename Mesh::Vertex_index w{size_type(v)};
    const auto h = halfedge(v, from);
    to.set_halfedge(w, h == SourceMesh::null_halfedge() ? Mesh::null_halfedge()
                                                         : typename Mesh::Halfedge_index(size_type(h)));
    to.point(w) = point_of(v);
  }
  for(auto f : faces(from))
    to.set_halfedge(typename Mesh::Face_index(size_type(f)), typename Mesh::Halfedge_index(size_type(halfedge(f, from))));
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
