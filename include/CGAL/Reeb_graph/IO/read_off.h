// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OFF files (ASCII and Geomview binary) read in one streaming pass into an indexed soup, with
// every check of doc/Reeb_graph/input_outcomes.md.

#ifndef CGAL_REEB_GRAPH_IO_READ_OFF_H
#define CGAL_REEB_GRAPH_IO_READ_OFF_H

#include <CGAL/Reeb_graph/IO/parse_text.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Reeb_graph_io_internal {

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
// [0, 255] (or [0, 1] for fractions) is converted to unsigned char, which is undefined. The
// files it would misread are refused, so that the outcome does not depend on the reader: the
// values after the coordinates (tok[first...]) must be 0, 1, 3 or 4 finite numbers: an index
// in [0, INT_MAX], or r g b [a] with r g b integers in [0, 255] or all in [0, 1].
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

// The keyword line: which variant of OFF, or an error for the variants that are not read.
inline Off_header read_off_keyword(const std::string& path, std::size_t line, std::string_view keyword)
{
  Off_header h;
  std::size_t j = 0;
  // CGAL 5.5's OFF reader mishandles texture coordinates (an uninitialized color index):
  // refused, as CGAL would read out of bounds
  if(keyword.substr(0, 2) == "ST")
    fail(path, line_prefix(line) + "OFF with texture coordinates (" + quote_token(keyword) + ") is not supported");
  if(j < keyword.size() && keyword[j] == 'C') { h.colors = true; ++j; }
  if(j < keyword.size() && keyword[j] == 'N') { h.normals = true; ++j; }
  if(j < keyword.size() && keyword[j] == '4') { h.homogeneous = true; ++j; }
  const bool n_dimensional = (j < keyword.size() && keyword[j] == 'n');
  if(n_dimensional) ++j;
  h.has_prefix = (j != 0);
  const std::string_view rest = keyword.substr(j);
  if(rest == "SKEL")
    fail(path, line_prefix(line) + "SKEL files are not supported (they have no faces)");
  if(rest != "OFF")
    fail(path, line_prefix(line) + "not an OFF file (the first word is " + quote_token(keyword) + ", expected OFF)");
  if(n_dimensional)
    fail(path, line_prefix(line) + "n-dimensional OFF (" + quote_token(keyword) + ") is not supported");
  // CGAL 5.5's header parser takes a digit as the second letter for a missing header
  if(keyword.size() > 1 && std::isdigit(static_cast<unsigned char>(keyword[1])))
    fail(path, line_prefix(line) + quote_token(keyword) + " is not supported (CGAL's OFF reader refuses a digit as the second letter of the keyword)");
  return h;
}

// The counts 'vertices faces edges', on the keyword line or the next lines; nothing may follow
// them on their line. Sets h.binary (and returns at once) for "OFF BINARY".
inline void read_off_counts(const std::string& path, Line_reader& lr, std::string_view& line,
                            std::vector<std::string_view>& tok, Off_header& h)
{
  std::vector<long long> counts;
  std::size_t k = 1;
  for(;;) {
    for(; k < tok.size() && counts.size() < 3; ++k) {
      if(counts.empty() && tok[k] == "BINARY") {
        if(k + 1 != tok.size())
          fail(path, line_prefix(lr.number) + "unexpected " + quote_token(tok[k + 1]) + " after OFF BINARY");
        h.binary = true;
        return;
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
  // CGAL 5.5's header reader computes 2 * edges in int (and int(2.1 * (vertices + faces + 10)),
  // checked at the end, once the file is known to hold that many elements)
  if(counts[2] > (std::numeric_limits<int>::max)() / 2)
    fail(path, line_prefix(lr.number) + "the edge count " + std::to_string(counts[2]) +
               " is too large (CGAL's OFF reader overflows above 1073741823; it is not used, 0 is fine)");
  h.vertices = std::size_t(counts[0]);
  h.faces = std::size_t(counts[1]);
}

// One vertex line: the coordinates (divided by w for 4OFF), then the normals and colors checked.
template <class Point_3>
void read_off_vertex(const std::string& path, std::size_t line, std::size_t i, const Off_header& h,
                     std::string_view keyword, const std::vector<std::string_view>& tok,
                     bool& colored, std::vector<Point_3>& points)
{
  const std::size_t coords = h.homogeneous ? 4 : 3;
  const std::size_t normals = h.normals ? coords : 0;   // CGAL reads 3 (4 with 4) normal values
  if(tok.size() < coords)
    fail(path, line_prefix(line) + "vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) +
               " numbers, expected " + std::to_string(coords) + " coordinates");
  double d[4] = {0, 0, 0, 1};
  for(std::size_t c = 0; c < coords; ++c) {
    const Number r = parse_double(tok[c], d[c]);
    if(r == Number::not_a_number)
      fail(path, line_prefix(line) + "vertex " + std::to_string(i) + ": " + quote_token(tok[c]) + " is not a number");
    if(r != Number::ok)
      fail(path, line_prefix(line) + "vertex " + std::to_string(i) + " has a non-finite coordinate " + quote_token(tok[c]));
    if(c == 3 && d[3] == 0)
      fail(path, line_prefix(line) + "vertex " + std::to_string(i) +
                 " has the homogeneous coordinate w = 0 (a point at infinity, non-finite coordinates)");
  }
  if(tok.size() < coords + normals)
    fail(path, line_prefix(line) + "vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) +
               " numbers, expected " + std::to_string(coords) + " coordinates and " + std::to_string(normals) +
               " normal values (" + quote_token(keyword) + ")");
  if(h.colors) {
    for(std::size_t c = coords; c < coords + normals; ++c) {
      double n;
      if(parse_double(tok[c], n) != Number::ok)
        fail(path, line_prefix(line) + "vertex " + std::to_string(i) + ": normal value " + quote_token(tok[c]) +
                   " is not a finite number");
    }
    if(check_off_color(path, line, "vertex " + std::to_string(i), tok, coords + normals, colored) != 0)
      colored = true;
  }
  // as CGAL's reader: x / w, y / w, z / w (w = 1 without 4)
  const double x = d[0] / d[3], y = d[1] / d[3], z = d[2] / d[3];
  if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  points.emplace_back(x, y, z);
}

// One face line: 'n i1 ... in [color]'.
template <class Point_3>
void read_off_face(const std::string& path, std::size_t line, std::size_t f, const Off_header& h,
                   const std::vector<std::string_view>& tok, bool& colored, Indexed_soup<Point_3>& soup)
{
  long long n = 0;
  if(!parse_integer(tok[0], n) || n < 0)
    fail(path, line_prefix(line) + "face " + std::to_string(f) + ": expected a vertex count, found " +
               quote_token(tok[0]) + " (wrong counts in the header?)");
  if(n < 3)
    fail(path, line_prefix(line) + "face " + std::to_string(f) + " has " + std::to_string(n) +
               " vertices (a face needs at least 3; wrong counts in the header?)");
  if(std::size_t(n) > tok.size() - 1)
    fail(path, line_prefix(line) + "face " + std::to_string(f) + " declares " + std::to_string(n) +
               " vertices but lists " + std::to_string(tok.size() - 1) +
               " (truncated file or wrong counts in the header?)");
  for(std::size_t c = 1; c <= std::size_t(n); ++c) {
    long long id = 0;
    if(!parse_integer(tok[c], id))
      fail(path, line_prefix(line) + "face " + std::to_string(f) + ": " + quote_token(tok[c]) +
                 " is not a vertex index (wrong counts in the header?)");
    if(id < 0 || std::size_t(id) >= h.vertices)
      fail(path, line_prefix(line) + "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                 ", out of range [0, " + std::to_string(h.vertices) + ")");
    soup.corners.push_back(std::uint32_t(id));
  }
  if(h.colors && check_off_color(path, line, "face " + std::to_string(f), tok, std::size_t(n) + 1, colored) != 0)
    colored = true;
  soup.end_face(std::size_t(n));
}

// The usual lines of a plain OFF file (no colors, normals or w), parsed without splitting them
// into tokens; false, with nothing added, for any other line, which then takes the complete
// path above.
template <class Point_3>
bool read_plain_off_vertex(std::string_view line, std::vector<Point_3>& points)
{
  const char* p = line.data();
  const char* const end = p + line.size();
  double x, y, z;
  if(!next_plain_double(p, end, x) || !next_plain_double(p, end, y) || !next_plain_double(p, end, z)) return false;
  points.emplace_back(x, y, z);   // CGAL ignores what follows the coordinates
  return true;
}

template <class Point_3>
bool read_plain_off_face(std::string_view line, std::size_t vertices, Indexed_soup<Point_3>& soup)
{
  const char* p = line.data();
  const char* const end = p + line.size();
  std::uint64_t n = 0;
  if(!next_plain_index(p, end, n) || n < 3 || n > 64) return false;
  const std::size_t first = soup.corners.size();
  for(std::uint64_t c = 0; c < n; ++c) {
    std::uint64_t id = 0;
    if(!next_plain_index(p, end, id) || id >= vertices) { soup.corners.resize(first); return false; }
    soup.corners.push_back(std::uint32_t(id));
  }
  soup.end_face(std::size_t(n));   // CGAL ignores what follows the indices
  return true;
}

template <class Point_3>
void read_binary_off(const std::string& path, const Off_header& h, Indexed_soup<Point_3>& soup,
                     const Reeb_graph_read_progress& progress);

// Reads an OFF file the way CGAL's reader would read it: a header, then one vertex per line,
// then one face per line; '#' starts a comment. Nothing is allocated from a count of the file
// (a header may declare 2e9 vertices in a 20-byte file).
template <class Point_3>
void read_off(const std::string& path, Indexed_soup<Point_3>& soup, const Reeb_graph_read_progress& progress)
{
  Line_reader lr(path, progress);
  std::string_view line;
  std::vector<std::string_view> tok;
  if(!lr.next_content(line, tok, '#'))
    fail(path, "the file is empty (only blank or comment lines, no OFF header)");
  const std::string keyword(tok[0]);
  Off_header h = read_off_keyword(path, lr.number, keyword);
  read_off_counts(path, lr, line, tok, h);
  if(h.binary) { read_binary_off(path, h, soup, progress); return; }
  const std::size_t header_line = lr.number;

  // the counts are only trusted as far as the file can hold them: a vertex line has at least
  // 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n")
  const std::uintmax_t bytes = lr.bytes_left();
  soup.points.reserve(std::size_t((std::min)(std::uintmax_t(h.vertices), bytes / 6)));
  bool vertex_colored = false, face_colored = false;
  const bool plain = !h.colors && !h.normals && !h.homogeneous;
  for(std::size_t i = 0; i < h.vertices; ++i) {
    if(!lr.next_nonblank(line, '#'))
      fail(path, "truncated file: the header declares " + std::to_string(h.vertices) +
                 " vertices, the file ends after " + std::to_string(i) + " (line " +
                 std::to_string(lr.number) + "; wrong counts in the header?)");
    if(plain && read_plain_off_vertex(line, soup.points)) continue;
    split_tokens(line, tok);
    read_off_vertex(path, lr.number, i, h, keyword, tok, vertex_colored, soup.points);
  }
  soup.corners.reserve(3 * std::size_t((std::min)(std::uintmax_t(h.faces), bytes / 8)));
  for(std::size_t f = 0; f < h.faces; ++f) {
    if(!lr.next_nonblank(line, '#'))
      fail(path, "truncated file: the header declares " + std::to_string(h.faces) +
                 " faces, the file ends after " + std::to_string(f) + " (line " +
                 std::to_string(lr.number) + "; wrong counts in the header?)");
    if(!h.colors && read_plain_off_face(line, h.vertices, soup)) continue;
    split_tokens(line, tok);
    read_off_face(path, lr.number, f, h, tok, face_colored, soup);
  }
  if(lr.next_content(line, tok, '#'))
    fail(path, line_prefix(lr.number) + "unexpected data after the " + std::to_string(h.faces) +
               " faces declared in the header (wrong counts in the header?)");
  if(h.vertices + h.faces > 1000000000)
    fail(path, line_prefix(header_line) + "more than 10^9 vertices and faces together: too large for CGAL's OFF reader");
  if(h.vertices == 0) fail(path, "the file has no vertices");
  if(h.faces == 0) fail(path, "the file has no faces");
}

inline bool read_be_int32(Line_reader& in, std::int32_t& v)
{
  unsigned char b[4];
  if(!in.read_bytes(b, 4)) return false;
  v = std::int32_t((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
  return true;
}

inline bool read_be_float32(Line_reader& in, float& f)
{
  std::int32_t v;
  if(!read_be_int32(in, v)) return false;
  const std::uint32_t u = std::uint32_t(v);
  std::memcpy(&f, &u, 4);
  return true;
}

// Binary OFF (Geomview): "OFF BINARY\n", int32 V F E, V x 3 float32, then per face: int32 n,
// n int32 indices, int32 k, k float32 colors. All big-endian. (CGAL 5.5's reader does not skip
// the color count that ends each face, which its own writer writes, and misreads every face
// after the first.)
template <class Point_3>
void read_binary_off(const std::string& path, const Off_header& h, Indexed_soup<Point_3>& soup,
                     const Reeb_graph_read_progress& progress)
{
  if(h.has_prefix)
    fail(path, "binary OFF with colors, normals, texture or homogeneous coordinates is not supported");
  Line_reader in(path, progress);
  // the data starts after the first line that holds BINARY
  std::string_view line;
  for(;;) {
    if(!in.next(line)) fail(path, "truncated binary OFF header");
    if(line.find("BINARY") != std::string_view::npos) break;
  }
  std::int32_t nv, nf, ne;
  if(!read_be_int32(in, nv) || !read_be_int32(in, nf) || !read_be_int32(in, ne))
    fail(path, "truncated binary OFF header (no counts)");
  if(nv < 0 || nf < 0)
    fail(path, "binary OFF header declares a negative count (" + std::to_string(nv) + " vertices, " +
               std::to_string(nf) + " faces)");
  const std::uintmax_t left = in.bytes_left();
  if(std::uintmax_t(nv) * 12 + std::uintmax_t(nf) * 20 > left)
    fail(path, "truncated file: the binary OFF header declares " + std::to_string(nv) + " vertices and " +
               std::to_string(nf) + " faces, more than the " + std::to_string(left) + " bytes that follow");
  soup.points.reserve(std::size_t(nv));
  for(std::int32_t i = 0; i < nv; ++i) {
    float x, y, z;
    if(!read_be_float32(in, x) || !read_be_float32(in, y) || !read_be_float32(in, z))
      fail(path, "truncated file: the binary OFF data ends in vertex " + std::to_string(i));
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
    soup.points.emplace_back(x, y, z);
  }
  soup.corners.reserve(3 * std::size_t(nf));
  for(std::int32_t f = 0; f < nf; ++f) {
    std::int32_t n;
    if(!read_be_int32(in, n)) fail(path, "truncated file: the binary OFF data ends before face " + std::to_string(f));
    if(n < 3) fail(path, "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (a face needs at least 3)");
    if(std::uintmax_t(n) * 4 + 4 > in.bytes_left())
      fail(path, "truncated file: face " + std::to_string(f) + " declares " + std::to_string(n) +
                 " vertices, more than the bytes left");
    for(std::int32_t c = 0; c < n; ++c) {
      std::int32_t id;
      if(!read_be_int32(in, id)) fail(path, "truncated file: the binary OFF data ends in face " + std::to_string(f));
      if(id < 0 || id >= nv)
        fail(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                   ", out of range [0, " + std::to_string(nv) + ")");
      soup.corners.push_back(std::uint32_t(id));
    }
    std::int32_t ncolors;
    if(!read_be_int32(in, ncolors)) fail(path, "truncated file: the binary OFF data ends in face " + std::to_string(f));
    if(ncolors < 0 || ncolors > 4)
      fail(path, "face " + std::to_string(f) + ": bad color count " + std::to_string(ncolors) +
                 " (expected 0 to 4; wrong counts in the header?)");
    for(std::int32_t c = 0; c < ncolors; ++c) {
      float ignored;
      if(!read_be_float32(in, ignored)) fail(path, "truncated file: the binary OFF data ends in face " + std::to_string(f));
    }
    soup.end_face(std::size_t(n));
  }
  if(!in.only_space_left())
    fail(path, "unexpected data after the " + std::to_string(nf) +
               " faces declared in the binary OFF header (wrong counts in the header?)");
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_READ_OFF_H
