// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NumPy arrays in and out (see mesh_arrays.h).

#include "mesh_arrays.h"

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace reeb_graph_python {
namespace {

[[noreturn]] void fail(const std::string& what) { throw CGAL::Reeb_graph_error(what); }

std::string shape_of(const py::array& a)
{
  std::ostringstream os;
  os << "(";
  for(py::ssize_t d = 0; d < a.ndim(); ++d) os << (d ? ", " : "") << a.shape(d);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

std::string dtype_of(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// numpy.asarray(object): lists and other array-likes are accepted like arrays.
py::array as_numpy(const py::handle& object, const char* name)
{
  try {
    return py::module_::import("numpy").attr("asarray")(object);
  } catch(py::error_already_set& e) {
    fail(std::string(name) + " is not an array of numbers: " + e.what());
  }
}

py::array real_array(const py::handle& object, const char* name)
{
  py::array a = as_numpy(object, name);
  const char kind = a.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u')
    fail(std::string(name) + " must hold real numbers (a float or integer dtype), not " + dtype_of(a));
  return a;
}

py::array integer_array(const py::handle& object, const char* name)
{
  py::array a = as_numpy(object, name);
  const char kind = a.dtype().kind();
  if(kind != 'i' && kind != 'u')
    fail(std::string(name) + " must hold vertex indices (an integer dtype), not " + dtype_of(a));
  return a;
}

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Double_array;
typedef py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> Index_array;

// The index i, or the error naming where it was found (e.g. "F[3, 1] = -1 is not a vertex index").
template <class Where>
std::size_t checked_index(std::int64_t i, std::size_t n, const Where& where)
{
  if(i < 0 || std::uint64_t(i) >= n) {
    std::ostringstream os;
    os << where() << " = " << i << " is not a vertex index (V has " << n << " rows)";
    fail(os.str());
  }
  return std::size_t(i);
}

} // namespace

Mesh_arrays mesh_arrays_from_numpy(const py::handle& V_object, const py::handle& F_object)
{
  Mesh_arrays arrays;
  const py::array V = real_array(V_object, "V");
  if(V.ndim() != 2 || V.shape(1) != 3)
    fail("V must have shape (n, 3), one row of x, y, z per vertex; got shape " + shape_of(V));
  const Double_array points = Double_array::ensure(V);
  const std::size_t n = std::size_t(points.shape(0));
  if(n >= std::size_t((std::numeric_limits<std::int32_t>::max)()))
    fail("V has too many rows for a Surface_mesh (" + std::to_string(n) + ")");
  arrays.points.assign(points.data(), points.data() + 3 * n);
  for(std::size_t i = 0; i < n; ++i) {
    const double* p = &arrays.points[3 * i];
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      std::ostringstream os;
      os << "V[" << i << "] = (" << p[0] << ", " << p[1] << ", " << p[2] << ") is not finite";
      fail(os.str());
    }
  }

  const py::array F = integer_array(F_object, "F");
  if(F.ndim() != 2 || F.shape(1) != 3)
    fail("F must have shape (m, 3), three vertex indices per triangle; got shape " + shape_of(F));
  const Index_array faces = Index_array::ensure(F);
  const std::size_t m = std::size_t(faces.shape(0));
  arrays.faces.resize(3 * m);
  const std::int64_t* f = faces.data();
  for(std::size_t j = 0; j < m; ++j)
    for(int k = 0; k < 3; ++k)
      arrays.faces[3 * j + k] = checked_index(f[3 * j + k], n, [j, k] {
        return "F[" + std::to_string(j) + ", " + std::to_string(k) + "]";
      });
  return arrays;
}

std::vector<double> values_from_numpy(const py::handle& object, std::size_t n, const char* name)
{
  const py::array a = real_array(object, name);
  if(a.ndim() != 1 || std::size_t(a.shape(0)) != n)
    fail(std::string(name) + " must have one value per vertex, shape (" + std::to_string(n) + ",); got shape " +
         shape_of(a));
  const Double_array values = Double_array::ensure(a);
  return std::vector<double>(values.data(), values.data() + n);
}

std::vector<std::size_t> vertex_indices_from_numpy(const py::handle& object, std::size_t n, const char* name)
{
  const py::array a = integer_array(object, name);
  if(a.ndim() > 1)
    fail(std::string(name) + " must be a vertex index or a 1-dimensional array of them; got shape " + shape_of(a));
  const Index_array indices = Index_array::ensure(a);
  std::vector<std::size_t> out(std::size_t(indices.size()));
  for(std::size_t i = 0; i < out.size(); ++i)
    out[i] = checked_index(indices.data()[i], n, [name, i] { return std::string(name) + "[" + std::to_string(i) + "]"; });
  return out;
}

Kernel::Vector_3 vector_from_numpy(const py::handle& object, const char* name)
{
  const py::array a = real_array(object, name);
  if(a.ndim() != 1 || a.shape(0) != 3)
    fail(std::string(name) + " must be three numbers (x, y, z); got shape " + shape_of(a));
  const Double_array v = Double_array::ensure(a);
  return Kernel::Vector_3(v.data()[0], v.data()[1], v.data()[2]);
}

py::array_t<double> points_to_numpy(const std::vector<Point>& points)
{
  py::array_t<double> out({py::ssize_t(points.size()), py::ssize_t(3)});
  double* p = out.mutable_data();
  for(const Point& q : points) { *p++ = q.x(); *p++ = q.y(); *p++ = q.z(); }
  return out;
}

py::array_t<double> values_to_numpy(const std::vector<double>& values)
{
  return py::array_t<double>(py::ssize_t(values.size()), values.data());
}

py::array_t<std::int64_t> indices_to_numpy(const std::vector<std::int64_t>& indices)
{
  return py::array_t<std::int64_t>(py::ssize_t(indices.size()), indices.data());
}

py::tuple mesh_to_numpy(const Mesh& mesh)
{
  if(mesh.has_garbage()) {
    Mesh compact = mesh;
    compact.collect_garbage();
    return mesh_to_numpy(compact);
  }
  std::vector<Point> points;
  points.reserve(mesh.number_of_vertices());
  for(Vertex v : mesh.vertices()) points.push_back(mesh.point(v));
  py::array_t<std::int64_t> faces({py::ssize_t(mesh.number_of_faces()), py::ssize_t(3)});
  std::int64_t* f = faces.mutable_data();
  for(auto face : mesh.faces())
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) *f++ = std::int64_t(std::size_t(v));
  return py::make_tuple(points_to_numpy(points), faces);
}

} // namespace reeb_graph_python
