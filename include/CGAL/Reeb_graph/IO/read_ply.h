// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// PLY files (ASCII, binary little and big endian) read in one streaming pass into an indexed
// soup, with every check of doc/Reeb_graph/input_outcomes.md.

#ifndef CGAL_REEB_GRAPH_IO_READ_PLY_H
#define CGAL_REEB_GRAPH_IO_READ_PLY_H

#include <CGAL/Reeb_graph/IO/parse_text.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Reeb_graph_io_internal {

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

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

// What the header says, and which properties make the soup.
struct Ply_header
{
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  std::size_t vertex_element = 0, face_element = 0;
  int xyz[3] = {-1, -1, -1};   // property index of x, y, z in the vertex element
  int index_property = -1;     // property index of the vertex index list in the face element
};

inline bool ply_type(std::string_view t, int& size, bool& is_float, bool& is_signed)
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

// The header lines up to end_header.
inline void read_ply_declarations(const std::string& path, Line_reader& lr, Ply_header& h)
{
  std::string_view line;
  std::vector<std::string_view> tok;
  if(!lr.next(line)) fail(path, "the file is empty");
  split_tokens(line, tok);
  if(tok.size() != 1 || tok[0] != "ply")
    fail(path, "line 1: not a PLY file (the first line is " + quote_token(line) + ", expected 'ply')");
  if(!lr.next(line)) fail(path, "truncated PLY header (no format line)");
  split_tokens(line, tok);
  bool known_format = false;
  if(tok.size() == 3 && tok[0] == "format") {
    known_format = true;
    if(tok[1] == "ascii") h.format = Ply_format::ascii;
    else if(tok[1] == "binary_little_endian") h.format = Ply_format::binary_little_endian;
    else if(tok[1] == "binary_big_endian") h.format = Ply_format::binary_big_endian;
    else known_format = false;
  }
  if(!known_format) fail(path, "line 2: not a PLY format line: " + quote_token(line));

  while(lr.next(line)) {
    split_tokens(line, tok);
    if(tok.empty()) fail(path, line_prefix(lr.number) + "empty line in the PLY header");
    if(tok[0] == "comment" || tok[0] == "obj_info") continue;
    if(tok[0] == "end_header") return;
    if(tok[0] == "element") {
      long long n = 0;
      if(tok.size() != 3 || !parse_integer(tok[2], n) || n < 0)
        fail(path, line_prefix(lr.number) + "malformed PLY element line: " + quote_token(line));
      for(const Ply_element& e : h.elements)
        if(e.name == tok[1]) fail(path, line_prefix(lr.number) + "PLY element " + quote_token(tok[1]) + " is declared twice");
      h.elements.push_back(Ply_element{std::string(tok[1]), std::size_t(n), {}});
    } else if(tok[0] == "property") {
      if(h.elements.empty()) fail(path, line_prefix(lr.number) + "PLY property before any element");
      Ply_property p;
      bool ok;
      if(tok.size() == 5 && tok[1] == "list") {
        p.is_list = true;
        bool count_float;
        ok = ply_type(tok[2], p.count_type, count_float, p.count_signed) && !count_float &&
             ply_type(tok[3], p.type, p.is_float, p.is_signed);
        p.name = std::string(tok[4]);
      } else {
        ok = tok.size() == 3 && ply_type(tok[1], p.type, p.is_float, p.is_signed);
        if(ok) p.name = std::string(tok[2]);
      }
      if(!ok) fail(path, line_prefix(lr.number) + "unsupported or malformed PLY property: " + quote_token(line));
      h.elements.back().properties.push_back(p);
    } else {
      fail(path, line_prefix(lr.number) + "unknown PLY header keyword " + quote_token(tok[0]));
    }
  }
  fail(path, "truncated PLY header (no end_header line)");
}

// The elements and properties that make the soup: those CGAL's reader would use (x, y, z of
// type float or double, a face list 'vertex_indices' or 'vertex_index' of int or uint; CGAL
// dereferences a null pointer on other coordinate types).
inline void choose_ply_soup_properties(const std::string& path, Ply_header& h)
{
  const Ply_element* vertex_element = nullptr;
  const Ply_element* face_element = nullptr;
  for(const Ply_element& e : h.elements) {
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
    for(const Ply_element& e : h.elements)
      if(e.name == "tristrips")
        fail(path, "the file has no faces (PLY triangle strips, element 'tristrips', are not supported)");
    fail(path, "the file has no faces");
  }
  h.vertex_element = std::size_t(vertex_element - h.elements.data());
  h.face_element = std::size_t(face_element - h.elements.data());
  for(std::size_t k = 0; k < vertex_element->properties.size(); ++k) {
    const Ply_property& p = vertex_element->properties[k];
    for(int c = 0; c < 3; ++c)
      if(p.name == std::string(1, char('x' + c))) {
        if(p.is_list || !p.is_float)
          fail(path, "PLY vertex property '" + p.name + "' must be float or double (CGAL's PLY reader crashes on other types)");
        h.xyz[c] = int(k);
      }
  }
  for(int c = 0; c < 3; ++c)
    if(h.xyz[c] < 0) fail(path, std::string("the PLY vertices have no '") + char('x' + c) + "' property");
  for(const char* name : {"vertex_indices", "vertex_index"}) {
    for(std::size_t k = 0; k < face_element->properties.size() && h.index_property < 0; ++k) {
      const Ply_property& p = face_element->properties[k];
      if(p.name == name && p.is_list && !p.is_float && p.type == 4) h.index_property = int(k);
    }
    if(h.index_property >= 0) break;
  }
  if(h.index_property < 0)
    fail(path, "the PLY faces have no 'vertex_indices' (or 'vertex_index') list of int or uint");
}

// One value of the data: its number, and for ASCII the token (for messages) and whether it
// parsed.
struct Ply_value
{
  double number = 0;
  float single = 0;           // a float property, rounded once from the text (as CGAL's reader)
  std::string_view text;      // ASCII only
  bool parsed = true;         // ASCII only: the token is a number (an integer for integer types)
};

// The data part of the file, value by value: ASCII tokens (white-space separated, line breaks
// anywhere) or binary values.
class Ply_data
{
public:
  Ply_data(Line_reader& lr, Ply_format format)
    : lr_(lr), format_(format),
      swap_(format != Ply_format::ascii && host_is_little_endian() != (format == Ply_format::binary_little_endian))
  {}

  bool ascii() const { return format_ == Ply_format::ascii; }
  std::size_t line() const { return lr_.number; }
  std::uintmax_t bytes_left() const { return lr_.bytes_left(); }

  // false at the end of the data
  bool read(int size, bool is_float, bool is_signed, Ply_value& v)
  {
    if(ascii()) return read_ascii(size, is_float, v);
    unsigned char b[8];
    if(!lr_.read_bytes(b, std::size_t(size))) return false;
    if(swap_) std::reverse(b, b + size);
    v.number = binary_to_double(b, size, is_float, is_signed);
    v.single = float(v.number);
    return true;
  }

  // the next ASCII token, if any (for the check that nothing follows the elements)
  bool next_token(std::string_view& t)
  {
    while(next_ == tokens_.size()) {
      std::string_view l;
      if(!lr_.next(l)) return false;
      split_ply_tokens(l);
    }
    t = tokens_[next_++];
    return true;
  }

  bool only_space_left() { return lr_.only_space_left(); }

private:
  static bool host_is_little_endian()
  {
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 1;
  }

  static double binary_to_double(const unsigned char* b, int size, bool is_float, bool is_signed)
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

  // white-space separated tokens; a token longer than 1001 characters is cut into pieces of
  // 1001 (the rule of the earlier reader, kept so that the outcomes do not change)
  void split_ply_tokens(std::string_view l)
  {
    split_tokens(l, tokens_);
    next_ = 0;
    const std::size_t longest = 1001;
    bool long_token = false;
    for(std::string_view t : tokens_) if(t.size() > longest) { long_token = true; break; }
    if(!long_token) return;
    std::vector<std::string_view> cut;
    for(std::string_view t : tokens_)
      for(std::size_t i = 0; i < t.size(); i += longest) cut.push_back(t.substr(i, longest));
    tokens_.swap(cut);
  }

  bool read_ascii(int size, bool is_float, Ply_value& v)
  {
    if(!next_token(v.text)) return false;
    v.parsed = true;
    if(is_float) {
      const Number r = parse_double(v.text, v.number);
      if(r == Number::not_a_number) { v.parsed = false; v.number = std::numeric_limits<double>::quiet_NaN(); }
      else if(r != Number::ok) v.number = std::numeric_limits<double>::infinity();
      else if(size == 4) v.single = to_float(v.text, v.number);
    } else {
      long long n = 0;
      v.parsed = parse_integer(v.text, n);
      v.number = v.parsed ? double(n) : 0;
    }
    return true;
  }

  // the text read as a float directly (not through a double: one rounding, as strtof)
  static float to_float(std::string_view t, double d)
  {
    float f = 0;
    const char* b = t.data();
    if(*b == '+') ++b;
    const auto res = std::from_chars(b, t.data() + t.size(), f, std::chars_format::general);
    if(res.ec == std::errc()) return f;
    if(std::abs(d) > double((std::numeric_limits<float>::max)())) return std::numeric_limits<float>::infinity();
    return float(d);   // below the smallest float
  }

  Line_reader& lr_;
  Ply_format format_;
  bool swap_;   // binary data in the other byte order than the host's
  std::vector<std::string_view> tokens_;
  std::size_t next_ = 0;
};

template <class Point_3>
class Ply_soup_reader
{
public:
  Ply_soup_reader(const std::string& path, const Ply_header& h, Ply_data& data, Indexed_soup<Point_3>& soup)
    : path_(path), h_(h), data_(data), soup_(soup)
  {}

  void read_elements()
  {
    const std::size_t vertices = h_.elements[h_.vertex_element].count;
    // the counts are only trusted as far as the data can hold them: a vertex has at least 3
    // values, a face 4, each of at least 1 byte (2 with its separator in ASCII)
    const std::uintmax_t values = data_.bytes_left() / (data_.ascii() ? 2 : 1);
    soup_.points.reserve(std::size_t((std::min)(std::uintmax_t(vertices), values / 3)));
    soup_.corners.reserve(3 * std::size_t((std::min)(std::uintmax_t(h_.elements[h_.face_element].count), values / 4)));
    for(std::size_t k = 0; k < h_.elements.size(); ++k) {
      const Ply_element& e = h_.elements[k];
      for(std::size_t item = 0; item < e.count; ++item) {
        double xyz[3] = {0, 0, 0};
        for(std::size_t p = 0; p < e.properties.size(); ++p) {
          if(e.properties[p].is_list) read_list(e, item, p, k == h_.face_element && int(p) == h_.index_property);
          else read_scalar(e, item, p, k == h_.vertex_element, xyz);
        }
        if(k == h_.vertex_element) {
          check_vertex_count(path_, soup_.points.size() + 1);
          soup_.points.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
      }
    }
    if(data_.ascii()) {
      std::string_view t;
      if(data_.next_token(t))
        fail(path_, line_prefix(data_.line()) + "unexpected data " + quote_token(t) +
                    " after the elements declared in the header (wrong counts in the header?)");
    } else if(!data_.only_space_left()) {
      fail(path_, "unexpected data after the elements declared in the PLY header (wrong counts in the header?)");
    }
  }

private:
  std::string where(const Ply_element& e, std::size_t item) const
  {
    return (data_.ascii() ? line_prefix(data_.line()) : std::string()) + e.name + " " + std::to_string(item);
  }

  [[noreturn]] void truncated(const Ply_element& e, std::size_t item) const
  {
    fail(path_, "truncated file: the header declares 'element " + e.name + " " + std::to_string(e.count) +
                "', the data ends in " + e.name + " " + std::to_string(item) + " (wrong counts in the header?)");
  }

  void read_scalar(const Ply_element& e, std::size_t item, std::size_t k, bool is_vertex, double* xyz)
  {
    const Ply_property& p = e.properties[k];
    Ply_value v;
    if(!data_.read(p.type, p.is_float, p.is_signed, v)) truncated(e, item);
    if(!v.parsed)
      fail(path_, where(e, item) + ": property '" + p.name + "' is " + quote_token(v.text) + ", not a number");
    const int coordinate = !is_vertex ? -1 : int(k) == h_.xyz[0] ? 0 : int(k) == h_.xyz[1] ? 1 : int(k) == h_.xyz[2] ? 2 : -1;
    if(!std::isfinite(v.number)) {
      if(coordinate >= 0)
        fail(path_, where(e, item) + " has a non-finite coordinate" + (data_.ascii() ? " " + quote_token(v.text) : std::string()));
      if(data_.ascii())
        fail(path_, where(e, item) + ": property '" + p.name + "' is " + quote_token(v.text) +
                    " (CGAL's PLY reader cannot read non-finite numbers)");
    }
    if(coordinate < 0) return;
    // a float coordinate is that float, as CGAL's reader reads it
    xyz[coordinate] = (p.type == 4) ? double(v.single) : v.number;
    if(!std::isfinite(xyz[coordinate]))
      fail(path_, "vertex " + std::to_string(item) + " has a non-finite coordinate");
  }

  void read_list(const Ply_element& e, std::size_t item, std::size_t k, bool indices)
  {
    const Ply_property& p = e.properties[k];
    Ply_value v;
    if(!data_.read(p.count_type, false, p.count_signed, v)) truncated(e, item);
    if(!v.parsed)
      fail(path_, where(e, item) + ": list count of '" + p.name + "' is " + quote_token(v.text) + ", not an integer");
    if(v.number < 0)
      fail(path_, where(e, item) + ": negative list count " + std::to_string((long long)v.number) + " for '" + p.name + "'");
    const std::uintmax_t n = std::uintmax_t(v.number);
    if(!data_.ascii() && n * std::uintmax_t(p.type) > data_.bytes_left())
      fail(path_, "truncated file: " + where(e, item) + ": list '" + p.name + "' declares " + std::to_string(n) +
                  " values, more than the bytes left (wrong counts in the header?)");
    if(indices && n < 3)
      fail(path_, where(e, item) + " has " + std::to_string(n) + " vertices (a face needs at least 3)");
    const std::size_t vertices = h_.elements[h_.vertex_element].count;
    for(std::uintmax_t c = 0; c < n; ++c) {
      if(!data_.read(p.type, p.is_float, p.is_signed, v))
        fail(path_, "truncated file: " + e.name + " " + std::to_string(item) + ": list '" + p.name + "' declares " +
                    std::to_string(n) + " values, the data ends after " + std::to_string(c) +
                    " (wrong counts in the header?)");
      if(!v.parsed)
        fail(path_, where(e, item) + ": " + quote_token(v.text) + " in list '" + p.name + "' is not a number");
      if(data_.ascii() && !std::isfinite(v.number))
        fail(path_, where(e, item) + ": " + quote_token(v.text) + " in list '" + p.name +
                    "' (CGAL's PLY reader cannot read non-finite numbers)");
      if(!indices) continue;
      if(v.number < 0 || v.number >= double(vertices))
        fail(path_, where(e, item) + " refers to vertex " + std::to_string((long long)v.number) +
                    ", out of range [0, " + std::to_string(vertices) + ")");
      soup_.corners.push_back(std::uint32_t(v.number));
    }
    if(indices) soup_.end_face(std::size_t(n));
  }

  const std::string& path_;
  const Ply_header& h_;
  Ply_data& data_;
  Indexed_soup<Point_3>& soup_;
};

// Reads a PLY file: the header, then every value of every element (ASCII or binary), without
// allocating from the counts of the file; checks that the lists and elements are complete,
// coordinates finite, indices in range.
template <class Point_3>
void read_ply(const std::string& path, Indexed_soup<Point_3>& soup, const Reeb_graph_read_progress& progress)
{
  Line_reader lr(path, progress);
  Ply_header h;
  read_ply_declarations(path, lr, h);
  choose_ply_soup_properties(path, h);
  Ply_data data(lr, h.format);
  Ply_soup_reader<Point_3>(path, h, data, soup).read_elements();
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_READ_PLY_H
