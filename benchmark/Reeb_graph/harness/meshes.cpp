// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "meshes.h"

#include "format.h"

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace bench {

Mesh make_torus(std::size_t target_n)
{
  const double pi = 3.14159265358979323846;
  const double R = 1.0, r = 0.35;
  const std::size_t a = std::max<std::size_t>(8, std::size_t(std::lround(std::sqrt(double(target_n) * R / r))));
  const std::size_t b = std::max<std::size_t>(4, std::size_t(std::lround(double(target_n) / double(a))));
  Mesh m;
  m.reserve(a * b, 3 * a * b, 2 * a * b);
  for(std::size_t i = 0; i < a; ++i)
    for(std::size_t j = 0; j < b; ++j) {
      const double u = 2 * pi * double(i) / double(a), v = 2 * pi * double(j) / double(b);
      const double rr = r * (1 + 0.2 * std::sin(3 * u));
      m.add_vertex(Point((R + rr * std::cos(v)) * std::cos(u), (R + rr * std::cos(v)) * std::sin(u), rr * std::sin(v)));
    }
  auto id = [&](std::size_t i, std::size_t j) { return Vertex(Mesh::size_type((i % a) * b + (j % b))); };
  for(std::size_t i = 0; i < a; ++i)
    for(std::size_t j = 0; j < b; ++j) {
      // Corners in this rotation, the face's halfedge makes a depth-first traversal of the faces
      // (PMP::connected_components) walk along the rows, in memory order: the yardstick runs in
      // its fast layout (about 10x faster at 300k vertices than the other rotation).
      if(m.add_face(id(i + 1, j + 1), id(i, j), id(i + 1, j)) == Mesh::null_face() ||
         m.add_face(id(i, j + 1), id(i, j), id(i + 1, j + 1)) == Mesh::null_face())
        throw std::logic_error("torus generator: non-manifold face");
    }
  return m;
}

bool load_mesh(const std::string& path, Mesh& m, std::string& why)
{
  m.clear();
  try {
    if(!CGAL::IO::read_polygon_mesh(path, m)) { why = "read_polygon_mesh failed"; return false; }
  } catch(const std::exception& e) { why = one_line(e.what()); return false; }
  if(num_faces(m) == 0) { why = "no faces"; return false; }
  if(m.has_garbage()) m.collect_garbage();
  return true;
}

void loop_subdivide_once(Mesh& m)
{
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  if(m.has_garbage()) m.collect_garbage();
}

Named_mesh shared_mesh(const std::string& data_dir, const std::string& stem)
{
  const std::string file = (std::filesystem::path(data_dir) / (stem + ".off")).string();
  return {stem, [file](Mesh& m, std::string& why) { return load_mesh(file, m, why); }};
}

Named_mesh generated_torus(std::size_t n)
{
  return {"torus-" + fmt_n(n), [n](Mesh& m, std::string&) { m = make_torus(n); return true; }};
}

Named_mesh subdivided_genus2(const std::string& bundled_mesh)
{
  const std::string file = bundled_mesh;
  return {"genus2-loop1", [file](Mesh& m, std::string& why) {
            if(!load_mesh(file, m, why)) return false;
            loop_subdivide_once(m);
            return true;
          }};
}

} // namespace bench
