// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes and scalar files for the Reeb graph, with validation and repair.

#ifndef CGAL_REEB_GRAPH_IO_READ_MESH_H
#define CGAL_REEB_GRAPH_IO_READ_MESH_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

/*!
\file read_mesh.h

Reading a mesh file into a `CGAL::Surface_mesh` that the Reeb graph functions accept, reading a
file of per-vertex scalars, and checking a mesh that a user passes directly.

<b>How a file is read.</b> `read_mesh_for_reeb_graph()` accepts `.off`, `.obj` and `.ply` files
(the extension decides the format, letter case does not matter):

1. The file is first <i>scanned</i> by this header (structure only, streaming, nothing is
   allocated from a count written in the file). The scan rejects, with the line number, every
   malformation it finds: missing or wrong header, counts that disagree with the content
   (truncated file, data after the declared elements), tokens that are not numbers, vertex
   indices out of range, faces with fewer than 3 vertices, NaN or infinite coordinates,
   OFF texture coordinates (`ST...OFF`), and in color OFF files (`COFF`, `CNOFF`, ...) lines
   whose colors CGAL cannot read safely: a count other than 0, 1, 3 or 4 values after the
   coordinates and normals (or the indices of a face), a line without a color after a colored
   one, a negative color map index, values out of [0, 255] (integers) or [0, 1] (fractions).
   The scan exists because the CGAL 5.5 readers trust the file: the OFF reader resizes its
   containers to the counts of the header and of each face line, the PLY reader to the count
   of each list (a list count of 4e9 takes minutes and gigabytes before failing), the PLY
   reader dereferences a null pointer when `x`, `y` or `z` is not a `float`/`double`
   property, and the OBJ and PLY readers accept indices out of range (the OBJ check is off by
   one, negative PLY indices wrap around).
2. The polygon soup is then read with `CGAL::IO::read_polygon_soup()` (ASCII OFF, OBJ, PLY),
   and checked against the scan. Binary OFF is read by this header: the CGAL 5.5 reader does
   not skip the color count that ends each face of a binary OFF file (its own writer writes
   it), so it misreads every face after the first.
3. The soup is repaired without merging or reordering the vertices of the file (unlike
   `CGAL::Polygon_mesh_processing::repair_polygon_soup()`, which merges coincident points and
   renumbers): faces with a repeated vertex are dropped, polygons are fan-triangulated,
   duplicate triangles are dropped, unused vertices are dropped, then
   `CGAL::Polygon_mesh_processing::orient_polygon_soup()` orients the faces and duplicates the
   vertices where the surface is not manifold (or not orientable), and
   `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` builds the mesh. Zero-area
   faces and coincident points are kept: the Reeb graph only needs the topology.

<b>Vertex numbering.</b> The mesh has the file vertices used by some kept face, in file order,
followed by the copies made to repair the surface. File vertices used by no face are dropped
(`CGAL::is_valid_polygon_mesh()` rejects isolated vertices). When nothing is dropped or
copied, vertex `i` of the mesh is vertex `i` of the file. In every case the vertex property
map `"v:input_id"` (`std::size_t`) gives, for every mesh vertex, the index of the file vertex
it comes from (a copy has the id of its original), so results computed on the mesh can be
reported with file ids, and a scalar file written for the input file (one value per file
vertex, see `read_scalars()` with `report.file_vertices`) applies to the mesh through
`"v:input_id"`.

Every error is a `CGAL::Reeb_graph_error` whose message is one line of the form
`"<path>: <problem>"`. The input file is only opened for reading.
*/

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
What `read_mesh_for_reeb_graph()` found in a file and what it repaired.
Face and vertex numbers in the warnings are 0-based positions in the file.
*/
struct Mesh_input_report
{
  /// number of vertices in the file, used or not
  std::size_t file_vertices = 0;
  /// number of faces (polygons) in the file
  std::size_t file_faces = 0;
  /// polygons with more than 3 vertices, split into triangles by a fan from one of their
  /// corners, in their orientation; the first corner whose diagonals are not already edges of
  /// the soup is chosen (corner 0 for polygons of more than 64 vertices or if there is none).
  /// The fan is right for the topology; on a non-convex polygon its triangles may overlap
  std::size_t triangulated_polygons = 0;
  /// faces that use the same vertex twice or more; dropped
  std::size_t faces_with_repeated_vertex = 0;
  /// triangles with the same three vertices as an earlier triangle, whatever the
  /// orientation; dropped (counted after triangulation)
  std::size_t duplicate_faces = 0;
  /// triangles whose three points are collinear (exact predicate); kept, they only carry
  /// topology
  std::size_t zero_area_faces = 0;
  /// file vertices used by no kept face (also those whose faces were all dropped); dropped
  /// from the mesh, the remaining vertices keep their file order and `"v:input_id"` gives
  /// their file index
  std::size_t unused_vertices = 0;
  /// vertex copies made by `orient_polygon_soup()` so that the surface is manifold and
  /// oriented: at non-manifold vertices, along non-manifold edges, and along the cut that
  /// makes a non-orientable surface orientable; each copy keeps the `"v:input_id"` of its
  /// original
  std::size_t split_non_manifold_vertices = 0;
  /// whether some faces were flipped to orient the surface consistently
  bool reoriented = false;
  /// `false` if a connected component (through edges with two faces) cannot be oriented;
  /// it is then cut open along the edges where the orientation conflicts, and the mesh, so
  /// the Reeb graph, is that of the cut surface
  bool orientable = true;
  /// one human-readable line per repair
  std::vector<std::string> warnings;
};

namespace Reeb_graph_io_internal {

// Throws the error "<path>: <what>", on one line.
[[noreturn]] inline void fail(const std::string& path, const std::string& what)
{
  std::string message = path + ": " + what;
  std::size_t out = 0;
  for(std::size_t i = 0; i < message.size(); ++i) {
    const char c = message[i];
    if(c == '\n' || c == '\r') {
      if(out > 0 && message[out - 1] != ' ') message[out++] = ' ';
    } else {
      message[out++] = c;
    }
  }
  message.resize(out);
  while(!message.empty() && message.back() == ' ') message.pop_back();
  throw Reeb_graph_error(message);
}

// A token of the file, quoted for a message: at most 40 characters, non-printable ones as '?'.
inline std::string quote_token(std::string_view s)
{
  std::string r = "'";
  const std::size_t n = (std::min)(s.size(), std::size_t(40));
  for(std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    r += (c >= 32 && c < 127) ? char(c) : '?';
  }
  if(s.size() > n) r += "...";
  return r + "'";
}

inline std::string line_prefix(std::size_t line) { return "line " + std::to_string(line) + ": "; }

inline std::string plural(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

enum class Number { ok, not_a_number, nan, inf };

// Parses the whole token as a double, independently of the locale. NaN and infinite values
// (also overflows such as 1e999) are told apart from non-numbers; underflows give 0.
inline Number parse_double(std::string_view t, double& out)
{
  if(t.empty()) return Number::not_a_number;
  std::string_view s = t;
  bool minus = false;
  if(s[0] == '+' || s[0] == '-') { minus = (s[0] == '-'); s.remove_prefix(1); }
  if(s.empty() || s[0] == '+' || s[0] == '-') return Number::not_a_number;
  std::string low(s);
  for(char& c : low) c = char(std::tolower(static_cast<unsigned char>(c)));
  if(low == "nan" || low.rfind("nan(", 0) == 0) return Number::nan;
  if(low == "inf" || low == "infinity") return Number::inf;
  if(low.size() > 1 && low[0] == '0' && low[1] == 'x') return Number::not_a_number;
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  const auto res = std::from_chars(b, e, v, std::chars_format::general);
  if(res.ptr != e) return Number::not_a_number;
  if(res.ec == std::errc::result_out_of_range) {
    // overflow (infinite) or underflow (0): tell them apart by the sign of the exponent
    const std::size_t epos = low.find('e');
    const bool negative_exponent = epos != std::string::npos && epos + 1 < low.size() && low[epos + 1] == '-';
    if(!negative_exponent) return Number::inf;
    v = 0;
  } else if(res.ec != std::errc()) {
    return Number::not_a_number;
  }
  if(!std::isfinite(v)) return Number::inf;
  out = minus ? -v : v;
  return Number::ok;
}

// Parses the whole token as a (possibly signed) integer.
inline bool parse_integer(std::string_view t, long long& out)
{
  if(t.empty()) return false;
  std::string_view s = t;
  if(s[0] == '+') s.remove_prefix(1);
  if(s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

inline void split_tokens(const std::string& line, std::vector<std::string_view>& out)
{
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while(i < n) {
    while(i < n && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if(i >= n) break;
    std::size_t j = i;
    while(j < n && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    out.emplace_back(line.data() + i, j - i);
    i = j;
  }
}

// Reads lines, counts them, strips '\r'.
struct Line_reader
{
  std::istream& in;
  std::size_t number = 0;
  explicit Line_reader(std::istream& is) : in(is) {}
  bool next(std::string& line)
  {
    if(!std::getline(in, line)) return false;
    ++number;
    if(!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  // next line with some content once the text after `comment` is removed (0: no comment)
  bool next_content(std::string& line, std::vector<std::string_view>& tokens, char comment)
  {
    while(next(line)) {
      if(comment != 0) {
        const std::size_t pos = line.find(comment);
        if(pos != std::string::npos) line.resize(pos);
      }
      split_tokens(line, tokens);
      if(!tokens.empty()) return true;
    }
    return false;
  }
};

// What the scan learned of the file: the counts, and for each face its size and line.
struct Soup_shape
{
  std::size_t vertices = 0;
  std::vector<std::size_t> face_sizes;
  std::vector<std::size_t> face_lines;   // 0 where unknown (binary files)
};

inline std::string face_where(const Soup_shape& shape, std::size_t f)
{
  if(f < shape.face_lines.size() && shape.face_lines[f] != 0) return line_prefix(shape.face_lines[f]);
  return std::string();
}

inline std::string lower_extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  if(!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

inline std::ifstream open_or_fail(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) fail(path, std::string("cannot open the file for reading (") + std::strerror(errno) + ")");
  return in;
}

// ----- OFF -----------------------------------------------------------------------------------

struct Off_header
{
  bool binary = false;
  bool homogeneous = false;
  bool has_prefix = false;   // ST, C, N or 4 before OFF
  bool colors = false, normals = false;   // C, N
  std::size_t vertices = 0, faces = 0;
};

// CGAL 5.5's File_scanner_OFF trusts the colors of a C...OFF file: scan_color() reads 3
// values when a line has 2 (or a count that wraps around in size_t when the line is short),
// and reads 3 on every line after the first colored one, even a line without a color; a color
// map index is used unchecked (a negative one reads before the map), and a value outside
// [0, 255] (or [0, 1] for fractions) is converted to unsigned char, which is undefined. So the
// values that CGAL will take as a color, tok[first...], must be 0, 1, 3 or 4 finite numbers: an
// index in [0, INT_MAX], or r g b [a] with r g b integers in [0, 255] or all in [0, 1].
// Returns their count; `what` is "vertex 3" or "face 3", `colored` whether an earlier line of
// the same kind had a color, which makes one required here.
inline std::size_t check_off_color(const std::string& path, std::size_t line, const std::string& what,
                                   const std::vector<std::string_view>& tok, std::size_t first, bool colored)
{
  const std::string where = line_prefix(line) + what;
  const std::size_t k = tok.size() - first;
  if(k != 0 && k != 1 && k != 3 && k != 4)
    fail(path, where + " has " + plural(k, "color value", "color values") +
               " after its " + (what[0] == 'v' ? "coordinates" : "indices") +
               " (a C...OFF line may have 0, 1, 3 or 4; a missing or extra number?)");
  if(k == 0 && colored)
    fail(path, where + " has no color, but an earlier one has (CGAL's OFF reader needs a color on every line after the first colored one)");
  double v[4] = {0, 0, 0, 0};
  for(std::size_t c = 0; c < k; ++c)
    if(parse_double(tok[first + c], v[c]) != Number::ok)
      fail(path, where + ": color value " + quote_token(tok[first + c]) + " is not a finite number");
  if(k == 1 && !(v[0] >= 0 && v[0] <= double((std::numeric_limits<int>::max)())))
    fail(path, where + ": color map index " + quote_token(tok[first]) + " is out of range [0, 2147483647]");
  if(k >= 3) {
    const bool integers = std::floor(v[0]) == v[0] && std::floor(v[1]) == v[1] && std::floor(v[2]) == v[2];
    const double top = integers ? 255 : 1;
    for(std::size_t c = 0; c < 3; ++c)
      if(!(v[c] >= 0 && v[c] <= top))
        fail(path, where + ": color value " + quote_token(tok[first + c]) + " is out of range " +
                   (integers ? "[0, 255] (integer colors)" : "[0, 1] (fractional colors)"));
  }
  return k;
}

// Scans an OFF file the way CGAL's reader will read it: a header, then one vertex per line,
// then one face per line; '#' starts a comment. Returns the header; for a binary file only
// the keyword part is checked, the rest is done by read_binary_off().
inline Off_header scan_off(const std::string& path, Soup_shape& shape)
{
  std::ifstream in = open_or_fail(path);
  Line_reader lr(in);
  std::string line;
  std::vector<std::string_view> tok;
  if(!lr.next_content(line, tok, '#'))
    fail(path, "the file is empty (only blank or comment lines, no OFF header)");

  Off_header h;
  const std::string keyword(tok[0]);
  std::size_t j = 0;
  // CGAL 5.5's OFF reader mishandles texture coordinates (an uninitialized color index):
  // refuse them rather than read out of bounds.
  if(keyword.compare(0, 2, "ST") == 0)
    fail(path, line_prefix(lr.number) + "OFF with texture coordinates (" + quote_token(keyword) + ") is not supported");
  if(j < keyword.size() && keyword[j] == 'C') { h.colors = true; ++j; }
  if(j < keyword.size() && keyword[j] == 'N') { h.normals = true; ++j; }
  if(j < keyword.size() && keyword[j] == '4') { h.homogeneous = true; ++j; }
  const bool n_dimensional = (j < keyword.size() && keyword[j] == 'n');
  if(n_dimensional) ++j;
  h.has_prefix = (j != 0);
  const std::string rest = keyword.substr(j);
  if(rest == "SKEL")
    fail(path, line_prefix(lr.number) + "SKEL files are not supported (they have no faces)");
  if(rest != "OFF")
    fail(path, line_prefix(lr.number) + "not an OFF file (the first word is " + quote_token(keyword) +
               ", expected OFF)");
  if(n_dimensional)
    fail(path, line_prefix(lr.number) + "n-dimensional OFF (" + quote_token(keyword) + ") is not supported");
  // CGAL 5.5's header parser takes a digit as the second letter for a missing header
  if(keyword.size() > 1 && std::isdigit(static_cast<unsigned char>(keyword[1])))
    fail(path, line_prefix(lr.number) + quote_token(keyword) + " is not supported (CGAL's OFF reader refuses a digit as the second letter of the keyword)");

  // the counts: on the keyword line or the next lines; nothing may follow them on their line
  std::vector<long long> counts;
  std::size_t k = 1;
  for(;;) {
    for(; k < tok.size() && counts.size() < 3; ++k) {
      if(counts.empty() && tok[k] == "BINARY") {
        if(k + 1 != tok.size())
          fail(path, line_prefix(lr.number) + "unexpected " + quote_token(tok[k + 1]) + " after OFF BINARY");
        h.binary = true;
        return h;
      }
      long long v = 0;
      if(!parse_integer(tok[k], v) || v < 0 || v > (std::numeric_limits<int>::max)())
        fail(path, line_prefix(lr.number) + "malformed OFF header: " + quote_token(tok[k]) +
                   " is not a count (expected 'vertices faces edges')");
      counts.push_back(v);
    }
    if(counts.size() == 3) {
      if(k != tok.size())
        fail(path, line_prefix(lr.number) + "malformed OFF header: " + quote_token(tok[k]) +
                   " after the counts 'vertices faces edges' (one vertex or face per line is expected)");
      break;
    }
    if(!lr.next_content(line, tok, '#'))
      fail(path, "truncated file: the OFF header has no 'vertices faces edges' counts");
    k = 0;
  }
  // CGAL 5.5's header reader computes 2 * edges and int(2.1 * (vertices + faces + 10)) in int
  // (the second is checked once the file is known to hold that many elements, at the end)
  const std::size_t header_line = lr.number;
  if(counts[2] > (std::numeric_limits<int>::max)() / 2)
    fail(path, line_prefix(lr.number) + "the edge count " + std::to_string(counts[2]) +
               " is too large (CGAL's OFF reader overflows above 1073741823; it is not used, 0 is fine)");
  h.vertices = std::size_t(counts[0]);
  h.faces = std::size_t(counts[1]);
  shape.vertices = h.vertices;

  const std::size_t coords = h.homogeneous ? 4 : 3;
  const std::size_t normals = h.normals ? coords : 0;   // CGAL reads 3 (4 with 4) normal values
  bool vertex_colored = false, face_colored = false;
  for(std::size_t i = 0; i < h.vertices; ++i) {
    if(!lr.next_content(line, tok, '#'))
      fail(path, "truncated file: the header declares " + std::to_string(h.vertices) +
                 " vertices, the file ends after " + std::to_string(i) + " (line " +
                 std::to_string(lr.number) + "; wrong counts in the header?)");
    if(tok.size() < coords)
      fail(path, line_prefix(lr.number) + "vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) +
                 " numbers, expected " + std::to_string(coords) + " coordinates");
    for(std::size_t c = 0; c < coords; ++c) {
      double d;
      const Number r = parse_double(tok[c], d);
      if(r == Number::not_a_number)
        fail(path, line_prefix(lr.number) + "vertex " + std::to_string(i) + ": " + quote_token(tok[c]) + " is not a number");
      if(r != Number::ok)
        fail(path, line_prefix(lr.number) + "vertex " + std::to_string(i) + " has a non-finite coordinate " + quote_token(tok[c]));
      if(c == 3 && d == 0)
        fail(path, line_prefix(lr.number) + "vertex " + std::to_string(i) +
                   " has the homogeneous coordinate w = 0 (a point at infinity, non-finite coordinates)");
    }
    if(tok.size() < coords + normals)
      fail(path, line_prefix(lr.number) + "vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) +
                 " numbers, expected " + std::to_string(coords) + " coordinates and " + std::to_string(normals) +
                 " normal values (" + quote_token(keyword) + ")");
    if(h.colors) {
      for(std::size_t c = coords; c < coords + normals; ++c) {
        double d;
        if(parse_double(tok[c], d) != Number::ok)
          fail(path, line_prefix(lr.number) + "vertex " + std::to_string(i) + ": normal value " + quote_token(tok[c]) +
                     " is not a finite number");
      }
      if(check_off_color(path, lr.number, "vertex " + std::to_string(i), tok, coords + normals, vertex_colored) != 0)
        vertex_colored = true;
    }
  }
  // the counts are not trusted for allocations
  shape.face_sizes.reserve((std::min)(h.faces, std::size_t(1) << 20));
  shape.face_lines.reserve((std::min)(h.faces, std::size_t(1) << 20));
  for(std::size_t f = 0; f < h.faces; ++f) {
    if(!lr.next_content(line, tok, '#'))
      fail(path, "truncated file: the header declares " + std::to_string(h.faces) +
                 " faces, the file ends after " + std::to_string(f) + " (line " +
                 std::to_string(lr.number) + "; wrong counts in the header?)");
    long long n = 0;
    if(!parse_integer(tok[0], n) || n < 0)
      fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + ": expected a vertex count, found " +
                 quote_token(tok[0]) + " (wrong counts in the header?)");
    if(n < 3)
      fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + " has " + std::to_string(n) +
                 " vertices (a face needs at least 3; wrong counts in the header?)");
    if(std::size_t(n) > tok.size() - 1)
      fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + " declares " + std::to_string(n) +
                 " vertices but lists " + std::to_string(tok.size() - 1) +
                 " (truncated file or wrong counts in the header?)");
    for(std::size_t c = 1; c <= std::size_t(n); ++c) {
      long long id = 0;
      if(!parse_integer(tok[c], id))
        fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + ": " + quote_token(tok[c]) +
                   " is not a vertex index (wrong counts in the header?)");
      if(id < 0 || std::size_t(id) >= h.vertices)
        fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                   ", out of range [0, " + std::to_string(h.vertices) + ")");
    }
    if(h.colors && check_off_color(path, lr.number, "face " + std::to_string(f), tok, std::size_t(n) + 1, face_colored) != 0)
      face_colored = true;
    shape.face_sizes.push_back(std::size_t(n));
    shape.face_lines.push_back(lr.number);
  }
  if(lr.next_content(line, tok, '#'))
    fail(path, line_prefix(lr.number) + "unexpected data after the " + std::to_string(h.faces) +
               " faces declared in the header (wrong counts in the header?)");
  if(h.vertices + h.faces > 1000000000)
    fail(path, line_prefix(header_line) + "more than 10^9 vertices and faces together: too large for CGAL's OFF reader");
  return h;
}

inline bool read_be_int32(std::istream& in, std::int32_t& v)
{
  unsigned char b[4];
  if(!in.read(reinterpret_cast<char*>(b), 4)) return false;
  v = std::int32_t((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
  return true;
}

inline bool read_be_float32(std::istream& in, float& f)
{
  std::int32_t v;
  if(!read_be_int32(in, v)) return false;
  std::uint32_t u = std::uint32_t(v);
  std::memcpy(&f, &u, 4);
  return true;
}

// Binary OFF (Geomview): "OFF BINARY\n", int32 V F E, V x 3 float32, then per face: int32 n,
// n int32 indices, int32 k, k float32 colors. All big-endian.
template <class Point_3>
void read_binary_off(const std::string& path, const Off_header& h, std::vector<Point_3>& points,
                     std::vector<std::vector<std::size_t> >& polygons, Soup_shape& shape)
{
  if(h.has_prefix)
    fail(path, "binary OFF with colors, normals, texture or homogeneous coordinates is not supported");
  std::ifstream in = open_or_fail(path);
  const std::uintmax_t size = std::filesystem::file_size(path);
  // skip to the end of the line that holds BINARY
  std::string line;
  for(;;) {
    if(!std::getline(in, line)) fail(path, "truncated binary OFF header");
    if(line.find("BINARY") != std::string::npos) break;
  }
  std::int32_t nv, nf, ne;
  if(!read_be_int32(in, nv) || !read_be_int32(in, nf) || !read_be_int32(in, ne))
    fail(path, "truncated binary OFF header (no counts)");
  if(nv < 0 || nf < 0)
    fail(path, "binary OFF header declares a negative count (" + std::to_string(nv) + " vertices, " +
               std::to_string(nf) + " faces)");
  const std::uintmax_t pos = std::uintmax_t(in.tellg());
  if(std::uintmax_t(nv) * 12 + std::uintmax_t(nf) * 20 > size - pos)
    fail(path, "truncated file: the binary OFF header declares " + std::to_string(nv) + " vertices and " +
               std::to_string(nf) + " faces, more than the " + std::to_string(size - pos) + " bytes that follow");
  shape.vertices = std::size_t(nv);
  points.reserve(std::size_t(nv));
  for(std::int32_t i = 0; i < nv; ++i) {
    float x, y, z;
    if(!read_be_float32(in, x) || !read_be_float32(in, y) || !read_be_float32(in, z))
      fail(path, "truncated file: the binary OFF data ends in vertex " + std::to_string(i));
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
    points.push_back(Point_3(x, y, z));
  }
  polygons.reserve(std::size_t(nf));
  for(std::int32_t f = 0; f < nf; ++f) {
    std::int32_t n;
    if(!read_be_int32(in, n)) fail(path, "truncated file: the binary OFF data ends before face " + std::to_string(f));
    if(n < 3) fail(path, "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (a face needs at least 3)");
    const std::uintmax_t here = std::uintmax_t(in.tellg());
    if(std::uintmax_t(n) * 4 + 4 > size - here)
      fail(path, "truncated file: face " + std::to_string(f) + " declares " + std::to_string(n) +
                 " vertices, more than the bytes left");
    std::vector<std::size_t> poly(static_cast<std::size_t>(n));
    for(std::int32_t c = 0; c < n; ++c) {
      std::int32_t id;
      if(!read_be_int32(in, id)) fail(path, "truncated file: the binary OFF data ends in face " + std::to_string(f));
      if(id < 0 || id >= nv)
        fail(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                   ", out of range [0, " + std::to_string(nv) + ")");
      poly[std::size_t(c)] = std::size_t(id);
    }
    std::int32_t ncolors;
    if(!read_be_int32(in, ncolors)) fail(path, "truncated file: the binary OFF data ends in face " + std::to_string(f));
    if(ncolors < 0 || ncolors > 4)
      fail(path, "face " + std::to_string(f) + ": bad color count " + std::to_string(ncolors) +
                 " (expected 0 to 4; wrong counts in the header?)");
    for(std::int32_t c = 0; c < ncolors; ++c) {
      float dummy;
      if(!read_be_float32(in, dummy)) fail(path, "truncated file: the binary OFF data ends in face " + std::to_string(f));
    }
    shape.face_sizes.push_back(poly.size());
    shape.face_lines.push_back(0);
    polygons.push_back(std::move(poly));
  }
  char c;
  while(in.get(c))
    if(!std::isspace(static_cast<unsigned char>(c)))
      fail(path, "unexpected data after the " + std::to_string(nf) +
                 " faces declared in the binary OFF header (wrong counts in the header?)");
}

// ----- OBJ -----------------------------------------------------------------------------------

// Scans an OBJ file with the rules of CGAL's reader (one statement per line, the statements it
// ignores, the statements it rejects) and checks every vertex and face statement.
inline void scan_obj(const std::string& path, Soup_shape& shape)
{
  static const char* const ignored[] = {
    "vt", "vn", "vp", "bevel", "lod", "ctech", "c_interp", "usemap", "usemtl", "stech", "d_interp",
    "mtllib", "shadow_obj", "trace_obj", "o", "g", "s", "p", "cstype", "deg", "step", "bmat", "con",
    "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1",
    "curv2d_1", "surf_2", "q0_2", "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res" };
  std::ifstream in = open_or_fail(path);
  Line_reader lr(in);
  std::string line;
  std::vector<std::string_view> tok;
  std::vector<long long> refs;
  std::size_t nv = 0;
  // positive references are checked at the end (CGAL resolves them against the final count)
  std::size_t max_ref = 0, max_ref_line = 0, max_ref_face = 0;
  while(lr.next(line)) {
    split_tokens(line, tok);
    if(tok.empty() || tok[0][0] == '#') continue;
    const std::string_view s = tok[0];
    if(s == "v") {
      if(tok.size() < 4)
        fail(path, line_prefix(lr.number) + "vertex " + std::to_string(nv) + " has " + std::to_string(tok.size() - 1) +
                   " coordinates, expected 3");
      for(std::size_t c = 1; c <= 3; ++c) {
        double d;
        const Number r = parse_double(tok[c], d);
        if(r == Number::not_a_number)
          fail(path, line_prefix(lr.number) + "vertex " + std::to_string(nv) + ": " + quote_token(tok[c]) + " is not a number");
        if(r != Number::ok)
          fail(path, line_prefix(lr.number) + "vertex " + std::to_string(nv) + " has a non-finite coordinate " + quote_token(tok[c]));
      }
      ++nv;
    } else if(s == "f") {
      const std::size_t f = shape.face_sizes.size();
      if(line.find('\t') != std::string::npos)
        fail(path, line_prefix(lr.number) + "face " + std::to_string(f) +
                   " is tab-separated (CGAL's OBJ reader needs spaces between vertex references)");
      if(tok.size() < 4)
        fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + " has " + std::to_string(tok.size() - 1) +
                   " vertices (a face needs at least 3)");
      for(std::size_t c = 1; c < tok.size(); ++c) {
        const std::string_view ref = tok[c].substr(0, tok[c].find('/'));
        long long id = 0;
        if(!parse_integer(ref, id) || tok[c].size() > 255)
          fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + ": " + quote_token(tok[c]) + " is not a vertex reference");
        if(id == 0)
          fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + " refers to vertex 0 (OBJ indices start at 1)");
        if(id < 0) {
          if(std::size_t(-id) > nv)
            fail(path, line_prefix(lr.number) + "face " + std::to_string(f) + ": relative reference " + std::to_string(id) +
                       " is out of range (only " + plural(nv, "vertex", "vertices") + " before it)");
        } else if(std::size_t(id) > max_ref) {
          max_ref = std::size_t(id); max_ref_line = lr.number; max_ref_face = f;
        }
      }
      shape.face_sizes.push_back(tok.size() - 1);
      shape.face_lines.push_back(lr.number);
    } else if(s == "l") {
      fail(path, line_prefix(lr.number) + "OBJ line statements ('l') are not supported by CGAL's OBJ reader");
    } else {
      bool known = false;
      for(const char* k : ignored) if(s == k) { known = true; break; }
      if(!known)
        fail(path, line_prefix(lr.number) + "not an OBJ statement: " + quote_token(s));
    }
  }
  shape.vertices = nv;
  if(nv == 0) fail(path, "the file has no vertices");
  if(shape.face_sizes.empty()) fail(path, "the file has no faces");
  if(max_ref > nv)
    fail(path, line_prefix(max_ref_line) + "face " + std::to_string(max_ref_face) + " refers to vertex " +
               std::to_string(max_ref) + " (1-based), out of range: the file has " + std::to_string(nv) + " vertices");
}

// ----- PLY -----------------------------------------------------------------------------------

struct Ply_property
{
  std::string name;
  int type = 0;          // byte size of the value (1, 2, 4, 8)
  bool is_float = false;
  bool is_signed = false;
  bool is_list = false;
  int count_type = 0;    // byte size of the list count
  bool count_signed = false;
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

inline bool ply_type(const std::string& t, int& size, bool& is_float, bool& is_signed)
{
  struct T { const char* a; const char* b; int size; bool f; bool s; };
  static const T types[] = {
    {"char", "int8", 1, false, true},   {"uchar", "uint8", 1, false, false},
    {"short", "int16", 2, false, true}, {"ushort", "uint16", 2, false, false},
    {"int", "int32", 4, false, true},   {"uint", "uint32", 4, false, false},
    {"float", "float32", 4, true, true}, {"double", "float64", 8, true, true} };
  for(const T& x : types)
    if(t == x.a || t == x.b) { size = x.size; is_float = x.f; is_signed = x.s; return true; }
  return false;
}

// Token reader for ASCII PLY data (whitespace-separated, line breaks anywhere).
struct Ply_tokens
{
  std::istream& in;
  std::size_t line;
  std::string tok;
  Ply_tokens(std::istream& is, std::size_t first_line) : in(is), line(first_line) {}
  bool next()
  {
    tok.clear();
    int c;
    while((c = in.get()) != EOF && std::isspace(c)) if(c == '\n') ++line;
    if(c == EOF) return false;
    tok += char(c);
    while((c = in.peek()) != EOF && !std::isspace(c)) { tok += char(in.get()); if(tok.size() > 1000) break; }
    return true;
  }
};

inline bool read_binary_value(std::istream& in, int size, bool little, unsigned char* out)
{
  if(!in.read(reinterpret_cast<char*>(out), size)) return false;
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  const bool host_little = (first == 1);
  if(host_little != little) std::reverse(out, out + size);
  return true;
}

inline double binary_to_double(const unsigned char* b, int size, bool is_float, bool is_signed)
{
  if(is_float) {
    if(size == 4) { float f; std::memcpy(&f, b, 4); return f; }
    double d; std::memcpy(&d, b, 8); return d;
  }
  switch(size) {
    case 1: return is_signed ? double(std::int8_t(b[0])) : double(b[0]);
    case 2: { std::uint16_t u; std::memcpy(&u, b, 2); return is_signed ? double(std::int16_t(u)) : double(u); }
    default: { std::uint32_t u; std::memcpy(&u, b, 4); return is_signed ? double(std::int32_t(u)) : double(u); }
  }
}

// Scans a PLY file: the header, then every value of every element (ASCII or binary), without
// allocating from the counts of the file. Checks what CGAL's reader needs (x, y, z of type
// float or double, a face list 'vertex_indices' or 'vertex_index' of int or uint), that the
// lists and elements are complete, coordinates finite, indices in range.
inline void scan_ply(const std::string& path, Soup_shape& shape)
{
  std::ifstream in = open_or_fail(path);
  Line_reader lr(in);
  std::string line;
  std::vector<std::string_view> tok;
  if(!lr.next(line)) fail(path, "the file is empty");
  split_tokens(line, tok);
  if(tok.size() != 1 || tok[0] != "ply")
    fail(path, "line 1: not a PLY file (the first line is " + quote_token(line) + ", expected 'ply')");
  if(!lr.next(line)) fail(path, "truncated PLY header (no format line)");
  split_tokens(line, tok);
  int format = -1;   // 0 ascii, 1 binary little endian, 2 binary big endian
  if(tok.size() == 3 && tok[0] == "format") {
    if(tok[1] == "ascii") format = 0;
    else if(tok[1] == "binary_little_endian") format = 1;
    else if(tok[1] == "binary_big_endian") format = 2;
  }
  if(format < 0) fail(path, "line 2: not a PLY format line: " + quote_token(line));

  std::vector<Ply_element> elements;
  bool ended = false;
  while(lr.next(line)) {
    split_tokens(line, tok);
    if(tok.empty()) fail(path, line_prefix(lr.number) + "empty line in the PLY header");
    if(tok[0] == "comment" || tok[0] == "obj_info") continue;
    if(tok[0] == "end_header") { ended = true; break; }
    if(tok[0] == "element") {
      long long n = 0;
      if(tok.size() != 3 || !parse_integer(tok[2], n) || n < 0)
        fail(path, line_prefix(lr.number) + "malformed PLY element line: " + quote_token(line));
      for(const Ply_element& e : elements)
        if(e.name == tok[1]) fail(path, line_prefix(lr.number) + "PLY element " + quote_token(tok[1]) + " is declared twice");
      elements.push_back(Ply_element{std::string(tok[1]), std::size_t(n), {}});
    } else if(tok[0] == "property") {
      if(elements.empty()) fail(path, line_prefix(lr.number) + "PLY property before any element");
      Ply_property p;
      bool ok;
      if(tok.size() == 5 && tok[1] == "list") {
        p.is_list = true;
        bool count_float;
        ok = ply_type(std::string(tok[2]), p.count_type, count_float, p.count_signed) && !count_float &&
             ply_type(std::string(tok[3]), p.type, p.is_float, p.is_signed);
        p.name = std::string(tok[4]);
      } else {
        ok = tok.size() == 3 && ply_type(std::string(tok[1]), p.type, p.is_float, p.is_signed);
        if(ok) p.name = std::string(tok[2]);
      }
      if(!ok) fail(path, line_prefix(lr.number) + "unsupported or malformed PLY property: " + quote_token(line));
      elements.back().properties.push_back(p);
    } else {
      fail(path, line_prefix(lr.number) + "unknown PLY header keyword " + quote_token(tok[0]));
    }
  }
  if(!ended) fail(path, "truncated PLY header (no end_header line)");

  // what CGAL will use
  const Ply_element* vertex_element = nullptr;
  const Ply_element* face_element = nullptr;
  for(const Ply_element& e : elements) {
    if(e.name == "vertex" || e.name == "vertices") {
      if(vertex_element) fail(path, "the PLY file has two vertex elements");
      vertex_element = &e;
    } else if(e.name == "face" || e.name == "faces") {
      if(face_element) fail(path, "the PLY file has two face elements");
      face_element = &e;
    }
  }
  if(!vertex_element || vertex_element->count == 0) fail(path, "the file has no vertices");
  if(!face_element || face_element->count == 0) {
    for(const Ply_element& e : elements)
      if(e.name == "tristrips")
        fail(path, "the file has no faces (PLY triangle strips, element 'tristrips', are not supported)");
    fail(path, "the file has no faces");
  }
  int xyz[3] = {-1, -1, -1};
  for(std::size_t k = 0; k < vertex_element->properties.size(); ++k) {
    const Ply_property& p = vertex_element->properties[k];
    for(int c = 0; c < 3; ++c)
      if(p.name == std::string(1, char('x' + c))) {
        if(p.is_list || !p.is_float)
          fail(path, "PLY vertex property '" + p.name + "' must be float or double (CGAL's PLY reader crashes on other types)");
        xyz[c] = int(k);
      }
  }
  for(int c = 0; c < 3; ++c)
    if(xyz[c] < 0) fail(path, std::string("the PLY vertices have no '") + char('x' + c) + "' property");
  int index_property = -1;
  for(const char* name : {"vertex_indices", "vertex_index"}) {
    for(std::size_t k = 0; k < face_element->properties.size() && index_property < 0; ++k) {
      const Ply_property& p = face_element->properties[k];
      if(p.name == name && p.is_list && !p.is_float && p.type == 4) index_property = int(k);
    }
    if(index_property >= 0) break;
  }
  if(index_property < 0)
    fail(path, "the PLY faces have no 'vertex_indices' (or 'vertex_index') list of int or uint");
  shape.vertices = vertex_element->count;
  shape.face_sizes.reserve((std::min)(face_element->count, std::size_t(1) << 20));

  // the data
  const bool little = (format == 1);
  Ply_tokens tokens(in, lr.number + 1);
  std::uintmax_t remaining = 0;
  if(format != 0) {
    const std::uintmax_t size = std::filesystem::file_size(path);
    remaining = size - std::uintmax_t(in.tellg());
  }
  auto where = [&](const Ply_element& e, std::size_t item) {
    return (format == 0 ? line_prefix(tokens.line) : std::string()) + e.name + " " + std::to_string(item);
  };
  auto truncated = [&](const Ply_element& e, std::size_t item) {
    fail(path, "truncated file: the header declares 'element " + e.name + " " + std::to_string(e.count) +
               "', the data ends in " + e.name + " " + std::to_string(item) + " (wrong counts in the header?)");
  };
  // reads one value; returns false at the end of the data
  auto read_value = [&](int size, bool is_float, bool is_signed, double& value, std::string& text) -> bool {
    if(format == 0) {
      if(!tokens.next()) return false;
      text = tokens.tok;
      if(is_float) {
        const Number r = parse_double(tokens.tok, value);
        if(r == Number::not_a_number) value = std::numeric_limits<double>::quiet_NaN(), text = "!" + text;
        else if(r != Number::ok) value = std::numeric_limits<double>::infinity();
      } else {
        long long v = 0;
        if(!parse_integer(tokens.tok, v)) { text = "!" + text; value = 0; }
        else value = double(v);
        (void)is_signed;
      }
      return true;
    }
    unsigned char b[8];
    if(remaining < std::uintmax_t(size) || !read_binary_value(in, size, little, b)) return false;
    remaining -= std::uintmax_t(size);
    value = binary_to_double(b, size, is_float, is_signed);
    text.clear();
    return true;
  };
  for(const Ply_element& e : elements) {
    const bool is_vertex = (&e == vertex_element), is_face = (&e == face_element);
    for(std::size_t item = 0; item < e.count; ++item) {
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& p = e.properties[k];
        double value = 0;
        std::string text;
        if(!p.is_list) {
          if(!read_value(p.type, p.is_float, p.is_signed, value, text)) truncated(e, item);
          if(!text.empty() && text[0] == '!')
            fail(path, where(e, item) + ": property '" + p.name + "' is " + quote_token(text.substr(1)) + ", not a number");
          if(!std::isfinite(value)) {
            if(is_vertex && (int(k) == xyz[0] || int(k) == xyz[1] || int(k) == xyz[2]))
              fail(path, where(e, item) + " has a non-finite coordinate" + (text.empty() ? std::string() : " " + quote_token(text)));
            if(format == 0)
              fail(path, where(e, item) + ": property '" + p.name + "' is " + quote_token(text) +
                         " (CGAL's PLY reader cannot read non-finite numbers)");
          }
          continue;
        }
        if(!read_value(p.count_type, false, p.count_signed, value, text)) truncated(e, item);
        if(!text.empty() && text[0] == '!')
          fail(path, where(e, item) + ": list count of '" + p.name + "' is " + quote_token(text.substr(1)) + ", not an integer");
        if(value < 0)
          fail(path, where(e, item) + ": negative list count " + std::to_string((long long)value) + " for '" + p.name + "'");
        const std::uintmax_t n = std::uintmax_t(value);
        if(format != 0 && n * std::uintmax_t(p.type) > remaining)
          fail(path, "truncated file: " + where(e, item) + ": list '" + p.name + "' declares " + std::to_string(n) +
                     " values, more than the bytes left (wrong counts in the header?)");
        const bool indices = is_face && int(k) == index_property;
        if(indices && n < 3)
          fail(path, where(e, item) + " has " + std::to_string(n) + " vertices (a face needs at least 3)");
        for(std::uintmax_t c = 0; c < n; ++c) {
          if(!read_value(p.type, p.is_float, p.is_signed, value, text))
            fail(path, "truncated file: " + e.name + " " + std::to_string(item) + ": list '" + p.name + "' declares " +
                       std::to_string(n) + " values, the data ends after " + std::to_string(c) +
                       " (wrong counts in the header?)");
          if(!text.empty() && text[0] == '!')
            fail(path, where(e, item) + ": " + quote_token(text.substr(1)) + " in list '" + p.name + "' is not a number");
          if(format == 0 && !std::isfinite(value))
            fail(path, where(e, item) + ": " + quote_token(text) + " in list '" + p.name +
                       "' (CGAL's PLY reader cannot read non-finite numbers)");
          if(indices && (value < 0 || value >= double(shape.vertices)))
            fail(path, where(e, item) + " refers to vertex " + std::to_string((long long)value) +
                       ", out of range [0, " + std::to_string(shape.vertices) + ")");
        }
        if(indices) {
          shape.face_sizes.push_back(std::size_t(n));
          shape.face_lines.push_back(format == 0 ? tokens.line : 0);
        }
      }
    }
  }
  if(format == 0) {
    if(tokens.next())
      fail(path, line_prefix(tokens.line) + "unexpected data " + quote_token(tokens.tok) +
                 " after the elements declared in the header (wrong counts in the header?)");
  } else {
    char c;
    while(in.get(c))
      if(!std::isspace(static_cast<unsigned char>(c)))
        fail(path, "unexpected data after the elements declared in the PLY header (wrong counts in the header?)");
  }
}

// ----- soup ----------------------------------------------------------------------------------

// Reads the file into a soup indexed like the file. Throws on any malformation.
template <class Point_3>
void read_checked_soup(const std::string& path, std::vector<Point_3>& points,
                       std::vector<std::vector<std::size_t> >& polygons, Soup_shape& shape)
{
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if(ec || !std::filesystem::exists(st)) fail(path, "cannot open the file: no such file");
  if(!std::filesystem::is_regular_file(st)) fail(path, "not a regular file");
  const std::string ext = lower_extension(path);
  if(ext != "off" && ext != "obj" && ext != "ply")
    fail(path, "unsupported file extension " + quote_token(ext.empty() ? std::string("(none)") : "." + ext) +
               " (supported: .off, .obj, .ply)");
  {
    std::ifstream probe = open_or_fail(path);
    char c;
    bool content = false;
    while(probe.get(c)) if(!std::isspace(static_cast<unsigned char>(c))) { content = true; break; }
    if(!content) fail(path, std::filesystem::file_size(path) == 0 ? "the file is empty" : "the file is empty (only white space)");
  }

  bool done = false;
  if(ext == "off") {
    const Off_header h = scan_off(path, shape);
    if(h.binary) { read_binary_off(path, h, points, polygons, shape); done = true; }
    else {
      if(h.vertices == 0) fail(path, "the file has no vertices");
      if(h.faces == 0) fail(path, "the file has no faces");
    }
  } else if(ext == "obj") {
    scan_obj(path, shape);
  } else {
    scan_ply(path, shape);
  }

  if(!done) {
    bool ok = false;
    try {
      ok = CGAL::IO::read_polygon_soup(path, points, polygons);
    } catch(const std::exception& e) {
      fail(path, std::string("CGAL's reader failed: ") + e.what());
    }
    if(!ok) fail(path, "CGAL's " + ext + " reader could not read the file (unsupported variant of the format?)");
    if(points.size() != shape.vertices)
      fail(path, "CGAL's reader found " + std::to_string(points.size()) + " vertices, the file has " +
                 std::to_string(shape.vertices));
    if(polygons.size() != shape.face_sizes.size())
      fail(path, "CGAL's reader found " + std::to_string(polygons.size()) + " faces, the file has " +
                 std::to_string(shape.face_sizes.size()));
    for(std::size_t f = 0; f < polygons.size(); ++f)
      if(polygons[f].size() != shape.face_sizes[f])
        fail(path, face_where(shape, f) + "CGAL's reader read face " + std::to_string(f) + " with " +
                   std::to_string(polygons[f].size()) + " vertices instead of " + std::to_string(shape.face_sizes[f]));
  }
  // safety net, whatever the reader
  for(std::size_t i = 0; i < points.size(); ++i) {
    const Point_3& p = points[i];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    if(polygons[f].size() < 3)
      fail(path, face_where(shape, f) + "face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) +
                 " vertices (a face needs at least 3)");
    for(std::size_t id : polygons[f])
      if(id >= points.size())
        fail(path, face_where(shape, f) + "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                   ", out of range [0, " + std::to_string(points.size()) + ")");
  }
}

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

} // namespace Reeb_graph_io_internal

/*!
\ingroup PkgReebGraphRef
Reads the mesh file `path` (`.off`, `.obj` or `.ply`) into `mesh`, repairing it into a valid,
oriented, manifold triangle mesh, or throws `CGAL::Reeb_graph_error` with a one-line message
`"<path>: <problem>"`.

`mesh` is cleared first (with its property maps). Afterwards `mesh` holds the file vertices
used by some kept face, in file order, then the copies made by the repair; the vertex property
map `"v:input_id"` (`std::size_t`) holds, for every vertex, the index of the file vertex it
comes from. The result satisfies `CGAL::is_valid_polygon_mesh()`, `CGAL::is_triangle_mesh()`
and has no non-manifold vertex, so `check_reeb_graph_input()` accepts it.

Errors (the file is rejected): no such file, not a regular file, unsupported extension, empty
file, wrong or missing header, truncated file, counts in the header that disagree with the
data, anything that is not a number where a number is expected, a face with fewer than 3
vertices, a vertex index out of range, a NaN or infinite coordinate, no vertices, no faces, no
face left after dropping the faces with a repeated vertex and the duplicate faces.

Repairs (counted in the report, with one warning line each): polygons triangulated, faces with
a repeated vertex dropped, duplicate triangles dropped, zero-area triangles kept, unused
vertices dropped, faces flipped to a consistent orientation (in each connected component the
orientation of the majority of the faces is kept), vertices duplicated at non-manifold
vertices and edges, non-orientable components cut open.

\tparam Point_3 the point type of the mesh, e.g. `Exact_predicates_inexact_constructions_kernel::Point_3`
*/
template <class Point_3>
Mesh_input_report read_mesh_for_reeb_graph(const std::string& path, CGAL::Surface_mesh<Point_3>& mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  namespace I = Reeb_graph_io_internal;
  typedef std::vector<std::size_t> Polygon;

  Mesh_input_report report;
  std::vector<Point_3> points;
  std::vector<Polygon> polygons;
  I::Soup_shape shape;
  I::read_checked_soup(path, points, polygons, shape);
  report.file_vertices = points.size();
  report.file_faces = polygons.size();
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
    std::unordered_set<std::pair<std::size_t, std::size_t>, I::Pair_hash> edges;
    bool any_polygon = false;
    for(const Polygon& p : kept) if(p.size() > 3) { any_polygon = true; break; }
    if(any_polygon)
      for(const Polygon& p : kept)
        for(std::size_t j = 0; j < p.size(); ++j) edges.insert(I::undirected(p[j], p[(j + 1) % p.size()]));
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
            if(edges.count(I::undirected(p[s], p[(s + i) % n]))) free = false;
          if(free) { start = s; break; }
        }
      }
      for(std::size_t i = 2; i + 1 < n; ++i) edges.insert(I::undirected(p[start], p[(start + i) % n]));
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
    std::unordered_map<std::array<std::size_t, 3>, std::size_t, I::Triple_hash> seen;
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
    I::fail(path, "no usable face left: " + I::plural(report.file_faces, "face", "faces") + " dropped (" +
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
  I::Orientation_log log;
  I::Orientation_visitor visitor;
  visitor.log = &log;
  try {
    PMP::orient_polygon_soup(points, triangles, CGAL::parameters::visitor(visitor));
  } catch(const std::exception& e) {
    I::fail(path, std::string("orienting the faces failed: ") + e.what());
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
    std::unordered_map<std::pair<std::size_t, std::size_t>, std::size_t, I::Pair_hash> edge_face;
    edge_face.reserve(triangles.size() * 2);
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(std::size_t j = 0; j < 3; ++j) {
        const auto ins = edge_face.emplace(I::undirected(triangles[t][j], triangles[t][(j + 1) % 3]), t);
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
    std::unordered_map<std::pair<std::size_t, std::size_t>, Use, I::Pair_hash> uses;
    uses.reserve(triangles.size() * 2);
    for(const Polygon& t : triangles)
      for(std::size_t j = 0; j < 3; ++j) {
        const std::size_t a = input_id[t[j]], b = input_id[t[(j + 1) % 3]];
        Use& u = uses[I::undirected(a, b)];
        ++u.faces;
        u.direction += (a < b) ? 1 : -1;
      }
    for(const auto& e : uses)
      if(e.second.faces == 2 && e.second.direction != 0 && !log.non_manifold_edges.count(e.first)) ++cut_edges;
  }
  report.orientable = (cut_edges == 0);

  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles))
    I::fail(path, "could not repair the surface into an oriented manifold (orient_polygon_soup left a non-manifold configuration)");

  // 6. the mesh
  mesh.clear();
  try {
    PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  } catch(const std::exception& e) {
    I::fail(path, std::string("building the mesh failed: ") + e.what());
  }
  if(mesh.number_of_vertices() != points.size() || mesh.number_of_faces() != triangles.size() ||
     !CGAL::is_valid_polygon_mesh(mesh))
    I::fail(path, "building the mesh failed (the repaired soup is not a valid polygon mesh)");
  typedef typename CGAL::Surface_mesh<Point_3>::Vertex_index Vertex_index;
  auto ids = mesh.template add_property_map<Vertex_index, std::size_t>("v:input_id", 0).first;
  for(std::size_t v = 0; v < points.size(); ++v) ids[Vertex_index(static_cast<typename CGAL::Surface_mesh<Point_3>::size_type>(v))] = input_id[v];

  // 7. warnings
  using I::plural;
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
    report.warnings.push_back("kept " + plural(report.zero_area_faces, "zero-area face", "zero-area faces") +
                              " (first: face " + std::to_string(first_zero_area) + "); they only carry topology");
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
  return report;
}

/*!
\ingroup PkgReebGraphRef
Reads a time-varying function: one line per vertex (in file order), one column per frame,
numbers separated by white space; blank lines and lines starting with `#` are ignored.
Returns the columns (`result[frame][vertex]`). Every line must have the same number of
columns (`expected_columns`, when not 0); errors (garbage, NaN, infinity, a wrong number of lines) name the line.
*/
inline std::vector<std::vector<double> > read_scalar_columns(const std::string& path, std::size_t expected_count,
                                                             std::size_t expected_columns = 0)
{
  namespace I = Reeb_graph_io_internal;
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if(ec || !std::filesystem::exists(st)) I::fail(path, "cannot open the scalars file: no such file");
  if(!std::filesystem::is_regular_file(st)) I::fail(path, "not a regular file");
  std::ifstream in = I::open_or_fail(path);
  I::Line_reader lr(in);
  std::string line;
  std::vector<std::string_view> tok;
  std::vector<std::vector<double> > columns;
  std::size_t rows = 0;
  while(lr.next(line)) {
    I::split_tokens(line, tok);
    if(tok.empty() || tok[0][0] == '#') continue;
    if(columns.empty()) {
      columns.resize(expected_columns ? expected_columns : tok.size());
      for(auto& c : columns) c.reserve((std::min)(expected_count, std::size_t(1) << 20));
    }
    if(tok.size() != columns.size())
      I::fail(path, I::line_prefix(lr.number) + (columns.size() == 1 ? std::string("expected one number")
                    : "expected " + std::to_string(columns.size()) + " numbers") + ", found " + I::quote_token(line));
    for(std::size_t c = 0; c < tok.size(); ++c) {
      double v = 0;
      switch(I::parse_double(tok[c], v)) {
        case I::Number::not_a_number: I::fail(path, I::line_prefix(lr.number) + I::quote_token(tok[c]) + " is not a number");
        case I::Number::nan: I::fail(path, I::line_prefix(lr.number) + "NaN value " + I::quote_token(tok[c]));
        case I::Number::inf: I::fail(path, I::line_prefix(lr.number) + "infinite value " + I::quote_token(tok[c]));
        case I::Number::ok: break;
      }
      columns[c].push_back(v);
    }
    ++rows;
  }
  if(in.bad()) I::fail(path, "read error");
  if(rows != expected_count)
    I::fail(path, "scalars file has " + std::to_string(rows) + " values, the mesh has " +
                  std::to_string(expected_count) + " vertices");
  return columns;
}

/*!
\ingroup PkgReebGraphRef
Reads a file of per-vertex scalars: one number per line; blank lines and lines whose first
non-blank character is `#` are ignored. Throws `CGAL::Reeb_graph_error`, naming the file and
the line, for a line that is not exactly one number, for NaN and for infinite values
(including overflows such as `1e999`), and when the number of values is not
`expected_count` (`"<path>: scalars file has 10 values, the mesh has 12 vertices"`).
Numbers are read independently of the locale (`.` is the decimal point).
*/
inline std::vector<double> read_scalars(const std::string& path, std::size_t expected_count)
{
  std::vector<std::vector<double> > columns = read_scalar_columns(path, expected_count, 1);
  if(columns.empty()) columns.emplace_back();
  return std::move(columns.front());
}

/*!
\ingroup PkgReebGraphRef
Checks a mesh given directly to the Reeb graph functions (not read with
`read_mesh_for_reeb_graph()`): it must have a face, be a valid polygon mesh
(`CGAL::is_valid_polygon_mesh()`, checked only when the mesh has no isolated vertex since that
function rejects them), be a pure triangle mesh (`CGAL::is_triangle_mesh()`) and have no
non-manifold vertex (`CGAL::Polygon_mesh_processing::is_non_manifold_vertex()`; the vertices
are found with the linear-time `non_manifold_vertices()`). Isolated vertices (on no face) are
allowed: they belong to no arc of the Reeb graph. Throws `CGAL::Reeb_graph_error` otherwise; the message names
the first offending face or vertex by its index in the mesh's vertex (face) index map.
The cost is linear in the size of the mesh.

\tparam Mesh a model of `FaceListGraph` and `HalfedgeListGraph`
*/
template <class Mesh>
void check_reeb_graph_input(const Mesh& mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  const std::string what = "invalid Reeb graph input: ";

  if(num_vertices(mesh) == 0) throw Reeb_graph_error(what + "the mesh is empty");
  if(num_faces(mesh) == 0) throw Reeb_graph_error(what + "the mesh has no faces");
  // CGAL::is_valid_polygon_mesh() rejects isolated vertices, which the Reeb graph allows
  bool has_isolated_vertex = false;
  for(vertex_descriptor v : vertices(mesh))
    if(halfedge(v, mesh) == GT::null_halfedge()) { has_isolated_vertex = true; break; }
  if(!has_isolated_vertex && !CGAL::is_valid_polygon_mesh(mesh))
    throw Reeb_graph_error(what + "the mesh is not a valid polygon mesh (CGAL::is_valid_polygon_mesh() fails)");
  if(!CGAL::is_triangle_mesh(mesh)) {
    auto fim = CGAL::get_initialized_face_index_map(mesh);
    std::size_t first = (std::numeric_limits<std::size_t>::max)(), degree = 0;
    for(face_descriptor f : faces(mesh)) {
      std::size_t d = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) { (void)h; ++d; }
      const std::size_t i = std::size_t(get(fim, f));
      if(d != 3 && i < first) { first = i; degree = d; }
    }
    throw Reeb_graph_error(what + "the mesh is not a pure triangle mesh (face " + std::to_string(first) + " has " +
                           std::to_string(degree) + " vertices)");
  }
  std::vector<halfedge_descriptor> umbrellas;
  PMP::non_manifold_vertices(mesh, std::back_inserter(umbrellas));
  if(!umbrellas.empty()) {
    auto vim = CGAL::get_initialized_vertex_index_map(mesh);
    std::vector<std::size_t> indices;
    vertex_descriptor first_v = target(umbrellas.front(), mesh);
    for(halfedge_descriptor h : umbrellas) {
      indices.push_back(std::size_t(get(vim, target(h, mesh))));
      if(indices.back() < indices.front()) { std::swap(indices.front(), indices.back()); first_v = target(h, mesh); }
    }
    // the linear search above finds the candidates, the documented predicate confirms the first
    CGAL_assertion(PMP::is_non_manifold_vertex(first_v, mesh));
    (void)first_v;
    std::sort(indices.begin(), indices.end());
    const std::size_t distinct = std::size_t(std::unique(indices.begin(), indices.end()) - indices.begin());
    throw Reeb_graph_error(what + "vertex " + std::to_string(indices.front()) + " is non-manifold (" +
                           std::to_string(distinct) + " non-manifold " + (distinct == 1 ? "vertex" : "vertices") +
                           " in all)");
  }
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_READ_MESH_H
