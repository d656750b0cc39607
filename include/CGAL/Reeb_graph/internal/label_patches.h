// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the data flow: the patches (the paper's shells) are the connected components of
// the cut mesh that do not cross a contour edge. When only a part of the mesh was cut, they
// are made of the components of the cut part and of the rest of the input.

#ifndef CGAL_REEB_GRAPH_INTERNAL_LABEL_PATCHES_H
#define CGAL_REEB_GRAPH_INTERNAL_LABEL_PATCHES_H

#include <CGAL/Reeb_graph/internal/cut_along_contours.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// The contour edges, for the search of the patches. They were all added by the cut, after the
// edges of the input, so the index settles almost every edge without a look at the bits of
// "e:contour" (PMP::connected_components asks once per halfedge).
template <class Point_3>
struct Contour_edge_map
{
  typedef typename Cut_mesh<Point_3>::Mesh::Edge_index key_type;
  typedef bool value_type;
  typedef bool reference;
  typedef boost::readable_property_map_tag category;
  const Cut_mesh<Point_3>* cut;
  friend bool get(const Contour_edge_map& m, key_type e)
  { return std::size_t(e) >= m.cut->input_edges && m.cut->is_contour[e]; }
};

// No patch, no node, no vertex.
constexpr std::size_t none = std::size_t(-1);

// Fills the face property "f:patch" of the cut mesh and returns the number of patches.
template <class Point_3>
std::size_t label_patches(Cut_mesh<Point_3>& cut)
{
  typedef typename Cut_mesh<Point_3>::Mesh Mesh;
  auto patch = cut.mesh.template add_property_map<typename Mesh::Face_index, std::size_t>("f:patch", 0).first;
  return Polygon_mesh_processing::connected_components(
      cut.mesh, patch, parameters::edge_is_constrained_map(Contour_edge_map<Point_3>{&cut}));
}

// The patches of the faces of the input outside the cut part: their labels (connected
// components of the input without the part) and the patch of each label.
struct Outside_patches
{
  std::vector<std::uint32_t> label_of_face;   // per input face; meaningless inside the part
  std::vector<std::size_t> patch_of_label;
  std::size_t patch_of_input_face(std::size_t f) const { return patch_of_label[label_of_face[f]]; }
};

// Labels the connected components of the faces of `input` that are not in `part`, numbered in
// the order of their first face; returns the number of labels.
// A union-find over the edges in index order, not a search: connected_components with the
// edges of the part as constraints searches in an order that the many short constraints make
// cache-unfriendly (2.3 times slower on a torus of 2M faces).
template <class Mesh>
std::size_t label_faces_outside(const Mesh& input, const Index_subset& part, std::vector<std::uint32_t>& label)
{
  // The root of a set is its first face: parent[f] <= f always. The two faces of an edge are
  // read from one place (its two halfedges), so the pass reads the mesh in memory order.
  label.resize(num_faces(input));
  std::iota(label.begin(), label.end(), std::uint32_t(0));
  auto find = [&label](std::uint32_t x) { while(label[x] != x) x = label[x] = label[label[x]]; return x; };
  for(auto e : edges(input)) {
    const auto h = halfedge(e, input), o = opposite(h, input);
    if(is_border(h, input) || is_border(o, input)) continue;
    const std::uint32_t f(face(h, input)), g(face(o, input));
    if(part.contains(f) || part.contains(g)) continue;
    const std::uint32_t a = find(f), b = find(g);
    if(a < b) label[b] = a;
    else if(b < a) label[a] = b;
  }
  // In index order the parent of a face is already a label when the face is reached.
  std::uint32_t labels = 0;
  for(std::size_t f = 0; f < label.size(); ++f)
    if(!part.contains(f)) label[f] = label[f] == f ? labels++ : label[label[f]];
  return labels;
}

// The patches when only a part of the input was cut (`cut.is_part`): the pieces of the part
// (connected components of the cut part) and the components of the rest of the input, joined
// across the border of the part. Fills "f:patch" of the cut part and `outside`; returns the
// number of patches.
template <class Point_3>
std::size_t label_patches(const Surface_mesh<Point_3>& input, Cut_mesh<Point_3>& cut, Outside_patches& outside)
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::size_type size_type;
  typedef typename Mesh::Halfedge_index Halfedge;
  const std::size_t pieces = label_patches(cut);
  const std::size_t labels = label_faces_outside(input, cut.part_faces, outside.label_of_face);
  // Union-find over the labels, then the pieces; a border halfedge of the part that is not
  // one of the input has a piece on one side and an outside face on the other.
  std::vector<std::size_t> root(labels + pieces);
  std::iota(root.begin(), root.end(), std::size_t(0));
  auto find = [&root](std::size_t x) { while(root[x] != x) x = root[x] = root[root[x]]; return x; };
  auto patch = cut.mesh.template property_map<typename Mesh::Face_index, std::size_t>("f:patch").first;
  for(std::size_t k = 0; k < cut.input_edges; ++k)
    for(std::size_t j = 0; j < 2; ++j) {
      const Halfedge g(size_type(2 * k + j)), h(size_type(2 * std::size_t(cut.part_edges.members()[k]) + j));
      if(!is_border(g, cut.mesh) || is_border(h, input)) continue;
      root[find(labels + patch[face(opposite(g, cut.mesh), cut.mesh)])] = find(outside.label_of_face[face(h, input)]);
    }
  // Patches numbered by their first outside label, then by their first piece.
  std::vector<std::size_t> number(labels + pieces, none);
  std::size_t patches = 0;
  for(std::size_t x = 0; x < labels + pieces; ++x)
    if(number[find(x)] == none) number[find(x)] = patches++;
  outside.patch_of_label.resize(labels);
  for(std::size_t l = 0; l < labels; ++l) outside.patch_of_label[l] = number[find(l)];
  for(auto f : faces(cut.mesh)) patch[f] = number[find(labels + patch[f])];
  return patches;
}

// The patch of input vertex `u` (on a face) when `cut` is the cut of a part of `input`: that of
// a face around it, of the part (`patch` is its "f:patch") or outside it.
template <class Point_3, class PatchMap>
std::size_t patch_of_input_vertex(const Surface_mesh<Point_3>& input, const Cut_mesh<Point_3>& cut,
                                  const PatchMap& patch, const Outside_patches& outside, std::size_t u)
{
  typedef typename Surface_mesh<Point_3>::Vertex_index Vertex;
  auto face_around = [](Vertex v, const Surface_mesh<Point_3>& m) {
    const auto h = halfedge(v, m);
    return face(is_border(h, m) ? opposite(next(h, m), m) : h, m);
  };
  if(!cut.part_vertices.contains(u))
    return outside.patch_of_input_face(face_around(Vertex(typename Surface_mesh<Point_3>::size_type(u)), input));
  return patch[face_around(cut.vertex_of_input(u), cut.mesh)];
}

// Fills "f:patch" of `whole`, the cut of the whole input, from the labels of `part`, a cut of
// a part of it along the same contours: both cuts added the same faces in the same order.
template <class Point_3>
void copy_patch_labels(const Cut_mesh<Point_3>& part, const Outside_patches& outside, Cut_mesh<Point_3>& whole)
{
  typedef typename Cut_mesh<Point_3>::Mesh::Face_index Face;
  typedef typename Cut_mesh<Point_3>::size_type size_type;
  if(num_faces(whole.mesh) - whole.input_faces != num_faces(part.mesh) - part.input_faces)
    throw Reeb_graph_error("internal error: the cut of the whole mesh differs from the cut of its part");
  const auto part_patch = part.mesh.template property_map<Face, std::size_t>("f:patch").first;
  auto patch = whole.mesh.template add_property_map<Face, std::size_t>("f:patch", 0).first;
  for(Face f : faces(whole.mesh)) {
    const std::size_t i = f;
    if(i >= whole.input_faces) patch[f] = part_patch[Face(size_type(part.input_faces + i - whole.input_faces))];
    else if(part.part_faces.contains(i)) patch[f] = part_patch[Face(size_type(part.part_faces.number(i)))];
    else patch[f] = outside.patch_of_input_face(i);
  }
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
