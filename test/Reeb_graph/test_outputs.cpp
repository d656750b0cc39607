// Tests of the writers of IO/: DOT, OBJ polylines, segmentation PLY, critical points PLY and
// the SVG picture (vector and raster styles, with a check of the embedded PNG by inflating it).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/IO/write_dot.h>
#include <CGAL/Reeb_graph/IO/write_polylines.h>
#include <CGAL/Reeb_graph/IO/write_segmentation_ply.h>
#include <CGAL/Reeb_graph/IO/render_svg.h>
#include <CGAL/Reeb_graph/IO/read_ply.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include "test_harness.h"
#include "test_files.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Reeb_graph<Mesh> Graph;
typedef CGAL::Reeb_graph_builder<Mesh> Builder;

namespace {

Mesh icosphere(int levels)
{
  Mesh m;
  CGAL::make_icosahedron(m, K::Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  return m;
}

// A torus around the x axis (the ring stands in the yz plane): a height function along z has
// four critical points.
Mesh torus(int nu, int nv, double R = 1., double r = 0.4)
{
  Mesh m;
  std::vector<vertex_descriptor> v;
  const double pi = 3.14159265358979323846;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, w = 2 * pi * j / nv;
      v.push_back(m.add_vertex(K::Point_3(r * std::sin(w), (R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u))));
    }
  auto at = [&](int i, int j) { return v[std::size_t(((i % nu) * nv) + (j % nv))]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// An open surface: a height field over a grid with two bumps (two maxima, one saddle between).
Mesh bumpy_disc(int n)
{
  Mesh m;
  std::vector<vertex_descriptor> v;
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j) {
      const double x = 2. * i / n - 1, y = 2. * j / n - 1;
      const double z = std::exp(-8 * ((x - 0.45) * (x - 0.45) + y * y)) + 0.8 * std::exp(-8 * ((x + 0.45) * (x + 0.45) + y * y));
      v.push_back(m.add_vertex(K::Point_3(x, y, 0.5 * z)));
    }
  auto at = [&](int i, int j) { return v[std::size_t(i * (n + 1) + j)]; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

struct Computed
{
  Mesh mesh;
  Graph rg;
  Builder builder;
  explicit Computed(Mesh m, double dx = 0.1, double dy = 0.2, double dz = 1.)
    : mesh(std::move(m)), builder(mesh)
  {
    auto f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
    for(vertex_descriptor v : vertices(mesh)) {
      const auto& p = mesh.point(v);
      f[v] = dx * p.x() + dy * p.y() + dz * p.z();
    }
    builder(f, rg);
  }
};

std::vector<std::string> lines_of(const std::string& s)
{
  std::vector<std::string> out;
  std::istringstream is(s);
  for(std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

std::size_t count(const std::string& s, const std::string& what)
{
  std::size_t n = 0;
  for(std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// Whether the tags of an XML document are balanced (no attributes with '>' expected).
bool balanced_xml(const std::string& s, std::string& why)
{
  std::vector<std::string> stack;
  for(std::size_t p = s.find('<'); p != std::string::npos; p = s.find('<', p + 1)) {
    const std::size_t e = s.find('>', p);
    if(e == std::string::npos) { why = "unterminated tag"; return false; }
    const std::string tag = s.substr(p + 1, e - p - 1);
    if(tag.empty()) { why = "empty tag"; return false; }
    if(tag[0] == '?' || tag[0] == '!') continue;
    if(tag.back() == '/') continue;
    const std::string name = tag.substr(tag[0] == '/' ? 1 : 0, tag.find_first_of(" \t\n") - (tag[0] == '/' ? 1 : 0));
    if(tag[0] == '/') {
      if(stack.empty() || stack.back() != name) { why = "unexpected </" + name + ">"; return false; }
      stack.pop_back();
    } else stack.push_back(name);
  }
  if(!stack.empty()) { why = "unclosed <" + stack.back() + ">"; return false; }
  return true;
}

// ---- A minimal inflater for the fixed-code deflate blocks of the PNG writer. ----
struct Bit_reader
{
  const std::vector<unsigned char>& d;
  std::size_t pos = 0;
  int bit = 0;
  bool bad = false;
  unsigned get(int n)
  {
    unsigned v = 0;
    for(int i = 0; i < n; ++i) {
      if(pos >= d.size()) { bad = true; return 0; }
      v |= unsigned((d[pos] >> bit) & 1) << i;
      if(++bit == 8) { bit = 0; ++pos; }
    }
    return v;
  }
  unsigned huffman(int n) { unsigned v = 0; for(int i = 0; i < n; ++i) v = (v << 1) | get(1); return v; }
};

bool inflate_zlib(const std::vector<unsigned char>& z, std::vector<unsigned char>& out)
{
  static const int lbase[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static const int lextra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  static const int dbase[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  static const int dextra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
  if(z.size() < 6 || (z[0] * 256 + z[1]) % 31 != 0 || (z[0] & 0x0F) != 8) return false;
  Bit_reader br{z, 2};
  for(bool last = false; !last;) {
    last = br.get(1);
    if(br.get(2) != 1) return false; // only fixed-code blocks are written
    for(;;) {
      unsigned c = br.huffman(7), sym;
      if(c <= 23) sym = 256 + c;
      else {
        c = (c << 1) | br.get(1);
        if(c >= 0x30 && c <= 0xBF) sym = c - 0x30;
        else if(c >= 0xC0 && c <= 0xC7) sym = 280 + c - 0xC0;
        else { c = (c << 1) | br.get(1); if(c < 0x190 || c > 0x1FF) return false; sym = 144 + c - 0x190; }
      }
      if(br.bad) return false;
      if(sym < 256) { out.push_back((unsigned char)sym); continue; }
      if(sym == 256) break;
      if(sym > 285) return false;
      const int len = lbase[sym - 257] + int(br.get(lextra[sym - 257]));
      const unsigned dc = br.huffman(5);
      if(dc >= 30) return false;
      const std::size_t dist = std::size_t(dbase[dc]) + br.get(dextra[dc]);
      if(dist > out.size()) return false;
      for(int i = 0; i < len; ++i) out.push_back(out[out.size() - dist]);
    }
  }
  // Adler-32 at the next byte boundary.
  std::size_t p = br.pos + (br.bit ? 1 : 0);
  if(p + 4 != z.size()) return false;
  const std::uint32_t a = (std::uint32_t(z[p]) << 24) | (std::uint32_t(z[p + 1]) << 16) | (std::uint32_t(z[p + 2]) << 8) | z[p + 3];
  return a == CGAL::Reeb_graph_internal::adler32(out);
}

std::uint32_t be32(const std::vector<unsigned char>& d, std::size_t p)
{ return (std::uint32_t(d[p]) << 24) | (std::uint32_t(d[p + 1]) << 16) | (std::uint32_t(d[p + 2]) << 8) | d[p + 3]; }

// Decodes a PNG of the writer into RGBA; false on any inconsistency.
bool decode_png(const std::vector<unsigned char>& png, int& w, int& h, std::vector<unsigned char>& rgba)
{
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if(png.size() < 8 || !std::equal(sig, sig + 8, png.begin())) return false;
  std::vector<unsigned char> idat;
  bool end = false;
  for(std::size_t p = 8; p + 12 <= png.size();) {
    const std::uint32_t n = be32(png, p);
    if(p + 12 + n > png.size()) return false;
    const std::string type(png.begin() + long(p + 4), png.begin() + long(p + 8));
    if(CGAL::Reeb_graph_internal::crc32(&png[p + 4], n + 4) != be32(png, p + 8 + n)) return false;
    if(type == "IHDR") { w = int(be32(png, p + 8)); h = int(be32(png, p + 12)); if(png[p + 16] != 8 || png[p + 17] != 6) return false; }
    else if(type == "IDAT") idat.insert(idat.end(), png.begin() + long(p + 8), png.begin() + long(p + 8 + n));
    else if(type == "IEND") end = true;
    p += 12 + n;
  }
  std::vector<unsigned char> raw;
  if(!end || !inflate_zlib(idat, raw)) return false;
  const std::size_t stride = std::size_t(w) * 4;
  if(raw.size() != (stride + 1) * std::size_t(h)) return false;
  rgba.assign(stride * std::size_t(h), 0);
  for(int y = 0; y < h; ++y) {
    const int filter = raw[std::size_t(y) * (stride + 1)];
    const unsigned char* in = &raw[std::size_t(y) * (stride + 1) + 1];
    unsigned char* row = &rgba[std::size_t(y) * stride];
    const unsigned char* up = y > 0 ? row - stride : nullptr;
    for(std::size_t i = 0; i < stride; ++i) {
      const int a = i >= 4 ? row[i - 4] : 0, b = up ? up[i] : 0, c = (up && i >= 4) ? up[i - 4] : 0;
      int pred = 0;
      switch(filter) {
        case 0: break;
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: { const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                  pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c); break; }
        default: return false;
      }
      row[i] = (unsigned char)((in[i] + pred) & 0xFF);
    }
  }
  return true;
}

std::vector<unsigned char> unbase64(const std::string& s)
{
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for(char c : s) {
    int v;
    if(c >= 'A' && c <= 'Z') v = c - 'A';
    else if(c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if(c >= '0' && c <= '9') v = c - '0' + 52;
    else if(c == '+') v = 62;
    else if(c == '/') v = 63;
    else continue;
    acc = (acc << 6) | std::uint32_t(v);
    bits += 6;
    if(bits >= 8) { bits -= 8; out.push_back((unsigned char)((acc >> bits) & 0xFF)); }
  }
  return out;
}

// The header of an ASCII PLY: element name -> count, and the line where the data starts.
std::map<std::string, std::size_t> ply_header(const std::vector<std::string>& lines, std::size_t& data_start)
{
  std::map<std::string, std::size_t> elements;
  data_start = 0;
  for(std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream is(lines[i]);
    std::string word;
    is >> word;
    if(word == "element") { std::string name; std::size_t n; is >> name >> n; elements[name] = n; }
    if(word == "end_header") { data_start = i + 1; break; }
  }
  return elements;
}

} // namespace

TEST_CASE("outputs: palette is deterministic and separates the arcs")
{
  std::set<std::string> seen;
  for(std::size_t i = 0; i < 64; ++i) seen.insert(CGAL::reeb_graph_patch_color(i).hex());
  CHECK_EQUAL(seen.size(), 64u);
  CHECK(CGAL::reeb_graph_patch_color(7) == CGAL::reeb_graph_patch_color(7));
  // Consecutive ids are far apart.
  for(std::size_t i = 0; i + 1 < 64; ++i) {
    const auto a = CGAL::reeb_graph_patch_color(i), b = CGAL::reeb_graph_patch_color(i + 1);
    const int d = std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    CHECK(d > 60);
  }
  CHECK_EQUAL(CGAL::reeb_graph_node_color(CGAL::Critical_point_type::minimum).hex(), std::string("#2050e6"));
  CHECK(CGAL::reeb_graph_node_color(CGAL::Critical_point_type::maximum).r > 200);
  CHECK(CGAL::reeb_graph_node_color(CGAL::Critical_point_type::saddle).g > 150);
}

TEST_CASE("outputs: DOT has one node statement per node and one edge per arc")
{
  Computed c(torus(24, 12));
  CHECK_EQUAL(num_vertices(c.rg), 4u);
  CHECK_EQUAL(num_edges(c.rg), 4u);
  std::ostringstream os;
  CGAL::write_reeb_graph_dot(os, c.rg);
  const std::string dot = os.str();
  const std::regex node_re("^  n[0-9]+ \\[type=\"(minimum|saddle|maximum)\".*pos=\"[-0-9.e]+,[-0-9.e]+!\".*\\];$");
  const std::regex edge_re("^  n([0-9]+) -> n([0-9]+) \\[patch=[0-9]+.*\\];$");
  std::size_t nodes = 0, arcs = 0;
  std::map<std::string, std::size_t> types;
  for(const std::string& l : lines_of(dot)) {
    std::smatch m;
    if(std::regex_match(l, m, node_re)) { ++nodes; ++types[m[1]]; }
    if(std::regex_match(l, m, edge_re)) {
      ++arcs;
      CHECK(std::stoul(m[1]) < num_vertices(c.rg));
      CHECK(std::stoul(m[2]) < num_vertices(c.rg));
    }
  }
  CHECK_EQUAL(nodes, num_vertices(c.rg));
  CHECK_EQUAL(arcs, num_edges(c.rg));
  CHECK_EQUAL(types["minimum"], 1u);
  CHECK_EQUAL(types["saddle"], 2u);
  CHECK_EQUAL(types["maximum"], 1u);
  CHECK(dot.find("digraph reeb_graph {") != std::string::npos);
  CHECK(dot.size() > 2 && dot.substr(dot.size() - 2) == "}\n");
  CHECK_EQUAL(count(dot, "{"), count(dot, "}"));

  // file ids replace vertex indices, and a given view sets the positions.
  CGAL::Reeb_graph_dot_options o;
  o.file_id.assign(num_vertices(c.mesh), 0);
  for(std::size_t i = 0; i < o.file_id.size(); ++i) o.file_id[i] = 1000 + i;
  o.view = CGAL::Reeb_graph_view{};
  std::ostringstream os2;
  CGAL::write_reeb_graph_dot(os2, c.rg, o);
  CHECK_EQUAL(count(os2.str(), "vertex=1"), num_vertices(c.rg));
}

TEST_CASE("outputs: OBJ embedding and critical loops")
{
  Computed c(torus(24, 12));
  std::ostringstream os;
  CGAL::write_reeb_graph_embedding_obj(os, c.rg);
  std::size_t v = 0, l = 0, points_in_arcs = 0;
  for(const std::string& line : lines_of(os.str())) {
    if(line.rfind("v ", 0) == 0) ++v;
    if(line.rfind("l ", 0) == 0) {
      ++l;
      std::istringstream is(line.substr(2));
      std::size_t k, n = 0;
      while(is >> k) { CHECK(k >= 1); ++n; }
      points_in_arcs += n;
    }
  }
  std::size_t embedding_points = 0;
  for(auto e : CGAL::make_range(edges(c.rg))) embedding_points += c.rg[e].embedding.size();
  CHECK_EQUAL(l, num_edges(c.rg));
  CHECK_EQUAL(points_in_arcs, embedding_points);
  CHECK_EQUAL(v, num_vertices(c.rg) + embedding_points - 2 * num_edges(c.rg));
  // Endpoints of each embedding are its nodes.
  for(auto e : CGAL::make_range(edges(c.rg))) {
    CHECK(c.rg[e].embedding.front() == c.rg[source(e, c.rg)].point);
    CHECK(c.rg[e].embedding.back() == c.rg[target(e, c.rg)].point);
  }

  std::ostringstream loops;
  CGAL::write_critical_loops_obj(loops, c.builder);
  std::size_t lv = 0, ll = 0, lo = 0, closed = 0;
  for(const std::string& line : lines_of(loops.str())) {
    if(line.rfind("v ", 0) == 0) ++lv;
    if(line.rfind("o contour_", 0) == 0) ++lo;
    if(line.rfind("l ", 0) == 0) {
      ++ll;
      std::istringstream is(line.substr(2));
      std::vector<std::size_t> ids;
      for(std::size_t k; is >> k;) { CHECK(k >= 1 && k <= lv); ids.push_back(k); }
      if(ids.size() > 2 && ids.front() == ids.back()) ++closed;
    }
  }
  CHECK(c.builder.number_of_critical_contours() >= 2);
  CHECK_EQUAL(ll, c.builder.number_of_critical_contours());
  CHECK_EQUAL(lo, ll);
  std::size_t expected_closed = 0;
  for(std::size_t i = 0; i < c.builder.number_of_critical_contours(); ++i) expected_closed += c.builder.critical_contour_is_loop(i);
  CHECK_EQUAL(closed, expected_closed);
}

TEST_CASE("outputs: segmentation PLY header counts match, one colour per arc")
{
  Computed c(torus(24, 12));
  const Mesh& cut = c.builder.cut_mesh();
  for(bool split : {false, true}) {
    std::ostringstream os;
    CGAL::write_reeb_graph_segmentation_ply(os, c.builder, split);
    const auto lines = lines_of(os.str());
    std::size_t start;
    auto el = ply_header(lines, start);
    CHECK(lines.size() >= 2 && lines[0] == "ply" && lines[1] == "format ascii 1.0");
    CHECK(start > 0);
    CHECK_EQUAL(el["face"], num_faces(cut));
    if(!split) CHECK_EQUAL(el["vertex"], num_vertices(cut));
    else CHECK(el["vertex"] > num_vertices(cut)); // the vertices of the loops are in two patches
    CHECK_EQUAL(lines.size(), start + el["vertex"] + el["face"]);
    std::map<long, std::string> colour_of_patch;
    std::size_t bad = 0;
    for(std::size_t i = start; i < lines.size(); ++i) {
      std::istringstream is(lines[i]);
      if(i < start + el["vertex"]) {
        double x, y, z;
        int r = 0, g = 0, b = 0;
        is >> x >> y >> z;
        if(split) is >> r >> g >> b;
        if(!is || r < 0 || r > 255 || g < 0 || g > 255 || b < 0 || b > 255) ++bad;
      } else {
        int n, r, g, b;
        long a0, a1, a2, patch;
        is >> n >> a0 >> a1 >> a2 >> r >> g >> b >> patch;
        if(!is || n != 3 || a0 < 0 || a1 < 0 || a2 < 0 || std::size_t(a0) >= el["vertex"] || std::size_t(a1) >= el["vertex"] ||
           std::size_t(a2) >= el["vertex"] || patch < 0 || std::size_t(patch) >= num_edges(c.rg)) { ++bad; continue; }
        const std::string colour = std::to_string(r) + " " + std::to_string(g) + " " + std::to_string(b);
        auto [it, fresh] = colour_of_patch.emplace(patch, colour);
        if(!fresh && it->second != colour) ++bad;
        if(colour != (std::to_string(CGAL::reeb_graph_patch_color(std::size_t(patch)).r) + " " +
                      std::to_string(CGAL::reeb_graph_patch_color(std::size_t(patch)).g) + " " +
                      std::to_string(CGAL::reeb_graph_patch_color(std::size_t(patch)).b))) ++bad;
      }
    }
    CHECK_EQUAL(bad, 0u);
    CHECK_EQUAL(colour_of_patch.size(), num_edges(c.rg));
    std::set<std::string> colours;
    for(const auto& [p, col] : colour_of_patch) colours.insert(col);
    CHECK_EQUAL(colours.size(), num_edges(c.rg));
  }
}

TEST_CASE("outputs: critical points PLY coloured by type")
{
  Computed c(torus(24, 12));
  std::ostringstream os;
  CGAL::write_reeb_graph_critical_points_ply(os, c.rg);
  const auto lines = lines_of(os.str());
  std::size_t start;
  auto el = ply_header(lines, start);
  CHECK_EQUAL(el["vertex"], num_vertices(c.rg));
  CHECK_EQUAL(lines.size(), start + num_vertices(c.rg));
  std::size_t i = 0;
  for(auto v : CGAL::make_range(vertices(c.rg))) {
    if(start + i >= lines.size()) break;
    std::istringstream is(lines[start + i++]);
    double x, y, z, value;
    int r, g, b, type;
    is >> x >> y >> z >> r >> g >> b >> type >> value;
    CHECK(bool(is));
    const auto col = CGAL::reeb_graph_node_color(c.rg[v].type);
    CHECK(r == col.r && g == col.g && b == col.b);
    CHECK_EQUAL(type, int(c.rg[v].type));
    CHECK(std::abs(value - CGAL::to_double(c.rg[v].value)) <= 1e-12 * (1 + std::abs(value)));
    CHECK(std::abs(x - c.rg[v].point.x()) < 1e-6);
  }
}

TEST_CASE("outputs: automatic view is orthonormal and puts the function upward")
{
  Computed c(icosphere(3), 0.3, 0.5, 0.81);
  const CGAL::Reeb_graph_view view = CGAL::automatic_reeb_graph_view(c.builder.cut_mesh(), c.rg);
  typedef CGAL::Reeb_graph_view V;
  const auto d = view.unit_direction(), u = view.unit_up(), r = view.right();
  CHECK(std::abs(V::dot(d, d) - 1) < 1e-9 && std::abs(V::dot(u, u) - 1) < 1e-9 && std::abs(V::dot(r, r) - 1) < 1e-9);
  CHECK(std::abs(V::dot(d, u)) < 1e-9 && std::abs(V::dot(d, r)) < 1e-9 && std::abs(V::dot(u, r)) < 1e-9);
  // The sphere's only nodes are the min and max along the height direction: up follows it as
  // much as a direction orthogonal to the view can.
  const V::Vector h = V::normalized({{0.3, 0.5, 0.81}});
  const double along_view = V::dot(h, d);
  CHECK(V::dot(h, u) > 0.99 * std::sqrt((std::max)(0., 1 - along_view * along_view)));
  const V side = view.side();
  CHECK(std::abs(V::dot(side.unit_direction(), d)) < 1e-9);
  CHECK(std::abs(V::dot(side.unit_up(), u) - 1) < 1e-9);
}

TEST_CASE("outputs: SVG vector style has one polygon per drawn face")
{
  Computed c(torus(32, 16));
  std::ostringstream os;
  CGAL::Reeb_graph_svg_options o;
  o.mesh_style = CGAL::Reeb_graph_svg_options::Mesh_style::vector;
  const CGAL::Reeb_graph_svg_statistics s = CGAL::render_reeb_graph_svg(os, c.builder, c.rg, o);
  const std::string svg = os.str();
  std::string why;
  CHECK(balanced_xml(svg, why));
  if(!why.empty()) std::cerr << why << "\n";
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK_EQUAL(count(svg, "<svg "), 1u);
  CHECK_EQUAL(count(svg, "</svg>"), 1u);
  CHECK(!s.raster);
  CHECK_EQUAL(s.views, 2u);
  CHECK_EQUAL(count(svg, "<polygon "), s.drawn_faces);
  CHECK(s.drawn_faces > 0);
  // A closed mesh: back faces culled, so each view draws at most the faces, and here less.
  CHECK(s.drawn_faces < 2 * num_faces(c.builder.cut_mesh()));
  CHECK_EQUAL(s.drawn_faces, s.visible_faces);
  CHECK_EQUAL(count(svg, "<circle "), 2 * num_vertices(c.rg) + 3); // two views, and the legend
  CHECK_EQUAL(count(svg, "<polyline "), 2 * 2 * num_edges(c.rg));  // halo and arc, two views
  CHECK_EQUAL(count(svg, "<path "), s.loop_paths);
  CHECK(count(svg, "class=\"loops\"") >= 1);
  // Every polygon lies in the picture.
  const std::regex num("points=\"([-0-9., ]+)\"");
  std::size_t outside = 0;
  for(auto it = std::sregex_iterator(svg.begin(), svg.end(), num); it != std::sregex_iterator(); ++it) {
    std::string pts = (*it)[1];
    std::replace(pts.begin(), pts.end(), ',', ' ');
    std::istringstream is(pts);
    for(double x, y; is >> x >> y;) if(x < -1 || y < -1 || x > s.width + 1 || y > s.height + 1) ++outside;
  }
  CHECK_EQUAL(outside, 0u);

  // An open mesh: nothing is culled, both sides are drawn.
  Computed open(bumpy_disc(30), 0.05, 0.1, 1.);
  CHECK(num_vertices(open.rg) >= 3);
  std::ostringstream os2;
  const auto s2 = CGAL::render_reeb_graph_svg(os2, open.builder, open.rg, o);
  CHECK(balanced_xml(os2.str(), why));
  CHECK_EQUAL(count(os2.str(), "<polygon "), s2.drawn_faces);
  CHECK(s2.drawn_faces > num_faces(open.builder.cut_mesh()) / 2);
}

TEST_CASE("outputs: SVG raster style embeds one valid PNG per view")
{
  Computed c(icosphere(4));
  std::ostringstream os;
  CGAL::Reeb_graph_svg_options o;
  o.max_vector_faces = 100; // automatic style turns to raster
  o.height = 300;
  const auto s = CGAL::render_reeb_graph_svg(os, c.builder, c.rg, o);
  const std::string svg = os.str();
  std::string why;
  CHECK(balanced_xml(svg, why));
  CHECK(s.raster);
  CHECK_EQUAL(count(svg, "<polygon "), 0u);
  CHECK_EQUAL(count(svg, "<image "), 2u);
  const std::string key = "data:image/png;base64,";
  std::size_t images = 0;
  for(std::size_t p = svg.find(key); p != std::string::npos; p = svg.find(key, p + 1)) {
    const std::size_t e = svg.find('"', p);
    const std::vector<unsigned char> png = unbase64(svg.substr(p + key.size(), e - p - key.size()));
    int w = 0, h = 0;
    std::vector<unsigned char> rgba;
    CHECK(decode_png(png, w, h, rgba));
    CHECK(w > 10 && h > 10 && h <= s.height);
    std::size_t opaque = 0, clear = 0;
    for(std::size_t i = 3; i < rgba.size(); i += 4) { opaque += rgba[i] == 255; clear += rgba[i] == 0; }
    CHECK(opaque > rgba.size() / 4 / 3); // the sphere fills much of its panel
    CHECK(clear > 0);                    // and the corners are background
    ++images;
  }
  CHECK_EQUAL(images, 2u);
}

TEST_CASE("outputs: the deflate encoder round-trips")
{
  std::mt19937 rng(7);
  for(int trial = 0; trial < 4; ++trial) {
    std::vector<unsigned char> data;
    const std::size_t n = trial == 0 ? 0 : trial == 1 ? 5 : 100000;
    for(std::size_t i = 0; i < n; ++i)
      data.push_back(trial == 3 ? (unsigned char)(rng() & 0xFF) : (unsigned char)((i / 7) % 13 + (i % 1000 == 0 ? rng() % 3 : 0)));
    const auto z = CGAL::Reeb_graph_internal::zlib_compress(data);
    std::vector<unsigned char> back;
    CHECK(inflate_zlib(z, back));
    CHECK(back == data);
    if(trial == 2) CHECK(z.size() < data.size() / 10);
  }
}

TEST_CASE("outputs: the binary segmentation PLY holds the faces and points of the ASCII one")
{
  Computed c(torus(24, 12));
  namespace I = CGAL::Reeb_graph_io_internal;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  for(bool split : {false, true}) {
    std::string text[2];
    const CGAL::Reeb_graph_ply_encoding encodings[2] = {CGAL::Reeb_graph_ply_encoding::ascii,
                                                        CGAL::Reeb_graph_ply_encoding::binary_little_endian};
    I::Indexed_soup<Point> soups[2];
    for(int k = 0; k < 2; ++k) {
      std::ostringstream os;
      CGAL::write_reeb_graph_segmentation_ply(os, c.builder, split, encodings[k]);
      text[k] = os.str();
      const std::string path = test_files::write_file(std::string("segmentation") + (split ? "_split" : "") + std::to_string(k) + ".ply", text[k]);
      I::read_ply(path, soups[k], {});
    }
    CHECK(text[1].find("format binary_little_endian 1.0\n") != std::string::npos);
    CHECK(text[1].size() < text[0].size());
    CHECK(soups[0].points == soups[1].points);
    CHECK(soups[0].corners == soups[1].corners);
    CHECK_EQUAL(soups[1].faces, num_faces(c.builder.cut_mesh()));
    // automatic is ASCII for a small mesh
    std::ostringstream os;
    CGAL::write_reeb_graph_segmentation_ply(os, c.builder, split);
    CHECK(os.str() == text[0]);
  }
}

TEST_MAIN()
