// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The text layer shared by the readers: errors, numbers, tokens, and a file read by large
// chunks and handed out line by line (or byte by byte for binary data).

#ifndef CGAL_REEB_GRAPH_IO_PARSE_TEXT_H
#define CGAL_REEB_GRAPH_IO_PARSE_TEXT_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
Called by the readers of this package while they read a large file: `step` names what is being
done ("reading", "validating", ...), `fraction` is how far it is, in `[0, 1]`. The readers call
it at most a few hundred times per file. An empty function is not called.
*/
typedef std::function<void(const char* step, double fraction)> Reeb_graph_read_progress;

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

// std::isspace in the "C" locale, without the locale look-up
inline bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

enum class Number { ok, not_a_number, nan, inf };

// The slow, complete path of parse_double(): NaN and infinity spellings, hexadecimal, overflow
// and underflow.
inline Number parse_double_carefully(std::string_view t, double& out)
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

// Parses the whole token as a double, independently of the locale. NaN and infinite values
// (also overflows such as 1e999) are told apart from non-numbers; underflows give 0.
// The usual token (an optional '-', then a digit or '.') goes straight to std::from_chars
// (libstdc++ 12 implements it with the fast_float algorithm); anything unusual, or a result
// that is not a plain finite number, takes the careful path, so both give the same outcome.
inline Number parse_double(std::string_view t, double& out)
{
  const char* b = t.data();
  const char* e = b + t.size();
  const char* digits = (b != e && *b == '-') ? b + 1 : b;
  if(digits != e && ((*digits >= '0' && *digits <= '9') || *digits == '.') &&
     !(e - digits > 1 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))) {
    double v;
    const auto res = std::from_chars(b, e, v, std::chars_format::general);
    if(res.ec == std::errc() && res.ptr == e && std::isfinite(v)) { out = v; return Number::ok; }
  }
  return parse_double_carefully(t, out);
}

// The fast paths of the readers: the next number of `p`, a token on its own that parse_double()
// (or parse_integer()) would read as a plain finite number (or a non-negative integer of at
// most 18 digits); false, with nothing read, for anything else, which the reader then hands
// to its complete path, so that every message stays the same.
inline bool next_plain_double(const char*& p, const char* end, double& out)
{
  while(p != end && is_space(*p)) ++p;
  const char* b = p;
  const char* digits = (b != end && *b == '-') ? b + 1 : b;
  if(digits == end || !((*digits >= '0' && *digits <= '9') || *digits == '.')) return false;
  if(end - digits > 1 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) return false;
  double v;
  const auto res = std::from_chars(b, end, v, std::chars_format::general);
  if(res.ec != std::errc() || (res.ptr != end && !is_space(*res.ptr)) || !std::isfinite(v)) return false;
  out = v;
  p = res.ptr;
  return true;
}

inline bool next_plain_index(const char*& p, const char* end, std::uint64_t& out)
{
  while(p != end && is_space(*p)) ++p;
  const char* q = p;
  std::uint64_t v = 0;
  while(q != end && q - p < 18 && *q >= '0' && *q <= '9') v = 10 * v + std::uint64_t(*q++ - '0');
  if(q == p || (q != end && !is_space(*q))) return false;
  out = v;
  p = q;
  return true;
}

// Parses the whole token as a (possibly signed) integer. A token of at most 18 digits (every
// index and count of a real file) is read by a plain loop, the others by std::from_chars.
inline bool parse_integer(std::string_view t, long long& out)
{
  if(t.empty()) return false;
  if(t.size() <= 18) {
    long long v = 0;
    std::size_t i = 0;
    for(; i < t.size(); ++i) {
      const unsigned d = unsigned(static_cast<unsigned char>(t[i])) - unsigned('0');
      if(d > 9) break;
      v = 10 * v + (long long)d;
    }
    if(i == t.size()) { out = v; return true; }
  }
  std::string_view s = t;
  if(s[0] == '+') s.remove_prefix(1);
  if(s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

// The white-space separated tokens of `line`; the views point into `line`.
inline void split_tokens(std::string_view line, std::vector<std::string_view>& out)
{
  out.clear();
  const char* p = line.data();
  const char* const end = p + line.size();
  while(p != end) {
    while(p != end && is_space(*p)) ++p;
    if(p == end) break;
    const char* q = p;
    while(q != end && !is_space(*q)) ++q;
    out.emplace_back(p, std::size_t(q - p));
    p = q;
  }
}

// Reads a file by chunks of a few megabytes and hands out its lines (split at '\n', without a
// final '\r', like std::getline) or its bytes; counts the lines. A line stays valid until the
// next call. Memory does not depend on the size of the file, only on its longest line.
class Line_reader
{
public:
  Line_reader(const std::string& path, Reeb_graph_read_progress progress = {}, const char* step = "reading")
    : path_(path), progress_(std::move(progress)), step_(step)
  {
    file_.reset(std::fopen(path.c_str(), "rb"));
    if(!file_) fail(path, std::string("cannot open the file for reading (") + std::strerror(errno) + ")");
    std::error_code ec;
    size_ = std::filesystem::file_size(path, ec);
    if(ec) size_ = 0;
    // a small file gets a buffer of its size (+1 to see the end at the first read)
    buffer_.resize(std::size_t((std::min)(std::uintmax_t(chunk), (std::max)(size_, std::uintmax_t(4095)) + 1)));
  }

  std::size_t number = 0;   // of the last line handed out

  bool next(std::string_view& line)
  {
    for(;;) {
      const char* b = buffer_.data() + begin_;
      const char* nl = static_cast<const char*>(std::memchr(b, '\n', end_ - begin_));
      if(nl != nullptr) {
        line = std::string_view(b, std::size_t(nl - b));
        begin_ += line.size() + 1;
        break;
      }
      if(eof_) {
        if(begin_ == end_) return false;
        line = std::string_view(b, end_ - begin_);   // a last line without '\n'
        begin_ = end_;
        break;
      }
      refill();
    }
    ++number;
    if(!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return true;
  }

  // the next line with some content once the text after `comment` is removed (0: no comment)
  bool next_content(std::string_view& line, std::vector<std::string_view>& tokens, char comment)
  {
    while(next(line)) {
      if(comment != 0) {
        const std::size_t pos = line.find(comment);
        if(pos != std::string_view::npos) line = line.substr(0, pos);
      }
      split_tokens(line, tokens);
      if(!tokens.empty()) return true;
    }
    return false;
  }

  // the next line with a non-blank character once the text after `comment` is removed, not
  // split into tokens (the readers' fast paths parse it directly)
  bool next_nonblank(std::string_view& line, char comment)
  {
    while(next(line)) {
      const std::size_t pos = line.find(comment);
      if(pos != std::string_view::npos) line = line.substr(0, pos);
      for(char c : line) if(!is_space(c)) return true;
    }
    return false;
  }

  // copies the next n bytes to out; false (and nothing copied) if fewer are left
  bool read_bytes(void* out, std::size_t n)
  {
    while(end_ - begin_ < n && !eof_) refill();
    if(end_ - begin_ < n) return false;
    std::memcpy(out, buffer_.data() + begin_, n);
    begin_ += n;
    return true;
  }

  // the bytes of the file not handed out yet, without reading them
  std::uintmax_t bytes_left() const { return size_ >= position() ? size_ - position() : 0; }
  std::uintmax_t position() const { return consumed_before_buffer_ + begin_; }
  std::uintmax_t file_size() const { return size_; }

  // whether the rest of the file is white space only
  bool only_space_left()
  {
    for(;;) {
      for(; begin_ != end_; ++begin_) if(!is_space(buffer_[begin_])) return false;
      if(eof_) return true;
      refill();
    }
  }

private:
  static constexpr std::size_t chunk = std::size_t(4) << 20;

  struct File_closer { void operator()(std::FILE* f) const { std::fclose(f); } };

  // keeps the unread bytes, appends the next chunk of the file (growing the buffer when the
  // bytes kept, part of one long line, fill more than half of it)
  void refill()
  {
    const std::size_t kept = end_ - begin_;
    if(begin_ != 0) {
      std::memmove(buffer_.data(), buffer_.data() + begin_, kept);
      consumed_before_buffer_ += begin_;
      begin_ = 0;
    }
    end_ = kept;
    if(end_ > buffer_.size() / 2) buffer_.resize(buffer_.size() * 2);
    const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
    end_ += got;
    if(got == 0) {
      if(std::ferror(file_.get())) fail(path_, "read error");
      eof_ = true;
    }
    if(progress_ && size_ > 0) progress_(step_, double(consumed_before_buffer_) / double(size_));
  }

  std::string path_;
  std::unique_ptr<std::FILE, File_closer> file_;
  Reeb_graph_read_progress progress_;
  const char* step_;
  std::uintmax_t size_ = 0, consumed_before_buffer_ = 0;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
};

// What a reader produces: the points and the faces of the file, indexed like the file.
template <class Point_3>
struct Indexed_soup
{
  std::vector<Point_3> points;
  std::vector<std::uint32_t> corners;    // the vertex indices of all faces, face after face
  std::vector<std::size_t> face_start;   // face f is corners[face_start[f], face_start[f + 1]);
                                         // empty while every face is a triangle (3 f)
  std::size_t faces = 0;

  bool all_triangles() const { return face_start.empty(); }
  std::size_t begin_of(std::size_t f) const { return face_start.empty() ? 3 * f : face_start[f]; }
  std::size_t size_of(std::size_t f) const { return face_start.empty() ? 3 : face_start[f + 1] - face_start[f]; }

  // call after the corners of the face were appended
  void end_face(std::size_t size)
  {
    if(size != 3 && face_start.empty()) {
      face_start.reserve(faces + 2);
      for(std::size_t f = 0; f <= faces; ++f) face_start.push_back(3 * f);
    }
    ++faces;
    if(!face_start.empty()) face_start.push_back(corners.size());
  }
};

// Surface_mesh numbers its elements with 32 bits
inline void check_vertex_count(const std::string& path, std::size_t count)
{
  if(count > std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    fail(path, "more than 4294967295 vertices: too many for a Surface_mesh");
}

inline std::string lower_extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  if(!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_PARSE_TEXT_H
