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
// manifold (or not orientable), and polygon_soup_to_polygon_mesh() builds the mesh. Counts
// each repair in `report` with one warning.
template <class Point_3>
void repair_soup_into_mesh(const std::string& path, Indexed_soup<Point_3>& soup, Surface_mesh<Point_3>& mesh,
                           Mesh_input_report& report)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef std::vector<std::size_t> Polygon;
  std::vector<Point_3> points;
  points.swap(soup.points);
  std::vector<Polygon> polygons = soup_polygons(soup);
  std::vector<std::uint32_t>().swap(soup.corners);
  const std::size_t nv = points.size();

  // 1. faces with a repeated vertex
  std::vector<Polygon> kept;
  std::vector<std::size_t> kept_face;   // file face of each kept polygon
  kept.reserve(polygons.size());
  kept_face.reserve(polygons.size());
  std::size_t first_repeated = 0;
  {
    std::vector<std::size_t> sorted;
    for(std::size_t f = 0; f < polygons.size(); ++f) {
      sorted = polygons[f];
      std::sort(sorted.begin(), sorted.end());
      if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        if(report.faces_with_repeated_vertex++ == 0) first_repeated = f;
        continue;
      }
      kept.push_back(std::move(polygons[f]));
      kept_face.push_back(f);
    }
  }
  std::vector<Polygon>().swap(polygons);

  // 2. triangulation: a fan from the first corner whose diagonals are not edges already
  std::vector<Polygon> triangles;
  std::vector<std::size_t> triangle_face;
  triangles.reserve(kept.size());
  triangle_face.reserve(kept.size());
  {
    std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> edges;
    bool any_polygon = false;
    for(const Polygon& p : kept) if(p.size() > 3) { any_polygon = true; break; }
    if(any_polygon)
      for(const Polygon& p : kept)
        for(std::size_t j = 0; j < p.size(); ++j) edges.insert(undirected(p[j], p[(j + 1) % p.size()]));
    for(std::size_t k = 0; k < kept.size(); ++k) {
      const Polygon& p = kept[k];
      const std::size_t n = p.size();
      if(n == 3) { triangles.push_back(p); triangle_face.push_back(kept_face[k]); continue; }
      ++report.triangulated_polygons;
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
        triangle_face.push_back(kept_face[k]);
      }
    }
  }
  std::vector<Polygon>().swap(kept);

  // 3. duplicate triangles (same vertex set)
  std::size_t first_duplicate = 0, first_duplicate_of = 0;
  {
    std::unordered_map<std::array<std::size_t, 3>, std::size_t, Triple_hash> seen;
    seen.reserve(triangles.size());
    std::size_t out = 0;
    for(std::size_t t = 0; t < triangles.size(); ++t) {
      std::array<std::size_t, 3> key = {triangles[t][0], triangles[t][1], triangles[t][2]};
      std::sort(key.begin(), key.end());
      const auto ins = seen.emplace(key, triangle_face[t]);
      if(!ins.second) {
        if(report.duplicate_faces++ == 0) { first_duplicate = triangle_face[t]; first_duplicate_of = ins.first->second; }
        continue;
      }
      if(out != t) { triangles[out] = std::move(triangles[t]); triangle_face[out] = triangle_face[t]; }
      ++out;
    }
    triangles.resize(out);
    triangle_face.resize(out);
  }
  if(triangles.empty())
    fail(path, "no usable face left: " + plural(report.file_faces, "face", "faces") + " dropped (" +
                  std::to_string(report.faces_with_repeated_vertex) + " with a repeated vertex, " +
                  std::to_string(report.duplicate_faces) + " duplicate)");

  // 4. zero-area triangles and unused vertices
  std::size_t first_zero_area = 0;
  for(std::size_t t = 0; t < triangles.size(); ++t)
    if(CGAL::collinear(points[triangles[t][0]], points[triangles[t][1]], points[triangles[t][2]]))
      if(report.zero_area_faces++ == 0) first_zero_area = triangle_face[t];
  // unused vertices are dropped (CGAL::is_valid_polygon_mesh() rejects isolated vertices);
  // the others keep their file order
  std::size_t first_unused = 0;
  std::vector<std::size_t> input_id;   // file vertex of each soup point
  {
    std::vector<std::size_t> new_id(nv, (std::numeric_limits<std::size_t>::max)());
    for(const Polygon& t : triangles) for(std::size_t v : t) new_id[v] = 0;
    input_id.reserve(nv);
    for(std::size_t v = 0; v < nv; ++v) {
      if(new_id[v] != 0) { if(report.unused_vertices++ == 0) first_unused = v; continue; }
      new_id[v] = input_id.size();
      input_id.push_back(v);
    }
    if(report.unused_vertices != 0) {
      std::vector<Point_3> used_points;
      used_points.reserve(input_id.size());
      for(std::size_t v : input_id) used_points.push_back(points[v]);
      points.swap(used_points);
      for(Polygon& t : triangles) for(std::size_t& v : t) v = new_id[v];
    }
  }

  // 5. orientation and manifoldness
  Orientation_log log;
  Orientation_visitor visitor;
  visitor.log = &log;
  try {
    PMP::orient_polygon_soup(points, triangles, CGAL::parameters::visitor(visitor));
  } catch(const std::exception& e) {
    fail(path, std::string("orienting the faces failed: ") + e.what());
  }
  report.split_non_manifold_vertices = log.copies.size();
  input_id.resize(points.size());
  for(const auto& c : log.copies) input_id[c.second] = input_id[c.first];

  // orient_polygon_soup() keeps the orientation of the first face of each component; flip
  // back the components where it flipped the majority, so that the orientation of most faces
  // of the file is kept
  std::size_t flipped = 0;
  {
    std::vector<char> was_flipped(triangles.size(), 0);
    for(std::size_t t : log.flipped) was_flipped[t] = 1;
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
      if(2 * flips[r] > size[r]) std::reverse(triangles[t].begin(), triangles[t].end());
    }
    for(std::size_t t = 0; t < triangles.size(); ++t)
      if(parent[t] == t) flipped += (2 * flips[t] > size[t]) ? size[t] - flips[t] : flips[t];
  }
  report.reoriented = flipped > 0;

  // edges with two faces that, after orientation, both run the same way: the cut that makes
  // a non-orientable component orientable
  std::size_t cut_edges = 0;
  {
    struct Use { std::size_t faces = 0; long direction = 0; };
    std::unordered_map<std::pair<std::size_t, std::size_t>, Use, Pair_hash> uses;
    uses.reserve(triangles.size() * 2);
    for(const Polygon& t : triangles)
      for(std::size_t j = 0; j < 3; ++j) {
        const std::size_t a = input_id[t[j]], b = input_id[t[(j + 1) % 3]];
        Use& u = uses[undirected(a, b)];
        ++u.faces;
        u.direction += (a < b) ? 1 : -1;
      }
    for(const auto& e : uses)
      if(e.second.faces == 2 && e.second.direction != 0 && !log.non_manifold_edges.count(e.first)) ++cut_edges;
  }
  report.orientable = (cut_edges == 0);

  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles))
    fail(path, "could not repair the surface into an oriented manifold (orient_polygon_soup left a non-manifold configuration)");

  // 6. the mesh
  mesh.clear();
  try {
    PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  } catch(const std::exception& e) {
    fail(path, std::string("building the mesh failed: ") + e.what());
  }
  if(mesh.number_of_vertices() != points.size() || mesh.number_of_faces() != triangles.size() ||
     !CGAL::is_valid_polygon_mesh(mesh))
    fail(path, "building the mesh failed (the repaired soup is not a valid polygon mesh)");
  typedef typename CGAL::Surface_mesh<Point_3>::Vertex_index Vertex_index;
  auto ids = mesh.template add_property_map<Vertex_index, std::size_t>("v:input_id", 0).first;
  for(std::size_t v = 0; v < points.size(); ++v) ids[Vertex_index(static_cast<typename CGAL::Surface_mesh<Point_3>::size_type>(v))] = input_id[v];

  // 7. warnings

  if(report.triangulated_polygons)
    report.warnings.push_back("triangulated " + plural(report.triangulated_polygons, "polygon", "polygons") +
                              " with more than 3 vertices (fan triangulation)");
  if(report.faces_with_repeated_vertex)
    report.warnings.push_back("dropped " + plural(report.faces_with_repeated_vertex, "face", "faces") +
                              " with a repeated vertex (first: face " + std::to_string(first_repeated) + ")");
  if(report.duplicate_faces)
    report.warnings.push_back("dropped " + plural(report.duplicate_faces, "duplicate face", "duplicate faces") +
                              " (first: face " + std::to_string(first_duplicate) + ", same vertices as face " +
                              std::to_string(first_duplicate_of) + ")");
  if(report.zero_area_faces)
    report.warnings.push_back(zero_area_warning(report.zero_area_faces, first_zero_area));
  if(report.unused_vertices)
    report.warnings.push_back("dropped " + plural(report.unused_vertices, "vertex", "vertices") +
                              " used by no face (first: vertex " + std::to_string(first_unused) +
                              "); \"v:input_id\" gives the file id of each mesh vertex");
  if(report.reoriented)
    report.warnings.push_back("flipped " + plural(flipped, "face", "faces") + " to orient the surface consistently");
  if(!log.non_manifold_edges.empty())
    report.warnings.push_back("split " + plural(log.non_manifold_edges.size(), "non-manifold edge", "non-manifold edges") +
                              " (edges with more than 2 faces)");
  if(!report.orientable)
    report.warnings.push_back("the surface is not orientable: cut open along " + plural(cut_edges, "edge", "edges") +
                              "; the Reeb graph is that of the cut surface");
  if(report.split_non_manifold_vertices)
    report.warnings.push_back("made " + plural(report.split_non_manifold_vertices, "vertex copy", "vertex copies") +
                              " at " + plural(log.non_manifold_vertices, "vertex", "vertices") +
                              " to make the surface manifold; copies keep the file id in \"v:input_id\"");
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_REPAIR_SOUP_H
