// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OBJ files read in one streaming pass into an indexed soup, with the rules of CGAL's OBJ
// reader and every check of doc/Reeb_graph/input_outcomes.md.

#ifndef CGAL_REEB_GRAPH_IO_READ_OBJ_H
#define CGAL_REEB_GRAPH_IO_READ_OBJ_H

#include <CGAL/Reeb_graph/IO/parse_text.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Reeb_graph_io_internal {

// The statements CGAL's OBJ reader ignores (any other than v, f and l is an error).
inline bool is_ignored_obj_statement(std::string_view s)
{
  static const char* const ignored[] = {
    "vt", "vn", "vp", "bevel", "lod", "ctech", "c_interp", "usemap", "usemtl", "stech", "d_interp",
    "mtllib", "shadow_obj", "trace_obj", "o", "g", "s", "p", "cstype", "deg", "step", "bmat", "con",
    "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1",
    "curv2d_1", "surf_2", "q0_2", "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res" };
  for(const char* k : ignored) if(s == k) return true;
  return false;
}

// Positive references are checked at the end: CGAL resolves them against the final count.
struct Obj_highest_reference
{
  std::size_t index = 0, line = 0, face = 0;
};

template <class Point_3>
void read_obj_vertex(const std::string& path, std::size_t line, const std::vector<std::string_view>& tok,
                     std::vector<Point_3>& points)
{
  const std::size_t nv = points.size();
  if(tok.size() < 4)
    fail(path, line_prefix(line) + "vertex " + std::to_string(nv) + " has " + std::to_string(tok.size() - 1) +
               " coordinates, expected 3");
  double d[3];
  for(std::size_t c = 1; c <= 3; ++c) {
    const Number r = parse_double(tok[c], d[c - 1]);
    if(r == Number::not_a_number)
      fail(path, line_prefix(line) + "vertex " + std::to_string(nv) + ": " + quote_token(tok[c]) + " is not a number");
    if(r != Number::ok)
      fail(path, line_prefix(line) + "vertex " + std::to_string(nv) + " has a non-finite coordinate " + quote_token(tok[c]));
  }
  check_vertex_count(path, nv + 1);
  points.emplace_back(d[0], d[1], d[2]);
}

// 'f' followed by references 'i', 'i/t', 'i/t/n' or 'i//n'; i is 1-based, or relative when
// negative (-1 is the last vertex read).
template <class Point_3>
void read_obj_face(const std::string& path, std::size_t line_number, std::string_view line,
                   const std::vector<std::string_view>& tok, Indexed_soup<Point_3>& soup, Obj_highest_reference& highest)
{
  const std::size_t f = soup.faces, nv = soup.points.size();
  if(line.find('\t') != std::string_view::npos)
    fail(path, line_prefix(line_number) + "face " + std::to_string(f) +
               " is tab-separated (CGAL's OBJ reader needs spaces between vertex references)");
  if(tok.size() < 4)
    fail(path, line_prefix(line_number) + "face " + std::to_string(f) + " has " + std::to_string(tok.size() - 1) +
               " vertices (a face needs at least 3)");
  for(std::size_t c = 1; c < tok.size(); ++c) {
    const std::string_view ref = tok[c].substr(0, tok[c].find('/'));
    long long id = 0;
    if(!parse_integer(ref, id) || tok[c].size() > 255)
      fail(path, line_prefix(line_number) + "face " + std::to_string(f) + ": " + quote_token(tok[c]) + " is not a vertex reference");
    if(id == 0)
      fail(path, line_prefix(line_number) + "face " + std::to_string(f) + " refers to vertex 0 (OBJ indices start at 1)");
    if(id < 0) {
      if(std::size_t(-id) > nv)
        fail(path, line_prefix(line_number) + "face " + std::to_string(f) + ": relative reference " + std::to_string(id) +
                   " is out of range (only " + plural(nv, "vertex", "vertices") + " before it)");
      soup.corners.push_back(std::uint32_t(nv - std::size_t(-id)));
    } else {
      if(std::size_t(id) > highest.index) { highest.index = std::size_t(id); highest.line = line_number; highest.face = f; }
      // checked at the end; a reference past 2^32 fails there too, so it may wrap here
      soup.corners.push_back(std::uint32_t(std::size_t(id) - 1));
    }
  }
  soup.end_face(tok.size() - 1);
}

// The usual statements, "v x y z" and "f i j k ..." with positive references (possibly with
// '/t/n' parts), parsed without splitting the line into tokens; false, with nothing added, for
// any other line, which then takes the complete path above.
template <class Point_3>
bool read_plain_obj_line(std::string_view line, std::size_t line_number, Indexed_soup<Point_3>& soup,
                         Obj_highest_reference& highest)
{
  const char* p = line.data();
  const char* const end = p + line.size();
  while(p != end && is_space(*p)) ++p;
  if(end - p < 2 || (p[0] != 'v' && p[0] != 'f') || p[1] != ' ') return false;
  if(*p++ == 'v') {
    double x, y, z;
    if(!next_plain_double(p, end, x) || !next_plain_double(p, end, y) || !next_plain_double(p, end, z)) return false;
    if(soup.points.size() >= std::size_t((std::numeric_limits<std::uint32_t>::max)())) return false;
    soup.points.emplace_back(x, y, z);   // CGAL ignores what follows the coordinates
    return true;
  }
  if(std::memchr(line.data(), '\t', line.size()) != nullptr) return false;
  const std::size_t first = soup.corners.size();
  Obj_highest_reference h = highest;
  for(;;) {
    while(p != end && is_space(*p)) ++p;
    if(p == end) break;
    const char* token = p;
    std::uint64_t id = 0;
    while(p != end && p - token < 18 && *p >= '0' && *p <= '9') id = 10 * id + std::uint64_t(*p++ - '0');
    if(p == token || id == 0 || (p != end && !is_space(*p) && *p != '/')) { soup.corners.resize(first); return false; }
    while(p != end && !is_space(*p)) ++p;   // the '/t/n' part
    if(p - token > 255) { soup.corners.resize(first); return false; }
    if(std::size_t(id) > h.index) { h.index = std::size_t(id); h.line = line_number; h.face = soup.faces; }
    soup.corners.push_back(std::uint32_t(id - 1));
  }
  if(soup.corners.size() - first < 3) { soup.corners.resize(first); return false; }
  highest = h;
  soup.end_face(soup.corners.size() - first);
  return true;
}

// Reads an OBJ file with the rules of CGAL's reader: one statement per line, the statements it
// ignores, the statements it rejects.
template <class Point_3>
void read_obj(const std::string& path, Indexed_soup<Point_3>& soup, const Reeb_graph_read_progress& progress)
{
  Line_reader lr(path, progress);
  std::string_view line;
  std::vector<std::string_view> tok;
  Obj_highest_reference highest;
  while(lr.next(line)) {
    if(read_plain_obj_line(line, lr.number, soup, highest)) continue;
    split_tokens(line, tok);
    if(tok.empty() || tok[0][0] == '#') continue;
    const std::string_view s = tok[0];
    if(s == "v") read_obj_vertex(path, lr.number, tok, soup.points);
    else if(s == "f") read_obj_face(path, lr.number, line, tok, soup, highest);
    else if(s == "l")
      fail(path, line_prefix(lr.number) + "OBJ line statements ('l') are not supported by CGAL's OBJ reader");
    else if(!is_ignored_obj_statement(s))
      fail(path, line_prefix(lr.number) + "not an OBJ statement: " + quote_token(s));
  }
  const std::size_t nv = soup.points.size();
  if(nv == 0) fail(path, "the file has no vertices");
  if(soup.faces == 0) fail(path, "the file has no faces");
  if(highest.index > nv)
    fail(path, line_prefix(highest.line) + "face " + std::to_string(highest.face) + " refers to vertex " +
               std::to_string(highest.index) + " (1-based), out of range: the file has " + std::to_string(nv) + " vertices");
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_READ_OBJ_H
