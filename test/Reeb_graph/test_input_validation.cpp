// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of CGAL/Reeb_graph/IO/read_mesh.h: every bad input has its documented outcome (an
// error naming the file and the problem, or a counted repair), the result is always a valid
// manifold triangle mesh with "v:input_id" into the file's vertices, the input file is never
// modified, and nothing crashes or hangs (including on truncated and mutated files).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "test_harness.h"
#include "test_files.h"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex_index;

namespace fs = std::filesystem;

namespace {

using test_files::tmp_dir;
using test_files::write_file;
using test_files::read_bytes;

bool contains(const std::string& s, const std::string& w) { return s.find(w) != std::string::npos; }

// A snapshot of a file: bytes and modification time, to check it was not modified.
struct Snapshot
{
  bool exists = false;
  std::string bytes;
  fs::file_time_type time;
  explicit Snapshot(const std::string& path)
  {
    std::error_code ec;
    exists = fs::is_regular_file(path, ec);
    if(exists) { bytes = read_bytes(path); time = fs::last_write_time(path); }
  }
  bool same_as_now(const std::string& path) const
  {
    std::error_code ec;
    if(fs::is_regular_file(path, ec) != exists) return false;
    return !exists || (read_bytes(path) == bytes && fs::last_write_time(path) == time);
  }
};

// ----- mesh checks -----------------------------------------------------------------------

struct Topology { std::size_t components = 0, boundary_loops = 0; long chi = 0; };

Topology topology(const Mesh& m)
{
  Topology t;
  t.chi = long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
  std::vector<int> seen(m.number_of_faces(), 0);
  for(auto f : m.faces()) {
    if(seen[f]) continue;
    ++t.components;
    std::vector<Mesh::Face_index> stack(1, f);
    seen[f] = 1;
    while(!stack.empty()) {
      const auto g = stack.back(); stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
        const auto o = m.face(m.opposite(h));
        if(o != Mesh::null_face() && !seen[o]) { seen[o] = 1; stack.push_back(o); }
      }
    }
  }
  std::vector<int> visited(m.number_of_halfedges(), 0);
  for(auto h : m.halfedges()) {
    if(!m.is_border(h) || visited[h]) continue;
    ++t.boundary_loops;
    auto g = h;
    do { visited[g] = 1; g = m.next(g); } while(g != h);
  }
  return t;
}

// Checks what read_mesh_for_reeb_graph() promises about its result.
void check_result(const Mesh& m, const CGAL::Mesh_input_report& r, const std::string& ctx)
{
  CHECK_CTX(CGAL::is_valid_polygon_mesh(m), ctx);
  CHECK_CTX(CGAL::is_triangle_mesh(m), ctx);
  std::vector<Mesh::Halfedge_index> nm;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(m, std::back_inserter(nm));
  CHECK_CTX(nm.empty(), ctx);
  // is_non_manifold_vertex() is linear in the mesh size: vertex by vertex on small meshes only
  bool any_nm = false;
  if(m.number_of_vertices() <= 3000)
    for(auto v : m.vertices())
      if(CGAL::Polygon_mesh_processing::is_non_manifold_vertex(v, m)) { any_nm = true; break; }
  CHECK_CTX(!any_nm, ctx);
  CHECK_CTX(m.number_of_faces() > 0, ctx);
  bool checked = true;
  try { CGAL::check_reeb_graph_input(m); } catch(const std::exception& e) { checked = false; std::cerr << e.what() << "\n"; }
  CHECK_CTX(checked, ctx);
  auto ids = m.property_map<Vertex_index, std::size_t>("v:input_id");
  CHECK_CTX(ids.second, ctx);
  if(!ids.second) return;
  bool in_range = true, copies_ok = true;
  std::vector<int> used(r.file_vertices, 0);
  const std::size_t originals = r.file_vertices - r.unused_vertices;
  std::size_t previous = 0;
  for(auto v : m.vertices()) {
    const std::size_t id = ids.first[v];
    if(id >= r.file_vertices) { in_range = false; continue; }
    if(std::size_t(v) < originals) {
      if(used[id]++) copies_ok = false;                        // each file vertex once...
      if(std::size_t(v) > 0 && id <= previous) copies_ok = false;  // ...in file order
      previous = id;
    } else if(!used[id]) {
      copies_ok = false;                                        // a copy of a vertex that is not there
    }
  }
  CHECK_CTX(in_range, ctx);
  CHECK_CTX(copies_ok, ctx);
  CHECK_CTX(m.number_of_vertices() == originals + r.split_non_manifold_vertices, ctx);
  CHECK_CTX(r.warnings.size() <= 9, ctx);
  for(const std::string& w : r.warnings) CHECK_CTX(!contains(w, "\n") && !w.empty(), ctx);
}

// Reads a file that must be accepted; checks the result and that the file is unchanged.
CGAL::Mesh_input_report expect_ok(const std::string& path, Mesh& m)
{
  const Snapshot before(path);
  CGAL::Mesh_input_report r;
  bool ok = true;
  try { r = CGAL::read_mesh_for_reeb_graph(path, m); }
  catch(const std::exception& e) { ok = false; std::cerr << "unexpected error: " << e.what() << "\n"; }
  CHECK_CTX(ok, path);
  if(ok) check_result(m, r, path);
  CHECK_CTX(before.same_as_now(path), path);
  return r;
}

CGAL::Mesh_input_report expect_ok(const std::string& path) { Mesh m; return expect_ok(path, m); }

// Reads a file that must be rejected with a Reeb_graph_error "<path>: ..." on one line
// containing all the words; checks the file is unchanged and the time spent is small.
std::string expect_error(const std::string& path, const std::vector<std::string>& words, double max_seconds = 10)
{
  const Snapshot before(path);
  std::string message;
  bool thrown = false, other = false;
  const auto t0 = std::chrono::steady_clock::now();
  try { Mesh m; CGAL::read_mesh_for_reeb_graph(path, m); }
  catch(const CGAL::Reeb_graph_error& e) { thrown = true; message = e.what(); }
  catch(const std::exception& e) { other = true; message = e.what(); }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string ctx = path + " -> \"" + message + "\"";
  CHECK_CTX(thrown, ctx);
  CHECK_CTX(!other, ctx);
  CHECK_CTX(message.rfind(path + ": ", 0) == 0, ctx);
  CHECK_CTX(!contains(message, "\n"), ctx);
  for(const std::string& w : words) CHECK_CTX(contains(message, w), ctx + " lacks '" + w + "'");
  CHECK_CTX(s < max_seconds, ctx + " took " + std::to_string(s) + " s");
  CHECK_CTX(before.same_as_now(path), ctx);
  return message;
}

std::size_t warnings_with(const CGAL::Mesh_input_report& r, const std::string& word)
{
  std::size_t n = 0;
  for(const std::string& w : r.warnings) if(contains(w, word)) ++n;
  return n;
}

// ----- small files ------------------------------------------------------------------------

const char* const tetra_off =
  "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
const char* const tetra_obj =
  "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

std::string ply_header(const std::string& format, std::size_t nv, std::size_t nf,
                       const std::string& coord = "float", const std::string& list = "list uchar int")
{
  return "ply\nformat " + format + " 1.0\ncomment test\nelement vertex " + std::to_string(nv) +
         "\nproperty " + coord + " x\nproperty " + coord + " y\nproperty " + coord + " z\nelement face " +
         std::to_string(nf) + "\nproperty " + list + " vertex_indices\nend_header\n";
}

const std::string tetra_ply_ascii = ply_header("ascii", 4, 4) +
  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

template <class T> void put_le(std::string& s, T v)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  if(first != 1) std::reverse(b, b + sizeof(T));
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}
template <class T> void put_be(std::string& s, T v)
{
  std::string le;
  put_le(le, v);
  s.append(le.rbegin(), le.rend());
}

const std::vector<std::array<float, 3> > tetra_points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
const std::vector<std::array<int, 3> > tetra_faces = {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{0, 3, 2}}};

std::string tetra_ply_binary(bool little, float nan_at_vertex2 = 0, unsigned char first_count = 3)
{
  std::string s = ply_header(little ? "binary_little_endian" : "binary_big_endian", 4, 4);
  for(std::size_t i = 0; i < tetra_points.size(); ++i)
    for(int c = 0; c < 3; ++c) {
      const float v = (i == 2 && c == 1 && nan_at_vertex2 != 0) ? nan_at_vertex2 : tetra_points[i][c];
      little ? put_le(s, v) : put_be(s, v);
    }
  for(std::size_t f = 0; f < tetra_faces.size(); ++f) {
    s += char(f == 0 ? first_count : 3);
    for(int c = 0; c < 3; ++c) little ? put_le(s, std::int32_t(tetra_faces[f][c])) : put_be(s, std::int32_t(tetra_faces[f][c]));
  }
  return s;
}

std::string tetra_off_binary()
{
  std::string s = "OFF BINARY\n";
  put_be(s, std::int32_t(4)); put_be(s, std::int32_t(4)); put_be(s, std::int32_t(0));
  for(const auto& p : tetra_points) for(float c : p) put_be(s, c);
  for(const auto& f : tetra_faces) {
    put_be(s, std::int32_t(3));
    for(int c : f) put_be(s, std::int32_t(c));
    put_be(s, std::int32_t(0));
  }
  return s;
}

// An OFF text from points and faces.
std::string off_text(const std::vector<std::array<double, 3> >& pts, const std::vector<std::vector<int> >& faces)
{
  std::ostringstream s;
  s << "OFF\n" << pts.size() << " " << faces.size() << " 0\n";
  for(const auto& p : pts) s << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& f : faces) { s << f.size(); for(int i : f) s << " " << i; s << "\n"; }
  return s.str();
}

const std::vector<std::array<double, 3> > cube_points = {
  {{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{1, 0, 1}}, {{1, 1, 1}}, {{0, 1, 1}}};
const std::vector<std::vector<int> > cube_quads = {
  {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

} // namespace

// ===== errors =================================================================================

TEST_CASE("missing file, directory, extension")
{
  const std::string missing = (tmp_dir() / "does_not_exist.off").string();
  expect_error(missing, {"cannot open", "no such file"});
  CHECK(!fs::exists(missing));
  const fs::path dir = tmp_dir() / "a_directory.off";
  fs::create_directories(dir);
  expect_error(dir.string(), {"not a regular file"});
  expect_error(write_file("mesh.stl", tetra_off), {"unsupported file extension", ".stl"});
  expect_error(write_file("mesh_without_extension", tetra_off), {"unsupported file extension"});
  // the extension's letter case does not matter
  const CGAL::Mesh_input_report r = expect_ok(write_file("UPPER.OFF", tetra_off));
  CHECK_EQUAL(r.file_faces, std::size_t(4));
}

TEST_CASE("empty files")
{
  for(const char* ext : {"off", "obj", "ply"}) {
    expect_error(write_file(std::string("empty.") + ext, ""), {"empty"});
    expect_error(write_file(std::string("blank.") + ext, " \n\n\t\r\n"), {"empty"});
  }
  expect_error(write_file("comments_only.off", "# nothing\n# here\n"), {"empty", "no OFF header"});
  expect_error(write_file("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), {"no faces"});
  expect_error(write_file("no_vertices.off", "OFF\n0 0 0\n"), {"no vertices"});
  expect_error(write_file("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), {"no faces"});
  expect_error(write_file("no_vertices.obj", "# only a comment\ng group\n"), {"no vertices"});
  expect_error(write_file("no_faces.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                           "property float y\nproperty float z\nend_header\n0 0 0\n"), {"no faces"});
  expect_error(write_file("tristrips.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                            "property float y\nproperty float z\nelement tristrips 1\n"
                                            "property list int int vertex_indices\nend_header\n"
                                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"no faces", "tristrips"});
}

TEST_CASE("truncated files")
{
  expect_error(write_file("trunc_vertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), {"truncated", "3 vertices", "ends after 2"});
  expect_error(write_file("trunc_faces.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n"), {"truncated", "4 faces"});
  expect_error(write_file("trunc_face_line.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1"), {"line 6", "declares 3", "lists 2"});
  expect_error(write_file("trunc_header.off", "OFF\n"), {"truncated", "counts"});
  expect_error(write_file("trunc.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n"), {"truncated", "element vertex 3"});
  expect_error(write_file("trunc_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), {"truncated", "end_header"});
  const std::string bin = tetra_ply_binary(true);
  expect_error(write_file("trunc_binary.ply", bin.substr(0, bin.size() - 5)), {"truncated"});
  const std::string boff = tetra_off_binary();
  expect_error(write_file("trunc_binary.off", boff.substr(0, boff.size() - 9)), {"truncated"});
  expect_error(write_file("trunc_vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1"), {"line 3", "vertex 2", "coordinates"});
}

TEST_CASE("garbage")
{
  expect_error(write_file("text.off", "hello world\n"), {"not an OFF file", "'hello'"});
  expect_error(write_file("binary.off", std::string("\x00\x01\x02\xff garbage", 12)), {"not an OFF file"});
  expect_error(write_file("skel.off", "SKEL\n1 0\n0 0 0\n"), {"SKEL"});
  expect_error(write_file("ndim.off", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"n-dimensional"});
  expect_error(write_file("text.obj", "hello world\n"), {"line 1", "not an OBJ statement", "'hello'"});
  expect_error(write_file("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"), {"line 3", "'l'"});
  expect_error(write_file("text.ply", "hello world\n"), {"not a PLY file"});
  expect_error(write_file("format.ply", "ply\nformat utf8 1.0\n"), {"line 2", "format"});
  expect_error(write_file("keyword.ply", "ply\nformat ascii 1.0\nelement vertex 1\nbogus line\nend_header\n"),
               {"line 4", "unknown PLY header keyword"});
  expect_error(write_file("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty int128 x\nend_header\n"),
               {"line 4", "unsupported"});
  expect_error(write_file("word_coordinate.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"),
               {"line 4", "vertex 1", "'zero' is not a number"});
  expect_error(write_file("word_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"), {"line 4", "'x'"});
  expect_error(write_file("word_value.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n"),
               {"line 13", "'one'", "not a number"});
  expect_error(write_file("fraction_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0.5 1 2\n"), {"line 6", "'0.5'"});
  expect_error(write_file("tabs.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf\t1\t2\t3\n"), {"line 4", "tab"});
  expect_error(write_file("two_gon.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), {"line 6", "2 vertices", "at least 3"});
  expect_error(write_file("two_gon.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), {"line 3", "at least 3"});
  expect_error(write_file("two_gon.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), {"at least 3"});
  expect_error(write_file("one_line.off", "OFF 3 1 0 0 0 0 1 0 0 0 1 0 3 0 1 2\n"), {"line 1", "header"});
}

TEST_CASE("wrong counts in the header")
{
  // more vertices declared than present: the face line is read as a vertex, then the file ends
  expect_error(write_file("more_vertices.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"truncated", "header"});
  // fewer vertices declared: a vertex line is read as a face
  expect_error(write_file("fewer_vertices.off", "OFF\n2 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"line 5", "header"});
  expect_error(write_file("more_faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"truncated", "2 faces", "header"});
  expect_error(write_file("fewer_faces.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"),
               {"line 10", "unexpected data", "wrong counts in the header"});
  expect_error(write_file("counts_missing_edges.off", "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"header"});
  expect_error(write_file("negative_count.off", "OFF\n-3 1 0\n"), {"'-3'", "count"});
  expect_error(write_file("more_vertices.ply", ply_header("ascii", 5, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
               {"truncated", "header"});
  expect_error(write_file("fewer_faces.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n"),
               {"unexpected data", "wrong counts in the header"});
  std::string bin = tetra_ply_binary(true);
  expect_error(write_file("extra_bytes.ply", bin + "garbage"), {"unexpected data", "header"});
}

TEST_CASE("huge counts: no allocation from the file, no hang")
{
  // CGAL's OFF reader resizes to the header counts and to the count of each face line; its
  // PLY reader resizes to each list count and loops over it even at the end of the file.
  expect_error(write_file("huge_vertices.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"truncated"}, 5);
  expect_error(write_file("huge_faces.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"truncated"}, 5);
  expect_error(write_file("huge_face_size.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"), {"declares"}, 5);
  expect_error(write_file("overflow_count.off", "OFF\n99999999999999999999 1 0\n"), {"count"}, 5);
  expect_error(write_file("huge_vertices.ply", ply_header("ascii", 3000000000u, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
               {"truncated"}, 5);
  expect_error(write_file("huge_list.ply", ply_header("ascii", 3, 1, "float", "list uint int") +
                                           "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"), {"truncated", "4000000000"}, 5);
  expect_error(write_file("huge_list_binary.ply", tetra_ply_binary(true, 0, 250)), {"truncated", "250"}, 5);
  std::string boff = tetra_off_binary();
  boff[11] = '\x7f';   // vertex count 0x7f000004
  expect_error(write_file("huge_binary.off", boff), {"truncated"}, 5);
}

TEST_CASE("vertex indices out of range")
{
  expect_error(write_file("index_too_big.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
               {"line 6", "face 0", "vertex 3", "out of range [0, 3)"});
  expect_error(write_file("index_negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"), {"vertex -1", "out of range"});
  // CGAL's OBJ reader accepts index n+1 (its check is off by one) and 0 (read as relative)
  expect_error(write_file("index_too_big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
               {"line 4", "vertex 4", "out of range", "3 vertices"});
  expect_error(write_file("index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"), {"line 4", "start at 1"});
  expect_error(write_file("index_relative.obj", "v 0 0 0\nf -1 -2 -3\nv 1 0 0\nv 0 1 0\n"), {"line 2", "relative", "out of range"});
  CHECK_EQUAL(expect_ok(write_file("index_relative_ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n")).file_faces, std::size_t(1));
  // CGAL's PLY reader accepts any index, a negative one wraps around
  expect_error(write_file("index_too_big.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
               {"line 14", "vertex 7", "out of range"});
  expect_error(write_file("index_negative.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"),
               {"vertex -1", "out of range"});
  std::string bin = tetra_ply_binary(true);
  bin[bin.size() - 1] = '\x01';   // last index 2 -> 0x01000002
  expect_error(write_file("index_binary.ply", bin), {"face 3", "out of range"});
  std::string boff = tetra_off_binary();
  boff[boff.size() - 5] = '\x09';  // last index of the last face
  expect_error(write_file("index_binary.off", boff), {"face 3", "vertex 9", "out of range"});
}

TEST_CASE("NaN and infinite coordinates")
{
  expect_error(write_file("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n"), {"line 5", "vertex 2", "non-finite", "'nan'"});
  expect_error(write_file("inf.off", "OFF\n3 1 0\n0 0 0\n-inf 0 0\n0 1 0\n3 0 1 2\n"), {"vertex 1", "non-finite"});
  expect_error(write_file("overflow.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 1e999\n3 0 1 2\n"), {"vertex 2", "non-finite", "1e999"});
  expect_error(write_file("w_zero.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 0\n3 0 1 2\n"), {"vertex 2", "w = 0"});
  expect_error(write_file("nan.obj", "v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n"), {"line 2", "vertex 1", "non-finite"});
  expect_error(write_file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 Infinity\nf 1 2 3\n"), {"vertex 2", "non-finite"});
  expect_error(write_file("nan.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n"),
               {"line 13", "vertex 2", "non-finite"});
  expect_error(write_file("nan_binary.ply", tetra_ply_binary(true, std::numeric_limits<float>::quiet_NaN())),
               {"vertex 2", "non-finite"});
  expect_error(write_file("inf_binary.ply", tetra_ply_binary(false, std::numeric_limits<float>::infinity())),
               {"vertex 2", "non-finite"});
  // underflow is not an error
  CHECK_EQUAL(expect_ok(write_file("underflow.off", "OFF\n3 1 0\n0 0 1e-400\n1 0 0\n0 1 0\n3 0 1 2\n")).file_vertices,
              std::size_t(3));
}

TEST_CASE("PLY variants CGAL's reader cannot take")
{
  // CGAL 5.5 dereferences a null pointer (segfault in Release) on integer coordinates
  expect_error(write_file("int_coordinates.ply", ply_header("ascii", 3, 1, "int") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
               {"'x'", "float or double"});
  // without z CGAL silently reads z = 0
  expect_error(write_file("no_z.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                       "0 0\n1 0\n0 1\n3 0 1 2\n"), {"no 'z'"});
  expect_error(write_file("short_indices.ply", ply_header("ascii", 3, 1, "float", "list uchar short") +
                                               "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), {"vertex_indices", "int or uint"});
  // other elements and properties are skipped; uint indices and double coordinates are fine
  const std::string extra = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                            "property double z\nproperty uchar red\nelement face 1\nproperty list uchar uint vertex_indices\n"
                            "property float quality\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                            "end_header\n0 0 0 255\n1 0 0 0\n0 1 0 7\n3 0 1 2 0.5\n0 1\n";
  CHECK_EQUAL(expect_ok(write_file("extra_properties.ply", extra)).file_faces, std::size_t(1));
}

// ===== accepted files and repairs ===============================================================

TEST_CASE("clean files in every format")
{
  std::string crlf;
  for(const char* c = tetra_off; *c; ++c) { if(*c == '\n') crlf += '\r'; crlf += *c; }
  const std::string commented =
    "# a comment\nOFF # the header\n4 4 0\n\n# vertices\n0 0 0\n1 0 0 # inline\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3 255 0 0\n3 1 2 3\n3 0 3 2\n";
  const std::vector<std::pair<std::string, std::string> > files = {
    {"tetra.off", tetra_off}, {"tetra_crlf.off", crlf}, {"tetra_commented.off", commented},
    {"tetra.obj", tetra_obj}, {"tetra_refs.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\n"
                                                 "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf 2/1 3/1 4/1\nf -4 -1 -2\n"},
    {"tetra_ascii.ply", tetra_ply_ascii}, {"tetra_le.ply", tetra_ply_binary(true)},
    {"tetra_be.ply", tetra_ply_binary(false)}, {"tetra_binary.off", tetra_off_binary()}};
  for(const auto& f : files) {
    Mesh m;
    const CGAL::Mesh_input_report r = expect_ok(write_file(f.first, f.second), m);
    CHECK_CTX(r.warnings.empty(), f.first);
    CHECK_CTX(r.file_vertices == 4 && r.file_faces == 4 && r.orientable && !r.reoriented, f.first);
    CHECK_CTX(m.number_of_vertices() == 4 && m.number_of_faces() == 4, f.first);
    const auto ids = m.property_map<Vertex_index, std::size_t>("v:input_id").first;
    bool identity = true, same_points = true;
    for(auto v : m.vertices()) {
      if(ids[v] != std::size_t(v)) identity = false;
      const auto& p = tetra_points[std::size_t(v)];
      if(m.point(v) != Point(p[0], p[1], p[2])) same_points = false;
    }
    CHECK_CTX(identity, f.first);
    CHECK_CTX(same_points, f.first);
    // the file's orientation is kept: face (0 2 1) is there as such
    const auto h = m.halfedge(Vertex_index(0), Vertex_index(2));
    CHECK_CTX(h != Mesh::null_halfedge() && !m.is_border(h) && m.target(m.next(h)) == Vertex_index(1), f.first);
    CHECK_CTX(topology(m).boundary_loops == 0, f.first);
  }
}

TEST_CASE("reading twice into the same mesh")
{
  Mesh m;
  expect_ok(write_file("first.off", off_text(cube_points, cube_quads)), m);
  auto extra = m.add_property_map<Vertex_index, int>("v:user", 1).first;
  (void)extra;
  expect_ok(write_file("second.off", tetra_off), m);
  CHECK_EQUAL(m.number_of_vertices(), std::size_t(4));
  const bool user_map_left = m.property_map<Vertex_index, int>("v:user").second;
  CHECK(!user_map_left);
}

TEST_CASE("non-triangle faces are triangulated")
{
  Mesh m;
  CGAL::Mesh_input_report r = expect_ok(write_file("cube_quads.off", off_text(cube_points, cube_quads)), m);
  CHECK_EQUAL(r.triangulated_polygons, std::size_t(6));
  CHECK_EQUAL(warnings_with(r, "triangulated 6 polygons"), std::size_t(1));
  CHECK_EQUAL(r.warnings.size(), std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(12));
  CHECK_EQUAL(topology(m).chi, 2L);
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(0));

  r = expect_ok(write_file("pentagon.obj", "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nf 1 2 3 4 5\n"), m);
  CHECK_EQUAL(r.triangulated_polygons, std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(3));
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(1));

  // the fan avoids a diagonal that is already an edge: a quad closed by two triangles that
  // share its diagonal 0-2 (a pillow); the fan from corner 0 would duplicate both triangles,
  // the fan from corner 1 makes a tetrahedron
  r = expect_ok(write_file("pillow.off",
                           "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 2 1 0\n3 0 3 2\n"), m);
  CHECK_EQUAL(r.triangulated_polygons, std::size_t(1));
  CHECK_EQUAL(r.duplicate_faces, std::size_t(0));
  CHECK_EQUAL(r.split_non_manifold_vertices, std::size_t(0));
  CHECK_EQUAL(r.warnings.size(), std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(4));
  CHECK(m.halfedge(Vertex_index(1), Vertex_index(3)) != Mesh::null_halfedge());
  CHECK_EQUAL(topology(m).chi, 2L);
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(0));

  r = expect_ok(write_file("quads.ply", ply_header("ascii", 4, 1) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), m);
  CHECK_EQUAL(r.triangulated_polygons, std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(2));
}

TEST_CASE("faces with a repeated vertex are dropped")
{
  Mesh m;
  const std::string off = "OFF\n5 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n3 0 2 1\n3 0 1 3\n3 3 3 4\n3 1 2 3\n4 0 1 4 1\n3 0 3 2\n";
  const CGAL::Mesh_input_report r = expect_ok(write_file("repeated.off", off), m);
  CHECK_EQUAL(r.faces_with_repeated_vertex, std::size_t(2));
  CHECK_EQUAL(warnings_with(r, "dropped 2 faces with a repeated vertex (first: face 2)"), std::size_t(1));
  CHECK_EQUAL(r.unused_vertices, std::size_t(1));   // vertex 4 is only in the dropped faces
  CHECK_EQUAL(m.number_of_faces(), std::size_t(4));
  CHECK_EQUAL(m.number_of_vertices(), std::size_t(4));
  expect_error(write_file("only_repeated.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 1 2 2\n"),
               {"no usable face", "2 faces dropped", "2 with a repeated vertex"});
}

TEST_CASE("duplicate faces are dropped")
{
  Mesh m;
  // face 4 repeats face 0, face 5 is face 1 reversed
  const std::string off = std::string(tetra_off).replace(4, 3, "4 6") + "3 2 1 0\n3 3 1 0\n";
  const CGAL::Mesh_input_report r = expect_ok(write_file("duplicates.off", off), m);
  CHECK_EQUAL(r.duplicate_faces, std::size_t(2));
  CHECK_EQUAL(warnings_with(r, "dropped 2 duplicate faces (first: face 4, same vertices as face 0)"), std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(4));
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(0));
  CHECK_EQUAL(r.split_non_manifold_vertices, std::size_t(0));
}

TEST_CASE("zero-area faces are kept")
{
  Mesh m;
  // a flat square with a collinear triangle (0 4 1) along its bottom edge
  const std::string off = "OFF\n5 3 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 0 0\n3 0 4 1\n3 4 2 3\n3 4 1 2\n";
  const CGAL::Mesh_input_report r = expect_ok(write_file("zero_area.off", off), m);
  CHECK_EQUAL(r.zero_area_faces, std::size_t(1));
  CHECK_EQUAL(warnings_with(r, "kept 1 zero-area face (first: face 0)"), std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(3));
  // coincident points make zero-area faces too
  const CGAL::Mesh_input_report r2 = expect_ok(write_file("coincident.off",
    "OFF\n4 2 0\n0 0 0\n1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"), m);
  CHECK_EQUAL(r2.zero_area_faces, std::size_t(1));
}

TEST_CASE("unused vertices are dropped, input ids kept")
{
  Mesh m;
  const std::string off = "OFF\n6 4 0\n0 0 0\n9 9 9\n1 0 0\n0 1 0\n8 8 8\n0 0 1\n3 0 3 2\n3 0 2 5\n3 2 3 5\n3 0 5 3\n";
  const CGAL::Mesh_input_report r = expect_ok(write_file("unused.off", off), m);
  CHECK_EQUAL(r.unused_vertices, std::size_t(2));
  CHECK_EQUAL(warnings_with(r, "dropped 2 vertices used by no face (first: vertex 1)"), std::size_t(1));
  CHECK_EQUAL(m.number_of_vertices(), std::size_t(4));
  const auto ids = m.property_map<Vertex_index, std::size_t>("v:input_id").first;
  const std::size_t expected[] = {0, 2, 3, 5};
  for(std::size_t i = 0; i < 4; ++i) {
    CHECK_EQUAL(ids[Vertex_index(Mesh::size_type(i))], expected[i]);
    const auto& p = tetra_points[i];
    CHECK(m.point(Vertex_index(Mesh::size_type(i))) == Point(p[0], p[1], p[2]));
  }
}

TEST_CASE("non-manifold vertex is split")
{
  Mesh m;
  // two tetrahedra sharing vertex 0 only
  const std::string off =
    "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 5\n3 0 6 4\n3 4 6 5\n3 0 5 6\n";
  const CGAL::Mesh_input_report r = expect_ok(write_file("pinched.off", off), m);
  CHECK_EQUAL(r.split_non_manifold_vertices, std::size_t(1));
  CHECK_EQUAL(warnings_with(r, "made 1 vertex copy at 1 vertex"), std::size_t(1));
  CHECK_EQUAL(m.number_of_vertices(), std::size_t(8));
  const auto ids = m.property_map<Vertex_index, std::size_t>("v:input_id").first;
  CHECK_EQUAL(ids[Vertex_index(7)], std::size_t(0));
  CHECK(m.point(Vertex_index(7)) == m.point(Vertex_index(0)));
  const Topology t = topology(m);
  CHECK_EQUAL(t.components, std::size_t(2));
  CHECK_EQUAL(t.boundary_loops, std::size_t(0));
  CHECK_EQUAL(t.chi, 4L);
}

TEST_CASE("non-manifold edge is split")
{
  Mesh m;
  // three triangles on the edge 0-1 (a book with three pages)
  const std::string off = "OFF\n5 3 0\n0 0 0\n0 0 1\n1 0 0\n-1 1 0\n-1 -1 0\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const CGAL::Mesh_input_report r = expect_ok(write_file("book.off", off), m);
  CHECK_EQUAL(warnings_with(r, "split 1 non-manifold edge"), std::size_t(1));
  CHECK(r.split_non_manifold_vertices >= 2);
  CHECK_EQUAL(m.number_of_faces(), std::size_t(3));
  const auto ids = m.property_map<Vertex_index, std::size_t>("v:input_id").first;
  std::size_t copies_of_edge = 0;
  for(auto v : m.vertices()) if(std::size_t(v) >= 5 && ids[v] <= 1) ++copies_of_edge;
  CHECK_EQUAL(copies_of_edge, r.split_non_manifold_vertices);
}

TEST_CASE("inconsistent orientation is repaired")
{
  Mesh m;
  std::string off = tetra_off;
  off.replace(off.find("3 1 2 3"), 7, "3 3 2 1");   // face 2 flipped
  const CGAL::Mesh_input_report r = expect_ok(write_file("flipped.off", off), m);
  CHECK(r.reoriented);
  CHECK(r.orientable);
  CHECK_EQUAL(warnings_with(r, "flipped 1 face"), std::size_t(1));   // the minority is flipped
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(0));
  const auto h = m.halfedge(Vertex_index(0), Vertex_index(2));
  CHECK(h != Mesh::null_halfedge() && !m.is_border(h) && m.target(m.next(h)) == Vertex_index(1));
}

TEST_CASE("non-orientable surface is cut open")
{
  // a Moebius strip: a ring of 12 quads whose last one is glued with a half twist
  const int n = 12;
  std::vector<std::array<double, 3> > pts;
  for(int i = 0; i < n; ++i) {
    const double a = 2 * CGAL_PI * i / n, w = 0.3 * std::cos(a / 2), h = 0.3 * std::sin(a / 2);
    pts.push_back({{(2 + w) * std::cos(a), (2 + w) * std::sin(a), h}});
    pts.push_back({{(2 - w) * std::cos(a), (2 - w) * std::sin(a), -h}});
  }
  std::vector<std::vector<int> > faces;
  for(int i = 0; i < n; ++i) {
    const int t0 = 2 * i, b0 = 2 * i + 1;
    const int t1 = (i + 1 < n) ? 2 * (i + 1) : 1, b1 = (i + 1 < n) ? 2 * (i + 1) + 1 : 0;
    faces.push_back({t0, b0, b1});
    faces.push_back({t0, b1, t1});
  }
  Mesh m;
  const CGAL::Mesh_input_report r = expect_ok(write_file("moebius.off", off_text(pts, faces)), m);
  CHECK(!r.orientable);
  CHECK_EQUAL(warnings_with(r, "not orientable"), std::size_t(1));
  CHECK(r.split_non_manifold_vertices >= 2);
  const Topology t = topology(m);   // the cut strip is a disk
  CHECK_EQUAL(t.components, std::size_t(1));
  CHECK_EQUAL(t.boundary_loops, std::size_t(1));
  CHECK_EQUAL(t.chi, 1L);
}

// ===== mutated files: never a crash, a hang or another exception ================================

TEST_CASE("truncated and mutated files")
{
  const std::vector<std::pair<std::string, std::string> > bases = {
    {"off", tetra_off}, {"obj", tetra_obj}, {"ply", tetra_ply_ascii}, {"ply", tetra_ply_binary(true)},
    {"ply", tetra_ply_binary(false)}, {"off", tetra_off_binary()}, {"off", off_text(cube_points, cube_quads)}};
  std::mt19937 rng(12345);
  std::size_t accepted = 0, rejected = 0, bad = 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t counter = 0;
  auto attempt = [&](const std::string& ext, const std::string& bytes) {
    // a new name each time: rewriting a truncated file makes ext4 flush it to disk
    const std::string path = write_file("mutant_" + std::to_string(counter++) + "." + ext, bytes);
    struct Remove { std::string p; ~Remove() { std::error_code ec; fs::remove(p, ec); } } remove_after{path};
    try {
      Mesh m;
      const CGAL::Mesh_input_report r = CGAL::read_mesh_for_reeb_graph(path, m);
      ++accepted;
      const bool has_ids = m.property_map<Vertex_index, std::size_t>("v:input_id").second;
      if(!CGAL::is_valid_polygon_mesh(m) || !CGAL::is_triangle_mesh(m) || !has_ids ||
         m.number_of_vertices() != r.file_vertices - r.unused_vertices + r.split_non_manifold_vertices) {
        ++bad; std::cerr << "invalid result for a mutant of " << ext << "\n";
      }
    } catch(const CGAL::Reeb_graph_error& e) {
      ++rejected;
      const std::string msg = e.what();
      if(msg.rfind(path + ": ", 0) != 0 || contains(msg, "\n")) { ++bad; std::cerr << "bad message: " << msg << "\n"; }
    } catch(const std::exception& e) {
      ++bad; std::cerr << "other exception: " << e.what() << "\n";
    }
    if(read_bytes(path) != bytes) { ++bad; std::cerr << "file modified\n"; }
  };
  const char specials[] = {'0', '9', '-', '.', ' ', '\n', '#', 'e', '\0', '\xff', '/', '3'};
  for(const auto& b : bases) {
    for(std::size_t len = 0; len < b.second.size(); ++len) attempt(b.first, b.second.substr(0, len));
    for(int k = 0; k < 1000; ++k) {
      std::string s = b.second;
      const int changes = 1 + int(rng() % 3);
      for(int c = 0; c < changes; ++c) {
        const std::size_t pos = rng() % s.size();
        switch(rng() % 4) {
          case 0: s[pos] = specials[rng() % sizeof(specials)]; break;
          case 1: s[pos] = char(rng() % 256); break;
          case 2: s.insert(pos, 1, specials[rng() % sizeof(specials)]); break;
          default: if(s.size() > 1) s.erase(pos, 1); break;
        }
      }
      attempt(b.first, s);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "  mutants: " << accepted << " accepted, " << rejected << " rejected, " << bad << " bad, "
            << seconds << " s" << std::endl;
  CHECK_EQUAL(bad, std::size_t(0));
  CHECK(rejected > 0 && accepted > 0);
  CHECK(seconds < 120);
}

// ===== scalars ================================================================================

namespace {
std::string expect_scalars_error(const std::string& path, std::size_t expected, const std::vector<std::string>& words)
{
  const Snapshot before(path);
  std::string message;
  bool thrown = false;
  try { CGAL::read_scalars(path, expected); }
  catch(const CGAL::Reeb_graph_error& e) { thrown = true; message = e.what(); }
  const std::string ctx = path + " -> \"" + message + "\"";
  CHECK_CTX(thrown, ctx);
  CHECK_CTX(message.rfind(path + ": ", 0) == 0 && !contains(message, "\n"), ctx);
  for(const std::string& w : words) CHECK_CTX(contains(message, w), ctx + " lacks '" + w + "'");
  CHECK_CTX(before.same_as_now(path), ctx);
  return message;
}
} // namespace

TEST_CASE("scalars files")
{
  const std::string good = write_file("good.txt", "# values\n1\n\n-2.5\n  3e2  \n# more\n+4\r\n0.000001\n-0\n");
  const Snapshot before(good);
  const std::vector<double> v = CGAL::read_scalars(good, 6);
  CHECK(before.same_as_now(good));
  CHECK_EQUAL(v.size(), std::size_t(6));
  if(v.size() == 6) {
    CHECK_EQUAL(v[0], 1.0); CHECK_EQUAL(v[1], -2.5); CHECK_EQUAL(v[2], 300.0);
    CHECK_EQUAL(v[3], 4.0); CHECK_EQUAL(v[4], 0.000001); CHECK_EQUAL(v[5], 0.0);
  }
  const std::string msg = expect_scalars_error(write_file("ten.txt", "1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n"), 12, {});
  CHECK(contains(msg, ": scalars file has 10 values, the mesh has 12 vertices"));
  expect_scalars_error(write_file("more.txt", "1\n2\n3\n"), 2, {"has 3 values, the mesh has 2 vertices"});
  expect_scalars_error(write_file("empty.txt", ""), 2, {"has 0 values"});
  expect_scalars_error(write_file("garbage.txt", "1\n2\nabc\n"), 3, {"line 3", "'abc' is not a number"});
  expect_scalars_error(write_file("comma.txt", "1,5\n"), 1, {"line 1", "not a number"});
  expect_scalars_error(write_file("two.txt", "1\n2 3\n"), 2, {"line 2", "one number"});
  expect_scalars_error(write_file("nan.txt", "1\n\nNaN\n"), 2, {"line 3", "NaN"});
  expect_scalars_error(write_file("inf.txt", "inf\n"), 1, {"line 1", "infinite"});
  expect_scalars_error(write_file("minus_inf.txt", "# x\n-Infinity\n"), 1, {"line 2", "infinite"});
  expect_scalars_error(write_file("plus_inf.txt", "+inf\n"), 1, {"line 1", "infinite"});
  expect_scalars_error(write_file("overflow.txt", "1\n1e999\n"), 2, {"line 2", "infinite"});
  expect_scalars_error(write_file("hex.txt", "0x10\n"), 1, {"line 1", "not a number"});
  expect_scalars_error((tmp_dir() / "missing.txt").string(), 1, {"no such file"});
  const std::vector<double> tiny = CGAL::read_scalars(write_file("underflow.txt", "1e-400\n5e-324\n"), 2);
  CHECK_EQUAL(tiny[0], 0.0);
  CHECK(tiny[1] > 0);
}

// ===== meshes given directly ==================================================================

namespace {
std::string expect_check_error(const Mesh& m, const std::vector<std::string>& words)
{
  std::string message;
  bool thrown = false;
  try { CGAL::check_reeb_graph_input(m); }
  catch(const CGAL::Reeb_graph_error& e) { thrown = true; message = e.what(); }
  CHECK_CTX(thrown, message);
  for(const std::string& w : words) CHECK_CTX(contains(message, w), message + " lacks '" + w + "'");
  return message;
}
} // namespace

TEST_CASE("check_reeb_graph_input")
{
  Mesh m;
  expect_check_error(m, {"empty"});
  const auto a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(0, 1, 0));
  expect_check_error(m, {"no faces"});
  m.add_face(a, b, c);
  CGAL::check_reeb_graph_input(m);
  m.add_vertex(Point(5, 5, 5));   // an isolated vertex is allowed
  CGAL::check_reeb_graph_input(m);

  // a bowtie: two triangles sharing vertex 2 only
  Mesh bowtie;
  std::vector<Vertex_index> v;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 1, 0), Point(0, 2, 0), Point(1, 2, 0)})
    v.push_back(bowtie.add_vertex(p));
  bowtie.add_face(v[0], v[1], v[2]);
  bowtie.add_face(v[2], v[4], v[3]);
  CHECK(bowtie.number_of_faces() == 2);
  expect_check_error(bowtie, {"vertex 2", "non-manifold", "1 non-manifold vertex in all"});

  Mesh quads;
  std::vector<Vertex_index> q;
  for(const auto& p : cube_points) q.push_back(quads.add_vertex(Point(p[0], p[1], p[2])));
  quads.add_face(q[0], q[2], q[1]);
  quads.add_face(q[0], q[3], q[2]);
  quads.add_face(q[4], q[5], q[6], q[7]);
  expect_check_error(quads, {"not a pure triangle mesh", "face 2", "4 vertices"});

  // a mesh read from a file is accepted
  Mesh read;
  expect_ok(write_file("check.off", off_text(cube_points, cube_quads)), read);
  CGAL::check_reeb_graph_input(read);
}

// ===== the shared real meshes =================================================================

namespace {
std::map<std::string, std::pair<std::size_t, std::size_t> > manifest(const std::string& dir)
{
  std::map<std::string, std::pair<std::size_t, std::size_t> > m;
  std::ifstream in(dir + "/MANIFEST.tsv");
  std::string line;
  std::getline(in, line);
  while(std::getline(in, line)) {
    std::istringstream ss(line);
    std::string file, v, f;
    if(std::getline(ss, file, '\t') && std::getline(ss, v, '\t') && std::getline(ss, f, '\t'))
      m[file] = std::make_pair(std::size_t(std::stoul(v)), std::size_t(std::stoul(f)));
  }
  return m;
}

bool shared_available()
{
  if(test_harness::shared_mesh_dir().empty()) {
    std::cout << "  skip: no shared mesh directory (set REEB_GRAPH_SHARED_MESHES)" << std::endl;
    return false;
  }
  return true;
}

CGAL::Mesh_input_report read_shared(const std::string& file, Mesh& m)
{
  const std::string dir = test_harness::shared_mesh_dir();
  const std::string path = dir + "/" + file;
  const CGAL::Mesh_input_report r = expect_ok(path, m);
  const auto man = manifest(dir);
  const auto it = man.find(file);
  CHECK_CTX(it != man.end(), file);
  if(it != man.end()) {
    CHECK_CTX(r.file_vertices == it->second.first, file);
    CHECK_CTX(r.file_faces == it->second.second, file);
  }
  std::cout << "  " << file << ": " << m.number_of_vertices() << " vertices, " << m.number_of_faces() << " faces";
  for(const std::string& w : r.warnings) std::cout << "\n    warning: " << w;
  std::cout << std::endl;
  return r;
}
} // namespace

TEST_CASE("shared: cow (non-manifold vertex)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("cow.off", m);
  CHECK_EQUAL(r.split_non_manifold_vertices, std::size_t(1));
  CHECK_EQUAL(r.warnings.size(), std::size_t(1));
  CHECK_EQUAL(warnings_with(r, "made 1 vertex copy at 1 vertex"), std::size_t(1));
  CHECK(r.orientable && !r.reoriented);
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(0));
}

TEST_CASE("shared: kleine (non-manifold edges)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("kleine.off", m);
  CHECK_EQUAL(warnings_with(r, "split 8 non-manifold edges"), std::size_t(1));
  CHECK(r.split_non_manifold_vertices >= 8);
  CHECK_EQUAL(warnings_with(r, "vertex copies"), std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(520));
}

TEST_CASE("shared: office_chair (repeated vertices, duplicates, non-manifold)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("office_chair.off", m);
  CHECK_EQUAL(r.faces_with_repeated_vertex, std::size_t(16));
  CHECK_EQUAL(r.duplicate_faces, std::size_t(8));
  CHECK(r.zero_area_faces > 0 && r.zero_area_faces <= 24);
  CHECK_EQUAL(warnings_with(r, "non-manifold edges"), std::size_t(1));
  CHECK(r.split_non_manifold_vertices > 0);
  CHECK_EQUAL(m.number_of_faces(), std::size_t(6893 - 16 - 8));
  CHECK_EQUAL(topology(m).components >= 20, true);
}

TEST_CASE("shared: spot_bad (zero-area and flipped faces)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("spot_bad.off", m);
  CHECK_EQUAL(r.zero_area_faces, std::size_t(240));
  CHECK(r.reoriented);
  CHECK(r.orientable);
  CHECK_EQUAL(warnings_with(r, "flipped"), std::size_t(1));
  CHECK_EQUAL(r.split_non_manifold_vertices, std::size_t(0));
  const Topology t = topology(m);
  CHECK_EQUAL(t.boundary_loops, std::size_t(0));
  CHECK_EQUAL(t.chi, 2L);
}

TEST_CASE("shared: degtri_four (zero-area face)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("degtri_four.off", m);
  CHECK_EQUAL(r.zero_area_faces, std::size_t(1));
  CHECK_EQUAL(r.warnings.size(), std::size_t(1));
  CHECK_EQUAL(m.number_of_faces(), std::size_t(4));
}

TEST_CASE("shared: moebius_big (non-orientable)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("moebius_big.off", m);
  CHECK(!r.orientable);
  CHECK_EQUAL(warnings_with(r, "not orientable"), std::size_t(1));
  CHECK(r.split_non_manifold_vertices > 0);
  const Topology t = topology(m);   // the cut Moebius strip is a disk
  CHECK_EQUAL(t.components, std::size_t(1));
  CHECK_EQUAL(t.boundary_loops, std::size_t(1));
  CHECK_EQUAL(t.chi, 1L);
}

TEST_CASE("shared: stanford-bunny (unused vertices)")
{
  if(!shared_available()) return;
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("stanford-bunny.off", m);
  CHECK_EQUAL(r.unused_vertices, std::size_t(1113));
  CHECK_EQUAL(r.warnings.size(), std::size_t(1));
  CHECK_EQUAL(m.number_of_vertices(), std::size_t(35947 - 1113));
  CHECK_EQUAL(topology(m).boundary_loops, std::size_t(5));
  // a scalars file written for the file maps through "v:input_id"
  const auto ids = m.property_map<Vertex_index, std::size_t>("v:input_id").first;
  std::string text;
  for(std::size_t i = 0; i < r.file_vertices; ++i) text += std::to_string(i) + "\n";
  const std::vector<double> s = CGAL::read_scalars(write_file("bunny_scalars.txt", text), r.file_vertices);
  bool mapped = true;
  for(auto v : m.vertices()) if(s[ids[v]] != double(ids[v])) mapped = false;
  CHECK(mapped);
}

TEST_CASE("shared: clean meshes have no warnings")
{
  if(!shared_available()) return;
  for(const char* f : {"sphere.off", "torus.off", "camelhead.off"}) {
    Mesh m;
    const CGAL::Mesh_input_report r = read_shared(f, m);
    CHECK_CTX(r.warnings.empty(), f);
  }
  Mesh m;
  const CGAL::Mesh_input_report r = read_shared("lionstatue.off", m);
  CHECK_EQUAL(warnings_with(r, "flipped"), std::size_t(1));
}

// ===== the streaming readers and the direct builder ============================================

namespace {

namespace I = CGAL::Reeb_graph_io_internal;

// A mesh whose coordinates need all 17 digits, with a border (a grid of n x n quads, split
// into triangles, with one square hole), so that the readers and the builder meet every case.
void holed_grid(std::size_t n, std::vector<std::array<double, 3> >& pts, std::vector<std::vector<int> >& tris)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  pts.clear(); tris.clear();
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
      pts.push_back({{double(i) + jitter(rng) / 3, double(j) / 3.0 + jitter(rng), 1e-3 * jitter(rng)}});
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      if(i == n / 2 && j == n / 2) continue;   // the hole
      const int a = int(j * (n + 1) + i), b = a + 1, c = a + int(n) + 2, d = a + int(n) + 1;
      tris.push_back({a, b, c});
      tris.push_back({a, c, d});
    }
}

std::string obj_text(const std::vector<std::array<double, 3> >& pts, const std::vector<std::vector<int> >& faces)
{
  std::ostringstream s;
  s.precision(17);
  for(const auto& p : pts) s << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& f : faces) { s << "f"; for(int i : f) s << " " << i + 1; s << "\n"; }
  return s.str();
}

std::string off_text_17(const std::vector<std::array<double, 3> >& pts, const std::vector<std::vector<int> >& faces)
{
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << pts.size() << " " << faces.size() << " 0\n";
  for(const auto& p : pts) s << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& f : faces) { s << f.size(); for(int i : f) s << " " << i; s << "\n"; }
  return s.str();
}

// coordinate type "float" or "double"; for float the ASCII text still has 17 digits, which
// the reader must round once to float, as CGAL's reader does
std::string ply_text(const std::vector<std::array<double, 3> >& pts, const std::vector<std::vector<int> >& faces,
                     const std::string& format, const std::string& coord)
{
  std::string s = ply_header(format, pts.size(), faces.size(), coord);
  if(format == "ascii") {
    std::ostringstream o;
    o.precision(17);
    for(const auto& p : pts) o << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& f : faces) { o << f.size(); for(int i : f) o << " " << i; o << "\n"; }
    return s + o.str();
  }
  const bool little = format == "binary_little_endian";
  for(const auto& p : pts)
    for(double c : p) {
      if(coord == "float") little ? put_le(s, float(c)) : put_be(s, float(c));
      else little ? put_le(s, c) : put_be(s, c);
    }
  for(const auto& f : faces) {
    s += char(f.size());
    for(int i : f) little ? put_le(s, std::int32_t(i)) : put_be(s, std::int32_t(i));
  }
  return s;
}

I::Indexed_soup<Point> read_soup(const std::string& path)
{
  I::Indexed_soup<Point> soup;
  I::read_checked_soup(path, soup);
  return soup;
}

// the same points (exactly) and faces
bool same_soup(const I::Indexed_soup<Point>& soup, const std::vector<Point>& points,
               const std::vector<std::vector<std::size_t> >& polygons)
{
  if(soup.points != points || soup.faces != polygons.size()) return false;
  for(std::size_t f = 0; f < soup.faces; ++f) {
    if(soup.size_of(f) != polygons[f].size()) return false;
    for(std::size_t c = 0; c < polygons[f].size(); ++c)
      if(soup.corners[soup.begin_of(f) + c] != polygons[f][c]) return false;
  }
  return true;
}

// the whole halfedge structure, index by index
bool same_surface_mesh(const Mesh& a, const Mesh& b, std::string& why)
{
  if(a.number_of_vertices() != b.number_of_vertices() || a.number_of_halfedges() != b.number_of_halfedges() ||
     a.number_of_faces() != b.number_of_faces()) { why = "sizes"; return false; }
  for(auto v : a.vertices())
    if(a.point(v) != b.point(v) || a.halfedge(v) != b.halfedge(v)) { why = "vertex " + std::to_string(v); return false; }
  for(auto h : a.halfedges())
    if(a.target(h) != b.target(h) || a.next(h) != b.next(h) || a.prev(h) != b.prev(h) || a.face(h) != b.face(h)) {
      why = "halfedge " + std::to_string(h); return false;
    }
  for(auto f : a.faces())
    if(a.halfedge(f) != b.halfedge(f)) { why = "face " + std::to_string(f); return false; }
  return true;
}

// Builds the soup of `path` both ways: the direct builder (which must accept it) and the repair path.
void check_direct_equals_repair(const std::string& path)
{
  I::Indexed_soup<Point> soup = read_soup(path);
  Mesh direct, repaired;
  CHECK_CTX(I::build_clean_surface_mesh(soup, direct), path);
  CHECK_CTX(CGAL::is_valid_polygon_mesh(direct), path);
  CGAL::Mesh_input_report report;
  I::repair_soup_into_mesh(path, soup, repaired, report);
  CHECK_CTX(report.warnings.empty() || (report.warnings.size() == 1 && report.zero_area_faces > 0), path);
  std::string why;
  CHECK_CTX(same_surface_mesh(direct, repaired, why), path + ": differs at " + why);
}

} // namespace

TEST_CASE("the readers give the soup of CGAL's readers, in every format")
{
  std::vector<std::array<double, 3> > pts;
  std::vector<std::vector<int> > tris;
  holed_grid(12, pts, tris);
  std::vector<std::vector<int> > mixed = tris;   // with a quad too
  mixed.resize(mixed.size() - 3);
  mixed.push_back({0, 1, 2 + 13, 1 + 13});
  const std::vector<std::pair<std::string, std::string> > files = {
    {"grid.off", off_text_17(pts, tris)}, {"grid_polygons.off", off_text_17(pts, mixed)},
    {"grid.obj", obj_text(pts, tris)}, {"grid_polygons.obj", obj_text(pts, mixed)},
    {"grid_double.ply", ply_text(pts, tris, "ascii", "double")}, {"grid_float.ply", ply_text(pts, tris, "ascii", "float")},
    {"grid_le_double.ply", ply_text(pts, tris, "binary_little_endian", "double")},
    {"grid_le_float_polygons.ply", ply_text(pts, mixed, "binary_little_endian", "float")},
    {"grid_be_float.ply", ply_text(pts, tris, "binary_big_endian", "float")}};
  for(const auto& f : files) {
    const std::string path = write_file(f.first, f.second);
    std::vector<Point> points;
    std::vector<std::vector<std::size_t> > polygons;
    CHECK_CTX(CGAL::IO::read_polygon_soup(path, points, polygons), path);
    const I::Indexed_soup<Point> soup = read_soup(path);
    CHECK_CTX(same_soup(soup, points, polygons), path);
    CHECK_CTX(soup.all_triangles() == (f.first.find("polygons") == std::string::npos), path);
  }
  // binary OFF, which CGAL 5.5 misreads: the points are the floats written
  const I::Indexed_soup<Point> soup = read_soup(write_file("tetra_be.off", tetra_off_binary()));
  bool same = soup.faces == 4 && soup.points.size() == 4;
  for(std::size_t i = 0; same && i < 4; ++i) {
    same = soup.points[i] == Point(tetra_points[i][0], tetra_points[i][1], tetra_points[i][2]);
    for(int c = 0; c < 3; ++c) same = same && soup.corners[3 * i + std::size_t(c)] == std::uint32_t(tetra_faces[i][std::size_t(c)]);
  }
  CHECK(same);
}

TEST_CASE("a line longer than the reading chunk, a file without a final newline")
{
  // a comment of 9 MB in the middle of the file (the reader's chunk is 4 MB) and no final '\n'
  std::string text = "OFF\n4 4 0\n0 0 0\n1 0 0 #" + std::string(9u << 20, 'x') + "\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2";
  Mesh m;
  const CGAL::Mesh_input_report r = expect_ok(write_file("long_line.off", text), m);
  CHECK(r.warnings.empty() && m.number_of_faces() == 4);
  expect_error(write_file("long_line_bad.off", text + "\n3 0 1 2"), {"line 11:", "unexpected data after the 4 faces"});
}

TEST_CASE("the direct builder gives the mesh of the repair path on clean meshes")
{
  std::vector<std::array<double, 3> > pts;
  std::vector<std::vector<int> > tris;
  holed_grid(9, pts, tris);
  check_direct_equals_repair(write_file("tetra_direct.off", tetra_off));
  check_direct_equals_repair(write_file("grid_direct.off", off_text_17(pts, tris)));
  // two components, one closed and one with a border, the second listed first
  std::vector<std::array<double, 3> > both = pts;
  std::vector<std::vector<int> > both_faces = tris;
  const int base = int(both.size());
  for(const auto& p : tetra_points) both.push_back({{p[0] + 20, p[1], p[2]}});
  for(const auto& f : tetra_faces) both_faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  check_direct_equals_repair(write_file("two_components.off", off_text_17(both, both_faces)));
  if(!shared_available()) return;
  for(const char* f : {"sphere.off", "torus.off", "camelhead.off", "3holes.off", "plane_holes.off"})
    check_direct_equals_repair(test_harness::shared_mesh_dir() + "/" + f);
}

TEST_CASE("a defective soup goes through the repair path, with its warnings")
{
  struct Case { const char* name; std::string text; const char* warning; };
  const std::vector<Case> cases = {
    {"flipped.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 2 3\n", "flipped 1 face"},
    // two tetrahedra sharing vertex 0 only
    {"singular.off", "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                     "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 5\n3 0 6 4\n3 4 6 5\n3 0 5 6\n", "made 1 vertex copy"},
    {"degenerate.off", "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 1 1 2\n", "repeated vertex"},
    {"reversed_duplicate.off", "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 1 2 0\n", "duplicate face"},
    {"unused.off", "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", "used by no face"},
    {"quads.off", off_text(cube_points, cube_quads), "triangulated 6 polygons"},
    {"three_faces_on_an_edge.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", "non-manifold edge"}};
  for(const Case& c : cases) {
    const std::string path = write_file(c.name, c.text);
    I::Indexed_soup<Point> soup = read_soup(path);
    Mesh m;
    CHECK_CTX(!I::build_clean_surface_mesh(soup, m), c.name);
    const CGAL::Mesh_input_report r = expect_ok(path, m);
    CHECK_CTX(warnings_with(r, c.warning) == 1, std::string(c.name) + " lacks the warning '" + c.warning + "'");
  }
}

TEST_CASE("frames one at a time")
{
  std::string text = "# three frames\n";
  for(int v = 0; v < 1000; ++v) text += std::to_string(v) + " " + std::to_string(-v) + " 0.5\n";
  const std::string path = write_file("frames.txt", text);
  CGAL::Reeb_graph_frame_reader frames(path, 1000);
  const std::vector<std::vector<double> > all = CGAL::read_scalar_columns(path, 1000);
  CHECK_EQUAL(frames.number_of_frames(), std::size_t(3));
  for(std::size_t k : {2, 0, 1}) CHECK_CTX(frames.frame(k) == all[k], "frame " + std::to_string(k));
  const std::string e = test_harness::error_of([&] { CGAL::Reeb_graph_frame_reader bad(path, 999); });
  CHECK_CTX(contains(e, "scalars file has 1000 values, the mesh has 999 vertices"), e);
  const std::string g = test_harness::error_of([&] { CGAL::Reeb_graph_frame_reader bad(write_file("frames_bad.txt", "1 2\n3\n"), 2); });
  CHECK_CTX(contains(g, "line 2: expected 2 numbers"), g);
}

TEST_MAIN()
