// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The segmentation that comes with the Reeb graph: the mesh cut along the critical loops,
// one patch per arc, and the critical loops themselves.

#ifndef CGAL_REEB_GRAPH_REEB_GRAPH_SEGMENTATION_H
#define CGAL_REEB_GRAPH_REEB_GRAPH_SEGMENTATION_H

#include <CGAL/Reeb_graph/Reeb_graph_builder.h>
#include <CGAL/Reeb_graph/internal/patch_topology.h>

#include <cstddef>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// The shape of a patch, from the number of its boundary components that run along critical
/// loops: none (a whole closed component: `sphere`, or one bounded by the mesh border only:
/// `disk`), one (`cone`, the patch of an extremum), two (`cylinder`) or more (`junction`).
enum class Reeb_graph_patch_type { sphere, disk, cone, cylinder, junction };

/// \ingroup PkgReebGraphRef
/// Name of a patch type: "sphere", "disk", "cone", "cylinder" or "junction".
inline const char* to_string(Reeb_graph_patch_type t)
{
  switch(t) {
    case Reeb_graph_patch_type::sphere: return "sphere";
    case Reeb_graph_patch_type::disk: return "disk";
    case Reeb_graph_patch_type::cone: return "cone";
    case Reeb_graph_patch_type::cylinder: return "cylinder";
    default: return "junction";
  }
}

/*!
\ingroup PkgReebGraphRef
The segmentation of a mesh by the critical loops of a function, computed with its Reeb graph:
patch `i` is swept by the arc whose `patch` is `i`.
*/
template <class Point_3>
class Reeb_graph_segmentation
{
public:
  /// The mesh cut along the critical loops (its first vertices are those of the input).
  typedef Surface_mesh<Point_3> Mesh;

  /// One patch: the faces of one arc.
  struct Patch
  {
    /// the shape of the patch
    Reeb_graph_patch_type type = Reeb_graph_patch_type::sphere;
    /// the number of faces of `mesh` in the patch
    std::size_t faces = 0;
    std::size_t boundary_components = 0;            ///< all, mesh border included
    std::size_t critical_boundary_components = 0;   ///< those along critical loops
    long genus = 0;                                 ///< 0 once every saddle is processed
    /// the area of the patch
    double area = 0;
    /// @{
    /// the critical loops at its two ends: indices in `loops`, at the lower and at the upper node of the arc
    std::vector<std::size_t> lower_loops, upper_loops;
    /// @}

    /// \cond SKIP_IN_MANUAL
    Patch() = default;
    // The shape of a region of the cut mesh, from its boundary cycles.
    explicit Patch(const Reeb_graph_internal::Region_topology& t)
      : faces(t.faces), boundary_components(t.boundary_cycles),
        critical_boundary_components(t.cut_boundary_cycles), genus(t.genus()), area(t.area)
    {
      type = t.cut_boundary_cycles == 0 ? (t.boundary_cycles == 0 ? Reeb_graph_patch_type::sphere : Reeb_graph_patch_type::disk)
           : t.cut_boundary_cycles == 1 ? Reeb_graph_patch_type::cone
           : t.cut_boundary_cycles == 2 ? Reeb_graph_patch_type::cylinder : Reeb_graph_patch_type::junction;
    }
    /// \endcond
  };

  /// One critical loop of a saddle (an arc to the border on surfaces with border).
  struct Critical_loop
  {
    std::size_t saddle = 0;           ///< input vertex index
    bool closed = true;               ///< false for an arc that ends on the border
    std::vector<Point_3> polyline;    ///< from the saddle (back to it when closed)
    /// the barycenter of the points of the loop (the saddle counted once)
    Point_3 barycenter;
    /// the crossed input edges as (lower vertex, upper vertex, t): the point is (1-t) lower + t upper
    std::vector<std::tuple<std::size_t, std::size_t, double> > crossings;
    /// @{
    /// the patches below and above the loop
    std::size_t patch_below = 0, patch_above = 0;
    /// @}
  };

  Mesh mesh;                          ///< the cut mesh
  std::vector<std::size_t> face_patch;///< patch of each face of `mesh`, by face index
  std::vector<Patch> patches;         ///< indexed by patch id (= arc `patch`)
  /// the critical loops, in the order of the builder's critical contours
  std::vector<Critical_loop> loops;

  /// fills the segmentation from the last computation of `builder`.
  template <class TriangleMesh, class Traits, class ConcurrencyTag>
  void assign(const Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>& builder, std::size_t number_of_arcs)
  {
    mesh = builder.cut_mesh();
    face_patch.assign(num_faces(mesh), 0);
    for(auto f : faces(mesh)) face_patch[std::size_t(f)] = builder.arc_of_face(f);
    describe_patches(builder, number_of_arcs);
    describe_loops(builder);
  }

private:
  template <class Builder>
  void describe_patches(const Builder& builder, std::size_t number_of_arcs)
  {
    const auto& is_contour = builder.cut().is_contour;
    const auto topology = Reeb_graph_internal::compute_region_topology(
        mesh, number_of_arcs, [this](typename Mesh::Face_index f) { return face_patch[std::size_t(f)]; },
        [&is_contour](typename Mesh::Edge_index e) { return bool(is_contour[e]); });
    patches = std::vector<Patch>(topology.begin(), topology.end());
    // The loops at the ends of an arc: those of the first and last patches of its chain.
    const auto& assembly = builder.assembly();
    for(std::size_t q = 0; q < assembly.patch_ends.size(); ++q) {
      Patch& p = patches[assembly.arc_of_patch[q]];
      const auto& ends = assembly.patch_ends[q];
      if(assembly.node_of_vertex[ends.lower] != Reeb_graph_internal::none)
        p.lower_loops.insert(p.lower_loops.end(), ends.lower_loops.begin(), ends.lower_loops.end());
      if(assembly.node_of_vertex[ends.upper] != Reeb_graph_internal::none)
        p.upper_loops.insert(p.upper_loops.end(), ends.upper_loops.begin(), ends.upper_loops.end());
    }
  }

  template <class Builder>
  void describe_loops(const Builder& builder)
  {
    loops.assign(builder.number_of_critical_contours(), Critical_loop());
    for(std::size_t i = 0; i < loops.size(); ++i) {
      Critical_loop& l = loops[i];
      l.saddle = builder.critical_contour_saddle(i);
      l.closed = builder.critical_contour_is_loop(i);
      l.polyline = builder.critical_contour_polyline(i);
      std::vector<Point_3> pts(l.polyline.begin(), l.polyline.end() - (l.closed ? 1 : 0));
      l.barycenter = typename Builder::Traits().construct_barycenter_object()(pts);
      for(const auto& x : builder.critical_contour_crossings(i)) l.crossings.emplace_back(x.lower, x.upper, x.t);
    }
    const auto& assembly = builder.assembly();
    for(std::size_t q = 0; q < assembly.patch_ends.size(); ++q) {
      for(std::size_t c : assembly.patch_ends[q].lower_loops) loops[c].patch_above = assembly.arc_of_patch[q];
      for(std::size_t c : assembly.patch_ends[q].upper_loops) loops[c].patch_below = assembly.arc_of_patch[q];
    }
  }
};

} // namespace CGAL

#endif
