// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The repair path: a soup that is not already a clean manifold, consistently oriented
// triangle mesh is repaired without merging or reordering the vertices of the file, then
// built into a Surface_mesh with CGAL's soup functions.

#ifndef CGAL_REEB_GRAPH_IO_REPAIR_SOUP_H
#define CGAL_REEB_GRAPH_IO_REPAIR_SOUP_H

#include <CGAL/Reeb_graph/IO/parse_text.h>
#include <CGAL/Reeb_graph/IO/mesh_input_report.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Reeb_graph_io_internal {

struct Pair_hash
{
  std::size_t operator()(const std::pair<std::size_t, std::size_t>& p) const
  {
    return std::hash<std::size_t>()(p.first * 0x9E3779B97F4A7C15ull ^ (p.second + 0x7F4A7C15ull));
  }
};

struct Triple_hash
{
  std::size_t operator()(const std::array<std::size_t, 3>& t) const
  {
    std::size_t h = t[0] * 0x9E3779B97F4A7C15ull;
    h ^= t[1] + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= t[2] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return h;
  }
};

inline std::pair<std::size_t, std::size_t> undirected(std::size_t a, std::size_t b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

// Records what orient_polygon_soup() does. The function copies its visitor, so the visitor
// only holds a pointer to the log.
struct Orientation_log
{
  std::set<std::pair<std::size_t, std::size_t> > non_manifold_edges;
  std::size_t non_manifold_vertices = 0;
  std::vector<std::size_t> flipped;   // faces whose orientation was reversed
  std::vector<std::pair<std::size_t, std::size_t> > copies;   // (original, copy)
};

struct Orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Orientation_log* log = nullptr;
  void non_manifold_edge(std::size_t i, std::size_t j, std::size_t) { log->non_manifold_edges.insert(undirected(i, j)); }
  void non_manifold_vertex(std::size_t, std::size_t) { ++log->non_manifold_vertices; }
  void duplicated_vertex(std::size_t original, std::size_t copy) { log->copies.emplace_back(original, copy); }
  void polygon_orientation_reversed(std::size_t f) { log->flipped.push_back(f); }
};


inline std::string zero_area_warning(std::size_t count, std::size_t first)
{
  return "kept " + plural(count, "zero-area face", "zero-area faces") + " (first: face " + std::to_string(first) +
         "); they only carry topology";
}

// The soup as the polygons of CGAL's soup functions.
template <class Point_3>
std::vector<std::vector<std::size_t> > soup_polygons(const Indexed_soup<Point_3>& soup)
{
  std::vector<std::vector<std::size_t> > polygons(soup.faces);
  for(std::size_t f = 0; f < soup.faces; ++f) {
    const std::size_t b = soup.begin_of(f);
    polygons[f].assign(soup.corners.begin() + std::ptrdiff_t(b), soup.corners.begin() + std::ptrdiff_t(b + soup.size_of(f)));
  }
  return polygons;
}

// The repairs, in this order: faces with a repeated vertex dropped, polygons fan-triangulated,
// duplicate triangles dropped, zero-area triangles counted, unused vertices dropped, then
// orient_polygon_soup() orients the faces and duplicates the vertices where the surface is not
// manifold (or not orientable), and polygon_soup_to_polygon_mesh() builds the mesh. Each step
// counts its repairs in the report, which gets one warning per kind of repair at the end.
template <class Point_3>
class Soup_repair
{
  typedef std::vector<std::size_t> Polygon;

public:
  Soup_repair(const std::string& path, Indexed_soup<Point_3>& soup, Mesh_input_report& report)
    : path_(path), report_(report)
  {
    points_.swap(soup.points);
    polygons_ = soup_polygons(soup);
    std::vector<std::uint32_t>().swap(soup.corners);
  }

  void run(Surface_mesh<Point_3>& mesh)
  {
    drop_faces_with_repeated_vertex();
    triangulate_polygons();
    drop_duplicate_triangles();
    count_zero_area_triangles();
    drop_unused_vertices();
    orient();
    keep_the_majority_orientation();
    count_cut_edges();
    build(mesh);
    add_warnings();
  }

private:
  // polygons_ becomes the polygons without a repeated vertex, face_ their file face
  void drop_faces_with_repeated_vertex()
  {
    std::vector<Polygon> kept;
    kept.reserve(polygons_.size());
    face_.reserve(polygons_.size());
    std::vector<std::size_t> sorted;
    for(std::size_t f = 0; f < polygons_.size(); ++f) {
      sorted = polygons_[f];
      std::sort(sorted.begin(), sorted.end());
      if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        if(report_.faces_with_repeated_vertex++ == 0) first_repeated_ = f;
        continue;
      }
      kept.push_back(std::move(polygons_[f]));
      face_.push_back(f);
    }
    polygons_.swap(kept);
  }

  // a fan from the first corner whose diagonals are not edges already
  void triangulate_polygons()
  {
    std::vector<Polygon> triangles;
    std::vector<std::size_t> triangle_face;
    triangles.reserve(polygons_.size());
    triangle_face.reserve(polygons_.size());
    std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> edges;
    bool any_polygon = false;
    for(const Polygon& p : polygons_) if(p.size() > 3) { any_polygon = true; break; }
    if(any_polygon)
      for(const Polygon& p : polygons_)
        for(std::size_t j = 0; j < p.size(); ++j) edges.insert(undirected(p[j], p[(j + 1) % p.size()]));
    for(std::size_t k = 0; k < polygons_.size(); ++k) {
      const Polygon& p = polygons_[k];
      const std::size_t n = p.size();
      if(n == 3) { triangles.push_back(p); triangle_face.push_back(face_[k]); continue; }
      ++report_.triangulated_polygons;
      std::size_t start = 0;
      if(n <= 64) {
        for(std::size_t s = 0; s < n; ++s) {
          bool free = true;
          for(std::size_t i = 2; i + 1 < n && free; ++i)
            if(edges.count(undirected(p[s], p[(s + i) % n]))) free = false;
          if(free) { start = s; break; }
        }
      }
      for(std::size_t i = 2; i + 1 < n; ++i) edges.insert(undirected(p[start], p[(start + i) % n]));
      for(std::size_t i = 1; i + 1 < n; ++i) {
        triangles.push_back(Polygon{p[start], p[(start + i) % n], p[(start + i + 1) % n]});
        triangle_face.push_back(face_[k]);
      }
    }
    polygons_.swap(triangles);
    face_.swap(triangle_face);
  }

  // the later of two triangles on the same three vertices, whatever their orientation
  void drop_duplicate_triangles()
  {
    std::unordered_map<std::array<std::size_t, 3>, std::size_t, Triple_hash> seen;
    seen.reserve(polygons_.size());
    std::size_t out = 0;
    for(std::size_t t = 0; t < polygons_.size(); ++t) {
      std::array<std::size_t, 3> key = {polygons_[t][0], polygons_[t][1], polygons_[t][2]};
      std::sort(key.begin(), key.end());
      const auto ins = seen.emplace(key, face_[t]);
      if(!ins.second) {
        if(report_.duplicate_faces++ == 0) { first_duplicate_ = face_[t]; first_duplicate_of_ = ins.first->second; }
        continue;
      }
      if(out != t) { polygons_[out] = std::move(polygons_[t]); face_[out] = face_[t]; }
      ++out;
    }
    polygons_.resize(out);
    face_.resize(out);
    if(polygons_.empty())
      fail(path_, "no usable face left: " + plural(report_.file_faces, "face", "faces") + " dropped (" +
                  std::to_string(report_.faces_with_repeated_vertex) + " with a repeated vertex, " +
                  std::to_string(report_.duplicate_faces) + " duplicate)");
  }

  void count_zero_area_triangles()
  {
    for(std::size_t t = 0; t < polygons_.size(); ++t)
      if(CGAL::collinear(points_[polygons_[t][0]], points_[polygons_[t][1]], points_[polygons_[t][2]]))
        if(report_.zero_area_faces++ == 0) first_zero_area_ = face_[t];
  }

  // CGAL::is_valid_polygon_mesh() rejects isolated vertices; the others keep their file order
  void drop_unused_vertices()
  {
    const std::size_t nv = points_.size();
    std::vector<std::size_t> new_id(nv, (std::numeric_limits<std::size_t>::max)());
    for(const Polygon& t : polygons_) for(std::size_t v : t) new_id[v] = 0;
    input_id_.reserve(nv);
    for(std::size_t v = 0; v < nv; ++v) {
      if(new_id[v] != 0) { if(report_.unused_vertices++ == 0) first_unused_ = v; continue; }
      new_id[v] = input_id_.size();
      input_id_.push_back(v);
    }
    if(report_.unused_vertices == 0) return;
    std::vector<Point_3> used_points;
    used_points.reserve(input_id_.size());
    for(std::size_t v : input_id_) used_points.push_back(points_[v]);
    points_.swap(used_points);
    for(Polygon& t : polygons_) for(std::size_t& v : t) v = new_id[v];
  }

  // orientation and manifoldness: the copies keep the file id of their original
  void orient()
  {
    Orientation_visitor visitor;
    visitor.log = &log_;
    try {
      CGAL::Polygon_mesh_processing::orient_polygon_soup(points_, polygons_, CGAL::parameters::visitor(visitor));
    } catch(const std::exception& e) {
      fail(path_, std::string("orienting the faces failed: ") + e.what());
    }
    report_.split_non_manifold_vertices = log_.copies.size();
    input_id_.resize(points_.size());
    for(const auto& c : log_.copies) input_id_[c.second] = input_id_[c.first];
  }

  // orient_polygon_soup() keeps the orientation of the first face of each component; flip
  // back the components where it flipped the majority, so that the orientation of most faces
  // of the file is kept
  void keep_the_majority_orientation()
  {
    const std::vector<Polygon>& triangles = polygons_;
    std::vector<char> was_flipped(triangles.size(), 0);
    for(std::size_t t : log_.flipped) was_flipped[t] = 1;
    std::vector<std::size_t> parent(triangles.size());
    for(std::size_t t = 0; t < parent.size(); ++t) parent[t] = t;
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
      while(parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; }
      return x;
    };
    std::unordered_map<std::pair<std::size_t, std::size_t>, std::size_t, Pair_hash> edge_face;
    edge_face.reserve(triangles.size() * 2);
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(std::size_t j = 0; j < 3; ++j) {
        const auto ins = edge_face.emplace(undirected(triangles[t][j], triangles[t][(j + 1) % 3]), t);
        if(!ins.second) parent[find(t)] = find(ins.first->second);
      }
    std::vector<std::size_t> size(triangles.size(), 0), flips(triangles.size(), 0);
    for(std::size_t t = 0; t < triangles.size(); ++t) { ++size[find(t)]; flips[find(t)] += std::size_t(was_flipped[t]); }
    for(std::size_t t = 0; t < triangles.size(); ++t) {
      const std::size_t r = find(t);
      if(2 * flips[r] > size[r]) std::reverse(polygons_[t].begin(), polygons_[t].end());
    }
    for(std::size_t t = 0; t < triangles.size(); ++t)
      if(parent[t] == t) flipped_ += (2 * flips[t] > size[t]) ? size[t] - flips[t] : flips[t];
    report_.reoriented = flipped_ > 0;
  }

  // edges with two faces that, after orientation, both run the same way: the cut that makes
  // a non-orientable component orientable
  void count_cut_edges()
  {
    struct Use { std::size_t faces = 0; long direction = 0; };
    std::unordered_map<std::pair<std::size_t, std::size_t>, Use, Pair_hash> uses;
    uses.reserve(polygons_.size() * 2);
    for(const Polygon& t : polygons_)
      for(std::size_t j = 0; j < 3; ++j) {
        const std::size_t a = input_id_[t[j]], b = input_id_[t[(j + 1) % 3]];
        Use& u = uses[undirected(a, b)];
        ++u.faces;
        u.direction += (a < b) ? 1 : -1;
      }
    for(const auto& e : uses)
      if(e.second.faces == 2 && e.second.direction != 0 && !log_.non_manifold_edges.count(e.first)) ++cut_edges_;
    report_.orientable = (cut_edges_ == 0);
  }

  void build(Surface_mesh<Point_3>& mesh)
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons_))
      fail(path_, "could not repair the surface into an oriented manifold (orient_polygon_soup left a non-manifold configuration)");
    mesh.clear();
    try {
      PMP::polygon_soup_to_polygon_mesh(points_, polygons_, mesh);
    } catch(const std::exception& e) {
      fail(path_, std::string("building the mesh failed: ") + e.what());
    }
    if(mesh.number_of_vertices() != points_.size() || mesh.number_of_faces() != polygons_.size() ||
       !CGAL::is_valid_polygon_mesh(mesh))
      fail(path_, "building the mesh failed (the repaired soup is not a valid polygon mesh)");
    typedef typename Surface_mesh<Point_3>::Vertex_index Vertex_index;
    auto ids = mesh.template add_property_map<Vertex_index, std::size_t>("v:input_id", 0).first;
    for(std::size_t v = 0; v < points_.size(); ++v)
      ids[Vertex_index(static_cast<typename Surface_mesh<Point_3>::size_type>(v))] = input_id_[v];
  }

  void add_warnings()
  {
    Mesh_input_report& r = report_;
    if(r.triangulated_polygons)
      r.warnings.push_back("triangulated " + plural(r.triangulated_polygons, "polygon", "polygons") +
                           " with more than 3 vertices (fan triangulation)");
    if(r.faces_with_repeated_vertex)
      r.warnings.push_back("dropped " + plural(r.faces_with_repeated_vertex, "face", "faces") +
                           " with a repeated vertex (first: face " + std::to_string(first_repeated_) + ")");
    if(r.duplicate_faces)
      r.warnings.push_back("dropped " + plural(r.duplicate_faces, "duplicate face", "duplicate faces") +
                           " (first: face " + std::to_string(first_duplicate_) + ", same vertices as face " +
                           std::to_string(first_duplicate_of_) + ")");
    if(r.zero_area_faces) r.warnings.push_back(zero_area_warning(r.zero_area_faces, first_zero_area_));
    if(r.unused_vertices)
      r.warnings.push_back("dropped " + plural(r.unused_vertices, "vertex", "vertices") +
                           " used by no face (first: vertex " + std::to_string(first_unused_) +
                           "); \"v:input_id\" gives the file id of each mesh vertex");
    if(r.reoriented)
      r.warnings.push_back("flipped " + plural(flipped_, "face", "faces") + " to orient the surface consistently");
    if(!log_.non_manifold_edges.empty())
      r.warnings.push_back("split " + plural(log_.non_manifold_edges.size(), "non-manifold edge", "non-manifold edges") +
                           " (edges with more than 2 faces)");
    if(!r.orientable)
      r.warnings.push_back("the surface is not orientable: cut open along " + plural(cut_edges_, "edge", "edges") +
                           "; the Reeb graph is that of the cut surface");
    if(r.split_non_manifold_vertices)
      r.warnings.push_back("made " + plural(r.split_non_manifold_vertices, "vertex copy", "vertex copies") +
                           " at " + plural(log_.non_manifold_vertices, "vertex", "vertices") +
                           " to make the surface manifold; copies keep the file id in \"v:input_id\"");
  }

  const std::string& path_;
  Mesh_input_report& report_;
  std::vector<Point_3> points_;
  std::vector<Polygon> polygons_;           // after triangulation, the triangles
  std::vector<std::size_t> face_;           // the file face of each polygon
  std::vector<std::size_t> input_id_;       // the file vertex of each point
  Orientation_log log_;
  std::size_t first_repeated_ = 0, first_duplicate_ = 0, first_duplicate_of_ = 0, first_zero_area_ = 0, first_unused_ = 0;
  std::size_t flipped_ = 0, cut_edges_ = 0;
};

// Repairs `soup` (which it consumes) into `mesh`, counting the repairs in `report`.
template <class Point_3>
void repair_soup_into_mesh(const std::string& path, Indexed_soup<Point_3>& soup, Surface_mesh<Point_3>& mesh,
                           Mesh_input_report& report)
{
  Soup_repair<Point_3>(path, soup, report).run(mesh);
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_REPAIR_SOUP_H
