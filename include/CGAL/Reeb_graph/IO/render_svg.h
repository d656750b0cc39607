// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A picture of the Reeb graph without any GUI: the segmented mesh flat-shaded from a front
// and a side view, the critical loops and the graph embedding drawn over it, as one SVG.

#ifndef CGAL_REEB_GRAPH_IO_RENDER_SVG_H
#define CGAL_REEB_GRAPH_IO_RENDER_SVG_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/Reeb_graph_builder.h>
#include <CGAL/Reeb_graph/IO/write_dot.h>
#include <CGAL/Reeb_graph/IO/write_segmentation_ply.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// Options of `render_reeb_graph_svg()`.
struct Reeb_graph_svg_options
{
  /// How the mesh is drawn.
  enum class Mesh_style {
    automatic, ///< `vector` up to `max_vector_faces` drawn faces, `raster` above
    vector,    ///< one SVG polygon per drawn face, painter's algorithm
    raster     ///< one embedded PNG image per view, from a z-buffer
  };
  /// the views, drawn left to right; empty: the automatic front view
  /// (`automatic_reeb_graph_view()`) and its `side()`
  std::vector<Reeb_graph_view> views;
  /// the titles written above the views (by default "front" and "side" for the automatic views)
  std::vector<std::string> titles;
  /// the height of the drawing of the views, in pixels (a legend strip comes below)
  int height = 640;
  /// the largest width of the picture, in pixels: the views are scaled down to fit
  int max_width = 1400;
  /// how the mesh is drawn
  Mesh_style mesh_style = Mesh_style::automatic;
  /// the largest number of polygons (summed over the views) drawn in `automatic` style
  std::size_t max_vector_faces = 30000;
  /// whether back faces are culled: -1 when the mesh is closed (the default), 0 never, 1 always
  int cull_back_faces = -1;
  /// the share of light that does not depend on the angle to the head light
  double ambient = 0.3;
  /// pixels of an embedded PNG per pixel of the picture (raster style)
  int raster_scale = 1;
  bool draw_loops = true;        ///< the visible parts of the critical loops, in black
  bool draw_hidden_loops = true; ///< the hidden parts of the critical loops, thin and light
  bool draw_graph = true;        ///< the arcs of the embedding and the nodes as coloured discs
  bool draw_legend = true;       ///< a strip below the views that explains the marks
};

/// \ingroup PkgReebGraphRef
/// What `render_reeb_graph_svg()` drew.
struct Reeb_graph_svg_statistics
{
  /// @{
  /// size of the picture in pixels
  int width = 0, height = 0;
  /// @}
  std::size_t views = 0;         ///< number of views
  bool raster = false;           ///< whether the mesh was drawn as embedded PNG images
  std::size_t drawn_faces = 0;   ///< `polygon` elements written (vector style), summed over the views
  std::size_t visible_faces = 0; ///< faces that cover a sample of the z-buffer, summed over the views
  std::size_t loop_paths = 0;    ///< `path` elements written for the visible and hidden parts of the loops
  /// @{
  /// `circle` and arc `polyline` elements written, summed over the views
  std::size_t nodes = 0, arcs = 0;
  /// @}
  double seconds = 0;            ///< time spent
};

namespace Reeb_graph_internal {

// ---- PNG without zlib: LZ77 with hash chains and the fixed Huffman codes of deflate. ----

inline std::uint32_t crc32(const unsigned char* data, std::size_t n, std::uint32_t crc = 0)
{
  static const std::vector<std::uint32_t> table = [] {
    std::vector<std::uint32_t> t(256);
    for(std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for(int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for(std::size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

inline std::uint32_t adler32(const std::vector<unsigned char>& data)
{
  std::uint32_t a = 1, b = 0;
  for(std::size_t i = 0; i < data.size();) {
    const std::size_t end = (std::min)(data.size(), i + 5552);
    for(; i < end; ++i) { a += data[i]; b += a; }
    a %= 65521; b %= 65521;
  }
  return (b << 16) | a;
}

class Bit_writer
{
public:
  explicit Bit_writer(std::vector<unsigned char>& out) : out_(out) {}
  void bits(std::uint32_t value, int count) // least significant bit first
  {
    acc_ |= std::uint64_t(value) << n_;
    n_ += count;
    while(n_ >= 8) { out_.push_back((unsigned char)(acc_ & 0xFF)); acc_ >>= 8; n_ -= 8; }
  }
  void code(std::uint32_t code, int length) // Huffman codes go most significant bit first
  {
    std::uint32_t r = 0;
    for(int i = 0; i < length; ++i) r |= ((code >> i) & 1u) << (length - 1 - i);
    bits(r, length);
  }
  void flush() { if(n_ > 0) out_.push_back((unsigned char)(acc_ & 0xFF)); acc_ = 0; n_ = 0; }

private:
  std::vector<unsigned char>& out_;
  std::uint64_t acc_ = 0;
  int n_ = 0;
};

// A zlib stream of `data`: one deflate block with the fixed codes.
inline std::vector<unsigned char> zlib_compress(const std::vector<unsigned char>& data)
{
  static const int length_base[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
                                      35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static const int length_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  static const int dist_base[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769,
                                    1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  static const int dist_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
  std::vector<unsigned char> out{0x78, 0x01};
  Bit_writer w(out);
  w.bits(1, 1); // last block
  w.bits(1, 2); // fixed Huffman codes
  auto literal = [&w](int s) {
    if(s < 144) w.code(0x30 + s, 8);
    else if(s < 256) w.code(0x190 + s - 144, 9);
    else if(s < 280) w.code(s - 256, 7);
    else w.code(0xC0 + s - 280, 8);
  };
  const std::size_t n = data.size(), window = 32768;
  const int hash_bits = 15, max_chain = 48;
  std::vector<std::int64_t> head(std::size_t(1) << hash_bits, -1), prev(window, -1);
  auto hash = [&](std::size_t i) {
    const std::uint32_t x = std::uint32_t(data[i]) | (std::uint32_t(data[i + 1]) << 8) | (std::uint32_t(data[i + 2]) << 16);
    return (x * 2654435761u) >> (32 - hash_bits);
  };
  auto insert = [&](std::size_t i) {
    if(i + 2 >= n) return;
    const auto h = hash(i);
    prev[i % window] = head[h];
    head[h] = std::int64_t(i);
  };
  for(std::size_t i = 0; i < n;) {
    std::size_t best = 0, best_dist = 0;
    if(i + 2 < n) {
      std::int64_t c = head[hash(i)];
      const std::size_t limit = (std::min)(std::size_t(258), n - i);
      for(int chain = 0; c >= 0 && chain < max_chain; ++chain) {
        const std::size_t cand = std::size_t(c);
        if(i - cand > window - 1) break;
        std::size_t l = 0;
        while(l < limit && data[cand + l] == data[i + l]) ++l;
        if(l > best) { best = l; best_dist = i - cand; if(l == limit) break; }
        const std::int64_t p = prev[cand % window];
        if(p >= c) break;
        c = p;
      }
    }
    if(best >= 3) {
      int k = 28;
      while(length_base[k] > int(best)) --k;
      literal(257 + k);
      if(length_extra[k]) w.bits(std::uint32_t(best - length_base[k]), length_extra[k]);
      int d = 29;
      while(dist_base[d] > int(best_dist)) --d;
      w.code(std::uint32_t(d), 5);
      if(dist_extra[d]) w.bits(std::uint32_t(best_dist - dist_base[d]), dist_extra[d]);
      for(std::size_t j = 0; j < best; ++j) insert(i + j);
      i += best;
    } else {
      literal(data[i]);
      insert(i);
      ++i;
    }
  }
  literal(256);
  w.flush();
  const std::uint32_t a = adler32(data);
  for(int s = 24; s >= 0; s -= 8) out.push_back((unsigned char)((a >> s) & 0xFF));
  return out;
}

// A PNG file of an 8-bit RGBA image, rows top to bottom.
inline std::vector<unsigned char> encode_png_rgba(int width, int height, const std::vector<unsigned char>& rgba)
{
  const std::size_t stride = std::size_t(width) * 4;
  std::vector<unsigned char> raw;
  raw.reserve((stride + 1) * std::size_t(height));
  std::vector<unsigned char> candidate(stride), best(stride);
  for(int y = 0; y < height; ++y) {
    const unsigned char* row = &rgba[std::size_t(y) * stride];
    const unsigned char* up = y > 0 ? row - stride : nullptr;
    long best_cost = -1;
    int best_filter = 0;
    for(int filter = 0; filter < 5; ++filter) {
      long cost = 0;
      for(std::size_t i = 0; i < stride; ++i) {
        const int a = i >= 4 ? row[i - 4] : 0, b = up ? up[i] : 0, c = (up && i >= 4) ? up[i - 4] : 0;
        int pred = 0;
        switch(filter) {
          case 1: pred = a; break;
          case 2: pred = b; break;
          case 3: pred = (a + b) / 2; break;
          case 4: {
            const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
            pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
            break;
          }
          default: break;
        }
        candidate[i] = (unsigned char)((row[i] - pred) & 0xFF);
        cost += candidate[i] < 128 ? candidate[i] : 256 - candidate[i];
      }
      if(best_cost < 0 || cost < best_cost) { best_cost = cost; best_filter = filter; best.swap(candidate); }
    }
    raw.push_back((unsigned char)best_filter);
    raw.insert(raw.end(), best.begin(), best.end());
  }
  std::vector<unsigned char> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  auto chunk = [&png](const char* type, const std::vector<unsigned char>& body) {
    const std::uint32_t n = std::uint32_t(body.size());
    for(int s = 24; s >= 0; s -= 8) png.push_back((unsigned char)((n >> s) & 0xFF));
    const std::size_t start = png.size();
    png.insert(png.end(), type, type + 4);
    png.insert(png.end(), body.begin(), body.end());
    const std::uint32_t crc = crc32(&png[start], png.size() - start);
    for(int s = 24; s >= 0; s -= 8) png.push_back((unsigned char)((crc >> s) & 0xFF));
  };
  std::vector<unsigned char> ihdr;
  for(std::uint32_t v : {std::uint32_t(width), std::uint32_t(height)})
    for(int s = 24; s >= 0; s -= 8) ihdr.push_back((unsigned char)((v >> s) & 0xFF));
  for(unsigned char c : {8, 6, 0, 0, 0}) ihdr.push_back(c); // 8 bits, RGBA, deflate, no interlace
  chunk("IHDR", ihdr);
  chunk("IDAT", zlib_compress(raw));
  chunk("IEND", {});
  return png;
}

inline std::string base64(const std::vector<unsigned char>& data)
{
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s;
  s.reserve((data.size() + 2) / 3 * 4);
  for(std::size_t i = 0; i < data.size(); i += 3) {
    const std::uint32_t x = (std::uint32_t(data[i]) << 16) | (i + 1 < data.size() ? std::uint32_t(data[i + 1]) << 8 : 0) |
                            (i + 2 < data.size() ? std::uint32_t(data[i + 2]) : 0);
    s += digits[(x >> 18) & 63];
    s += digits[(x >> 12) & 63];
    s += i + 1 < data.size() ? digits[(x >> 6) & 63] : '=';
    s += i + 2 < data.size() ? digits[x & 63] : '=';
  }
  return s;
}

// ---- The scene and its rendering. ----

struct Svg_scene
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::uint32_t, 3> > faces;
  std::vector<Reeb_graph_color> face_color;
  bool closed = false;
  std::vector<std::vector<Eigen::Vector3d> > loops;
  std::vector<std::pair<Eigen::Vector3d, Critical_point_type> > nodes;
  std::vector<std::vector<Eigen::Vector3d> > arcs;
};

inline void append_number(std::string& s, double x)
{
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.1f", std::abs(x) < 0.05 ? 0. : x);
  s.append(buf, std::size_t(n));
}

inline void append_point(std::string& s, double x, double y)
{
  append_number(s, x);
  s += ',';
  append_number(s, y);
}

// One view: projected points, z-buffer with face ids at `ss` samples per pixel and axis.
class Svg_view_renderer
{
public:
  static constexpr std::uint32_t no_face = 0xFFFFFFFFu;

  Svg_view_renderer(const Svg_scene& scene, const Reeb_graph_view& view)
    : scene_(scene), r_(vec(view.right())), u_(vec(view.unit_up())), d_(vec(view.unit_direction()))
  {
    proj_.reserve(scene.points.size());
    lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
    hi_ = -lo_;
    for(const auto& p : scene.points) {
      proj_.emplace_back(p.dot(r_), p.dot(u_), p.dot(d_));
      lo_ = lo_.cwiseMin(proj_.back().head<2>());
      hi_ = hi_.cwiseMax(proj_.back().head<2>());
    }
    if(scene.points.empty()) lo_ = hi_ = Eigen::Vector2d::Zero();
  }

  Eigen::Vector2d extent() const { return hi_ - lo_; }

  // Picture coordinates of the panel: scale (pixels per unit) and margin, panel size.
  void layout(double scale, double margin, int panel_width, int panel_height, int ss, int cull, double ambient)
  {
    scale_ = scale; margin_ = margin; w_ = panel_width; h_ = panel_height; ss_ = ss;
    ambient_ = ambient;
    cull_ = cull < 0 ? scene_.closed : cull > 0;
    rasterize();
  }

  // The pixel position of a 3D point and its depth.
  Eigen::Vector3d screen(const Eigen::Vector3d& p) const
  { return to_screen(Eigen::Vector3d(p.dot(r_), p.dot(u_), p.dot(d_))); }

  std::size_t visible_faces() const
  {
    std::size_t n = 0;
    for(std::uint32_t c : coverage_) n += c > 0;
    return n;
  }

  // Painter's algorithm: the faces that cover a sample, back to front.
  std::size_t write_polygons(std::ostream& os) const
  {
    std::vector<std::uint32_t> drawn;
    for(std::uint32_t f = 0; f < coverage_.size(); ++f) if(coverage_[f] > 0) drawn.push_back(f);
    std::vector<double> depth(scene_.faces.size(), 0.);
    for(std::uint32_t f : drawn)
      for(std::uint32_t v : scene_.faces[f]) depth[f] += proj_[v](2);
    std::stable_sort(drawn.begin(), drawn.end(), [&](std::uint32_t a, std::uint32_t b) { return depth[a] > depth[b]; });
    std::string s;
    s.reserve(100 * drawn.size() + 100);
    s += "<g class=\"mesh\" stroke-width=\"0.5\" stroke-linejoin=\"round\">\n";
    for(std::uint32_t f : drawn) {
      s += "<polygon points=\"";
      for(int k = 0; k < 3; ++k) {
        const Eigen::Vector3d q = to_screen(proj_[scene_.faces[f][k]]);
        if(k) s += ' ';
        append_point(s, q(0), q(1));
      }
      const std::string c = shaded(f).hex();
      s += "\" fill=\""; s += c; s += "\" stroke=\""; s += c; s += "\"/>\n";
    }
    s += "</g>\n";
    os << s;
    return drawn.size();
  }

  // The z-buffer resolved into an embedded PNG image of the panel.
  void write_image(std::ostream& os) const
  {
    const int sub = ss_ / raster_scale_hint();
    const int W = w_ * raster_scale_hint(), H = h_ * raster_scale_hint();
    std::vector<unsigned char> rgba(std::size_t(W) * std::size_t(H) * 4, 0);
    std::vector<Reeb_graph_color> shade(scene_.faces.size());
    for(std::uint32_t f = 0; f < coverage_.size(); ++f) if(coverage_[f] > 0) shade[f] = shaded(f);
    for(int y = 0; y < H; ++y)
      for(int x = 0; x < W; ++x) {
        int sum[3] = {0, 0, 0}, count = 0;
        for(int j = 0; j < sub; ++j)
          for(int i = 0; i < sub; ++i) {
            const std::uint32_t f = id_[std::size_t(y * sub + j) * std::size_t(W_) + std::size_t(x * sub + i)];
            if(f == no_face) continue;
            sum[0] += shade[f].r; sum[1] += shade[f].g; sum[2] += shade[f].b;
            ++count;
          }
        unsigned char* px = &rgba[(std::size_t(y) * std::size_t(W) + std::size_t(x)) * 4];
        if(count) for(int k = 0; k < 3; ++k) px[k] = (unsigned char)((sum[k] + count / 2) / count);
        px[3] = (unsigned char)((255 * count + sub * sub / 2) / (sub * sub));
      }
    os << "<image class=\"mesh\" x=\"0\" y=\"0\" width=\"" << w_ << "\" height=\"" << h_
       << "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,"
       << base64(encode_png_rgba(W, H, rgba)) << "\"/>\n";
  }

  void set_raster_scale(int s) { raster_scale_ = s; }

  // Splits `poly` into its visible and hidden parts against the z-buffer, as path data.
  void loop_paths(const std::vector<Eigen::Vector3d>& poly, std::string& visible, std::string& hidden) const
  {
    int state = -1;
    std::vector<Eigen::Vector2d> run;
    auto flush = [&]() {
      if(run.size() >= 2) {
        std::string& s = state == 1 ? visible : hidden;
        for(std::size_t k = 0; k < run.size(); ++k) { s += k ? 'L' : 'M'; append_point(s, run[k](0), run[k](1)); }
      }
      run.clear();
    };
    for(std::size_t i = 0; i + 1 < poly.size(); ++i) {
      const Eigen::Vector3d a = screen(poly[i]), b = screen(poly[i + 1]);
      const double length = (b - a).head<2>().norm();
      const int n = (std::max)(1, int(std::ceil(length / 0.75)));
      auto at = [&](double t) { return Eigen::Vector2d((a + (b - a) * t).head<2>()); };
      int next_state = is_visible(a + (b - a) * (0.5 / n));
      for(int k = 0; k < n; ++k) {
        const int s = next_state;
        next_state = k + 1 < n ? is_visible(a + (b - a) * ((k + 1.5) / n)) : -2;
        if(s != state) { flush(); state = s; run.push_back(at(double(k) / n)); }
        if(k + 1 == n || next_state != s) run.push_back(at(double(k + 1) / n));
      }
    }
    flush();
  }

private:
  static Eigen::Vector3d vec(const Reeb_graph_view::Vector& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

  int raster_scale_hint() const { return raster_scale_; }

  Eigen::Vector3d to_screen(const Eigen::Vector3d& q) const
  { return Eigen::Vector3d(margin_ + (q(0) - lo_(0)) * scale_, margin_ + (hi_(1) - q(1)) * scale_, q(2)); }

  Reeb_graph_color shaded(std::uint32_t f) const
  {
    const double light = ambient_ + (1 - ambient_) * cosine_[f];
    const Reeb_graph_color& c = scene_.face_color[f];
    auto mul = [light](unsigned char x) { return (unsigned char)(std::lround((std::min)(255., x * light))); };
    return {mul(c.r), mul(c.g), mul(c.b)};
  }

  int is_visible(const Eigen::Vector3d& p) const
  {
    const int x = int(std::floor(p(0) * ss_)), y = int(std::floor(p(1) * ss_));
    double zmax = -std::numeric_limits<double>::infinity();
    for(int j = y - 1; j <= y + 1; ++j)
      for(int i = x - 1; i <= x + 1; ++i) {
        if(i < 0 || j < 0 || i >= W_ || j >= H_) return 1;
        const float z = z_[std::size_t(j) * std::size_t(W_) + std::size_t(i)];
        if(!(z < std::numeric_limits<float>::max())) return 1; // background next to the point
        zmax = (std::max)(zmax, double(z));
      }
    return p(2) <= zmax + depth_tolerance_ ? 1 : 0;
  }

  void rasterize()
  {
    W_ = w_ * ss_;
    H_ = h_ * ss_;
    z_.assign(std::size_t(W_) * std::size_t(H_), std::numeric_limits<float>::max());
    id_.assign(z_.size(), no_face);
    coverage_.assign(scene_.faces.size(), 0);
    cosine_.assign(scene_.faces.size(), 0.);
    double zlo = std::numeric_limits<double>::max(), zhi = -zlo;
    for(const auto& q : proj_) { zlo = (std::min)(zlo, q(2)); zhi = (std::max)(zhi, q(2)); }
    depth_tolerance_ = proj_.empty() ? 0. : 1e-4 * ((zhi - zlo) + extent().norm()) + 0.5 / (scale_ * ss_);
    for(std::uint32_t f = 0; f < scene_.faces.size(); ++f) {
      const auto& t = scene_.faces[f];
      const Eigen::Vector3d n = (scene_.points[t[1]] - scene_.points[t[0]]).cross(scene_.points[t[2]] - scene_.points[t[0]]);
      const double len = n.norm();
      if(!(len > 0)) continue;
      const double facing = n.dot(d_) / len; // < 0: the face looks at the viewer
      if(cull_ && facing >= 0) continue;
      cosine_[f] = std::abs(facing);
      Eigen::Vector3d v[3];
      for(int k = 0; k < 3; ++k) { v[k] = to_screen(proj_[t[k]]); v[k](0) *= ss_; v[k](1) *= ss_; }
      const double area = (v[1](0) - v[0](0)) * (v[2](1) - v[0](1)) - (v[2](0) - v[0](0)) * (v[1](1) - v[0](1));
      if(area == 0) continue;
      const int x0 = (std::max)(0, int(std::floor((std::min)({v[0](0), v[1](0), v[2](0)}))));
      const int x1 = (std::min)(W_ - 1, int(std::ceil((std::max)({v[0](0), v[1](0), v[2](0)}))));
      const int y0 = (std::max)(0, int(std::floor((std::min)({v[0](1), v[1](1), v[2](1)}))));
      const int y1 = (std::min)(H_ - 1, int(std::ceil((std::max)({v[0](1), v[1](1), v[2](1)}))));
      const double inv = 1. / area;
      for(int y = y0; y <= y1; ++y)
        for(int x = x0; x <= x1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          const double w0 = ((v[2](0) - v[1](0)) * (py - v[1](1)) - (v[2](1) - v[1](1)) * (px - v[1](0))) * inv;
          const double w1 = ((v[0](0) - v[2](0)) * (py - v[2](1)) - (v[0](1) - v[2](1)) * (px - v[2](0))) * inv;
          const double w2 = 1. - w0 - w1;
          if(w0 < 0 || w1 < 0 || w2 < 0) continue;
          const float z = float(w0 * v[0](2) + w1 * v[1](2) + w2 * v[2](2));
          const std::size_t s = std::size_t(y) * std::size_t(W_) + std::size_t(x);
          if(z < z_[s]) { z_[s] = z; id_[s] = f; }
        }
    }
    for(std::uint32_t f : id_) if(f != no_face) ++coverage_[f];
  }

  const Svg_scene& scene_;
  Eigen::Vector3d r_, u_, d_;
  std::vector<Eigen::Vector3d> proj_;
  Eigen::Vector2d lo_, hi_;
  double scale_ = 1, margin_ = 0, ambient_ = 0.3, depth_tolerance_ = 0;
  int w_ = 0, h_ = 0, ss_ = 2, W_ = 0, H_ = 0, raster_scale_ = 1;
  bool cull_ = false;
  std::vector<float> z_;
  std::vector<std::uint32_t> id_, coverage_;
  std::vector<double> cosine_;
};

inline Reeb_graph_svg_statistics render_svg(std::ostream& os, const Svg_scene& scene, const Reeb_graph_view& front,
                                            const Reeb_graph_svg_options& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  Reeb_graph_svg_statistics stats;
  std::vector<Reeb_graph_view> views = options.views;
  std::vector<std::string> titles = options.titles;
  if(views.empty()) {
    views = {front, front.side()};
    if(titles.empty()) titles = {"front", "side"};
  }
  const int raster_scale = (std::max)(1, options.raster_scale);
  const int ss = 2 * raster_scale;
  std::vector<Svg_view_renderer> renderers;
  for(const auto& v : views) renderers.emplace_back(scene, v);

  // One scale for all the views: they share the up axis, hence the height.
  const double margin = 14, title_height = titles.empty() ? 0 : 18;
  double height_units = 0, width_units = 0;
  for(const auto& r : renderers) { height_units = (std::max)(height_units, r.extent()(1)); width_units += r.extent()(0); }
  const double avail_h = (std::max)(16., options.height - 2 * margin - title_height);
  const double avail_w = (std::max)(16., options.max_width - 2 * margin * double(views.size()));
  double scale = (std::min)(height_units > 0 ? avail_h / height_units : 1e300, width_units > 0 ? avail_w / width_units : 1e300);
  if(!(scale < 1e300)) scale = 1;
  const int panel_h = int(std::ceil(height_units * scale + 2 * margin));
  std::vector<int> panel_w;
  int width = 0;
  for(auto& r : renderers) {
    panel_w.push_back(int(std::ceil(r.extent()(0) * scale + 2 * margin)));
    r.set_raster_scale(raster_scale);
    r.layout(scale, margin, panel_w.back(), panel_h, ss, options.cull_back_faces, options.ambient);
    stats.visible_faces += r.visible_faces();
    width += panel_w.back();
  }
  // The legend needs 560 pixels for its marks and 240 more for the counts, or a second row.
  const int panels_width = width;
  if(options.draw_legend) width = (std::max)(width, 560);
  const bool one_legend_row = width >= 800;
  const int legend_h = options.draw_legend ? (one_legend_row ? 30 : 50) : 0;
  const int height = int(title_height) + panel_h + legend_h;
  stats.width = width;
  stats.height = height;
  stats.views = views.size();
  stats.raster = options.mesh_style == Reeb_graph_svg_options::Mesh_style::raster ||
                 (options.mesh_style == Reeb_graph_svg_options::Mesh_style::automatic && stats.visible_faces > options.max_vector_faces);

  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\""
     << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
     << "<title>Reeb graph: " << scene.nodes.size() << " nodes, " << scene.arcs.size() << " arcs</title>\n"
     << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << "\" fill=\"#ffffff\"/>\n";
  const double node_radius = (std::min)(6., (std::max)(3., panel_h / 110.));
  int x_offset = (width - panels_width) / 2;
  for(std::size_t v = 0; v < renderers.size(); ++v) {
    const auto& r = renderers[v];
    if(v < titles.size())
      os << "<text x=\"" << x_offset + margin << "\" y=\"" << title_height - 4
         << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"14\" fill=\"#444444\">" << titles[v] << "</text>\n";
    os << "<g class=\"view\" transform=\"translate(" << x_offset << ',' << title_height << ")\">\n";
    if(stats.raster) r.write_image(os);
    else stats.drawn_faces += r.write_polygons(os);
    if(options.draw_loops || options.draw_hidden_loops) {
      std::string visible, hidden;
      for(const auto& loop : scene.loops) {
        std::string a, b;
        r.loop_paths(loop, a, b);
        if(!a.empty()) { visible += "<path d=\""; visible += a; visible += "\"/>\n"; ++stats.loop_paths; }
        if(!b.empty()) { hidden += "<path d=\""; hidden += b; hidden += "\"/>\n"; ++stats.loop_paths; }
      }
      if(!options.draw_hidden_loops) hidden.clear();
      if(!options.draw_loops) visible.clear();
      if(!hidden.empty())
        os << "<g class=\"hidden-loops\" fill=\"none\" stroke=\"#000000\" stroke-opacity=\"0.35\" stroke-width=\"0.8\" "
              "stroke-dasharray=\"3,2\">\n" << hidden << "</g>\n";
      if(!visible.empty())
        os << "<g class=\"loops\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.6\" stroke-linejoin=\"round\" "
              "stroke-linecap=\"round\">\n" << visible << "</g>\n";
    }
    if(options.draw_graph) {
      std::string arcs;
      for(const auto& arc : scene.arcs) {
        if(arc.size() < 2) continue;
        std::string pts;
        for(std::size_t k = 0; k < arc.size(); ++k) {
          const Eigen::Vector3d q = r.screen(arc[k]);
          if(k) pts += ' ';
          append_point(pts, q(0), q(1));
        }
        arcs += "<polyline points=\"" + pts + "\"/>\n";
        ++stats.arcs;
      }
      // A light halo under the dark arcs keeps them readable on any patch colour.
      os << "<g class=\"arcs-halo\" fill=\"none\" stroke=\"#ffffff\" stroke-opacity=\"0.75\" stroke-width=\"5.5\" "
            "stroke-linejoin=\"round\" stroke-linecap=\"round\">\n" << arcs << "</g>\n"
         << "<g class=\"arcs\" fill=\"none\" stroke=\"#1a1a1a\" stroke-width=\"2.4\" stroke-linejoin=\"round\" "
            "stroke-linecap=\"round\">\n" << arcs << "</g>\n";
      os << "<g class=\"nodes\" stroke=\"#000000\" stroke-width=\"1.2\">\n";
      for(const auto& [p, type] : scene.nodes) {
        const Eigen::Vector3d q = r.screen(p);
        std::string s = "<circle cx=\"";
        append_number(s, q(0)); s += "\" cy=\""; append_number(s, q(1)); s += "\" r=\"";
        append_number(s, node_radius);
        s += "\" fill=\"" + reeb_graph_node_color(type).hex() + "\"/>\n";
        os << s;
        ++stats.nodes;
      }
      os << "</g>\n";
    }
    os << "</g>\n";
    x_offset += panel_w[v];
  }
  if(options.draw_legend) {
    const double y = title_height + panel_h + 15;
    os << "<g class=\"legend\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\" fill=\"#333333\">\n";
    double x = margin;
    const std::pair<Critical_point_type, const char*> kinds[3] = {
        {Critical_point_type::minimum, "minimum"}, {Critical_point_type::saddle, "saddle"}, {Critical_point_type::maximum, "maximum"}};
    for(const auto& [type, name] : kinds) {
      os << "<circle cx=\"" << x + 5 << "\" cy=\"" << y << "\" r=\"5\" fill=\"" << reeb_graph_node_color(type).hex()
         << "\" stroke=\"#000000\" stroke-width=\"1.2\"/><text x=\"" << x + 15 << "\" y=\"" << y + 4.5 << "\">" << name
         << "</text>\n";
      x += 90;
    }
    os << "<line x1=\"" << x << "\" y1=\"" << y << "\" x2=\"" << x + 24 << "\" y2=\"" << y
       << "\" stroke=\"#000000\" stroke-width=\"1.6\"/><text x=\"" << x + 30 << "\" y=\"" << y + 4.5
       << "\">critical loop</text>\n";
    x += 130;
    os << "<line x1=\"" << x << "\" y1=\"" << y << "\" x2=\"" << x + 24 << "\" y2=\"" << y
       << "\" stroke=\"#1a1a1a\" stroke-width=\"2.4\"/><text x=\"" << x + 30 << "\" y=\"" << y + 4.5
       << "\">Reeb graph arc</text>\n";
    x = one_legend_row ? x + 150 : margin;
    os << "<text x=\"" << x << "\" y=\"" << (one_legend_row ? y : y + 20) + 4.5 << "\">" << scene.nodes.size() << " nodes, " << scene.arcs.size()
       << " arcs; colours: one per arc</text>\n</g>\n";
  }
  os << "</svg>\n";
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

} // namespace Reeb_graph_internal

/*!
\ingroup PkgReebGraphRef
draws the last computation of `builder`, whose graph is `rg`, as an SVG picture: the mesh cut
along the critical loops (`builder.cut_mesh()`) seen from each view, next to each other (by
default the automatic front view `automatic_reeb_graph_view()` and its side view), each face
in the colour of its arc (`reeb_graph_patch_color()`) times a Lambert shade under a head
light; the visible parts of the critical loops in black, their hidden parts thin and light;
the embedding of the graph over everything, arcs as dark polylines and nodes as discs of the
colour of their type (`reeb_graph_node_color()`); and a legend strip.

The mesh is projected orthographically; back faces are culled when the mesh is closed.
Visibility comes from a z-buffer with 2×2 samples per pixel. In vector style, each face that
covers a sample (the faces that are hidden or smaller than about a quarter of a pixel do not)
is one `polygon`, written back to front (painter's algorithm). In raster style, the z-buffer
itself is resolved into one PNG image per view (antialiased, transparent background),
embedded in the SVG: the size of the file then does not grow with the number of faces. By
default the style is vector up to `options.max_vector_faces` polygons, raster above.

Writes nothing but to `os`; returns what it drew.
*/
template <class TriangleMesh, class Traits, class ConcurrencyTag, class ReebGraph>
Reeb_graph_svg_statistics render_reeb_graph_svg(std::ostream& os, const Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>& builder,
                                                 const ReebGraph& rg, const Reeb_graph_svg_options& options = {})
{
  typedef typename Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>::Cut_mesh Mesh;
  const Mesh& m = builder.cut_mesh();
  auto vec = [](const auto& p) { return Eigen::Vector3d(to_double(p.x()), to_double(p.y()), to_double(p.z())); };
  Reeb_graph_internal::Svg_scene scene;
  std::vector<std::uint32_t> id(m.num_vertices(), 0);
  for(auto v : m.vertices()) { id[std::size_t(v)] = std::uint32_t(scene.points.size()); scene.points.push_back(vec(m.point(v))); }
  for(auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for(auto v : vertices_around_face(m.halfedge(f), m)) { if(k < 3) t[k] = id[std::size_t(v)]; ++k; }
    scene.faces.push_back(t);
    scene.face_color.push_back(reeb_graph_patch_color(builder.arc_of_face(f)));
  }
  scene.closed = is_closed(m);
  for(std::size_t i = 0; i < builder.number_of_critical_contours(); ++i) {
    scene.loops.emplace_back();
    for(const auto& p : builder.critical_contour_polyline(i)) scene.loops.back().push_back(vec(p));
  }
  for(auto v : make_range(vertices(rg))) scene.nodes.push_back({vec(rg[v].point), rg[v].type});
  for(auto e : make_range(edges(rg))) {
    scene.arcs.emplace_back();
    for(const auto& p : rg[e].embedding) scene.arcs.back().push_back(vec(p));
  }
  const Reeb_graph_view front = options.views.empty() ? automatic_reeb_graph_view(m, rg) : options.views.front();
  return Reeb_graph_internal::render_svg(os, scene, front, options);
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_RENDER_SVG_H
