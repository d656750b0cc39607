// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Files of per-vertex scalars: one value per line (read_scalars), or one column per frame
// (read_scalar_columns, and Reeb_graph_frame_reader, which hands out one frame at a time).

#ifndef CGAL_REEB_GRAPH_IO_READ_SCALARS_H
#define CGAL_REEB_GRAPH_IO_READ_SCALARS_H

#include <CGAL/Reeb_graph/IO/parse_text.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Reeb_graph_io_internal {

inline void check_scalars_file(const std::string& path)
{
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if(ec || !std::filesystem::exists(st)) fail(path, "cannot open the scalars file: no such file");
  if(!std::filesystem::is_regular_file(st)) fail(path, "not a regular file");
}

// Reads the rows of a scalars file, checked: calls row(values) for each row (the view is
// valid during the call). The number of columns is `expected_columns`, or that of the first
// row when it is 0; returns the number of rows after checking it is `expected_count`.
template <class Row>
std::size_t read_scalar_rows(const std::string& path, std::size_t expected_count, std::size_t& columns, Row row)
{
  check_scalars_file(path);
  Line_reader lr(path);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::vector<double> values;
  std::size_t rows = 0;
  while(lr.next(line)) {
    split_tokens(line, tok);
    if(tok.empty() || tok[0][0] == '#') continue;
    if(columns == 0) columns = tok.size();
    if(tok.size() != columns)
      fail(path, line_prefix(lr.number) + (columns == 1 ? std::string("expected one number")
                 : "expected " + std::to_string(columns) + " numbers") + ", found " + quote_token(line));
    values.resize(columns);
    for(std::size_t c = 0; c < tok.size(); ++c) {
      switch(parse_double(tok[c], values[c])) {
        case Number::not_a_number: fail(path, line_prefix(lr.number) + quote_token(tok[c]) + " is not a number");
        case Number::nan: fail(path, line_prefix(lr.number) + "NaN value " + quote_token(tok[c]));
        case Number::inf: fail(path, line_prefix(lr.number) + "infinite value " + quote_token(tok[c]));
        case Number::ok: break;
      }
    }
    row(values);
    ++rows;
  }
  if(rows != expected_count)
    fail(path, "scalars file has " + std::to_string(rows) + " values, the mesh has " +
               std::to_string(expected_count) + " vertices");
  return rows;
}

} // namespace Reeb_graph_io_internal

/*!
\ingroup PkgReebGraphRef
Reads a time-varying function: one line per vertex (in file order), one column per frame,
numbers separated by white space; blank lines and lines starting with `#` are ignored.
Returns the columns (`result[frame][vertex]`). Every line must have the same number of
columns (`expected_columns`, when not 0); errors (garbage, NaN, infinity, a wrong number of lines) name the line.
The whole function is in memory: see `Reeb_graph_frame_reader` for one frame at a time.
*/
inline std::vector<std::vector<double> > read_scalar_columns(const std::string& path, std::size_t expected_count,
                                                             std::size_t expected_columns = 0)
{
  std::vector<std::vector<double> > columns;
  std::size_t count = expected_columns;
  Reeb_graph_io_internal::read_scalar_rows(path, expected_count, count, [&](const std::vector<double>& row) {
    if(columns.empty()) {
      columns.resize(row.size());
      for(auto& c : columns) c.reserve((std::min)(expected_count, std::size_t(1) << 20));
    }
    for(std::size_t c = 0; c < row.size(); ++c) columns[c].push_back(row[c]);
  });
  if(columns.empty()) columns.resize(expected_columns);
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
  std::vector<double> values;
  values.reserve((std::min)(expected_count, std::size_t(1) << 24));
  std::size_t columns = 1;
  Reeb_graph_io_internal::read_scalar_rows(path, expected_count, columns,
                                           [&](const std::vector<double>& row) { values.push_back(row[0]); });
  return values;
}

/*!
\ingroup PkgReebGraphRef
A time-varying function read one frame at a time, for a file with the layout of
`read_scalar_columns()` (one line per vertex, one column per frame). The constructor reads and
checks the whole file once (the errors of `read_scalar_columns()`) and writes the values,
frame after frame, into an anonymous temporary file (`std::tmpfile()`, removed when the reader
is destroyed), by blocks of rows; `frame(k)` then reads frame `k` back with one read. Memory is
one frame plus a block of rows of about 32 MB, whatever the number of frames.
*/
class Reeb_graph_frame_reader
{
public:
  /// reads and checks `path`, which must have `expected_count` lines of values (one per file
  /// vertex: `report.file_vertices` for a mesh read with `read_mesh_for_reeb_graph()`)
  Reeb_graph_frame_reader(const std::string& path, std::size_t expected_count)
    : path_(path), vertices_(expected_count)
  {
    file_.reset(std::tmpfile());
    if(!file_) Reeb_graph_io_internal::fail(path, "cannot create a temporary file for the frames");
    std::vector<double> block;   // rows_per_block rows, row after row
    std::size_t block_first = 0, rows_per_block = 0;
    Reeb_graph_io_internal::read_scalar_rows(path, expected_count, frames_, [&](const std::vector<double>& row) {
      if(rows_per_block == 0) rows_per_block = (std::max)(std::size_t(1), (std::size_t(4) << 20) / row.size());
      if(block_first + block.size() / frames_ >= vertices_) return;   // too many rows: the count fails
      block.insert(block.end(), row.begin(), row.end());
      if(block.size() == rows_per_block * frames_) { write_block(block, block_first); block_first += rows_per_block; block.clear(); }
    });
    write_block(block, block_first);
  }

  /// the number of frames (columns)
  std::size_t number_of_frames() const { return frames_; }

  /// the values of frame `k` (`k < number_of_frames()`), one per line of the file
  const std::vector<double>& frame(std::size_t k)
  {
    values_.resize(vertices_);
    if(std::fseek(file_.get(), long(k * vertices_ * sizeof(double)), SEEK_SET) != 0 ||
       std::fread(values_.data(), sizeof(double), vertices_, file_.get()) != vertices_)
      Reeb_graph_io_internal::fail(path_, "cannot read frame " + std::to_string(k) + " back from the temporary file");
    return values_;
  }

private:
  struct File_closer { void operator()(std::FILE* f) const { std::fclose(f); } };

  // rows [first, first + n) of every frame: frame k's values go at k * vertices + first
  void write_block(const std::vector<double>& block, std::size_t first)
  {
    if(block.empty()) return;
    const std::size_t n = block.size() / frames_;
    std::vector<double> column(n);
    for(std::size_t k = 0; k < frames_; ++k) {
      for(std::size_t i = 0; i < n; ++i) column[i] = block[i * frames_ + k];
      if(std::fseek(file_.get(), long((k * vertices_ + first) * sizeof(double)), SEEK_SET) != 0 ||
         std::fwrite(column.data(), sizeof(double), n, file_.get()) != n)
        Reeb_graph_io_internal::fail(path_, "cannot write the frames to a temporary file (disk full?)");
    }
  }

  std::string path_;
  std::size_t vertices_ = 0, frames_ = 0;
  std::unique_ptr<std::FILE, File_closer> file_;
  std::vector<double> values_;
};

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_READ_SCALARS_H
