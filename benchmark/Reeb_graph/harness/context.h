// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every section of a run shares: the options and raw.csv.

#ifndef REEB_GRAPH_BENCHMARK_CONTEXT_H
#define REEB_GRAPH_BENCHMARK_CONTEXT_H

#include "meshes.h"
#include "options.h"
#include "raw_csv.h"

#include <filesystem>
#include <iostream>
#include <string>

namespace bench {

struct Context
{
  explicit Context(const Options& o) : opt(o), raw((std::filesystem::path(o.out_dir) / "raw.csv").string()) {}

  // The --only filter on mesh names.
  bool wanted(const std::string& name) const { return opt.only.empty() || name.find(opt.only) != std::string::npos; }
  // The --max-n limit.
  bool too_large(std::size_t n) const { return opt.max_n && n > opt.max_n; }

  const Options& opt;
  Raw_csv raw;
};

// Makes the mesh when --only wants it; says why when it cannot be made.
inline bool make_wanted_mesh(const Context& ctx, const Named_mesh& nm, Mesh& m)
{
  if(!ctx.wanted(nm.name)) return false;
  std::string why;
  if(!nm.make(m, why)) { std::cout << nm.name << ": skipped (" << why << ")" << std::endl; return false; }
  return true;
}

// The mesh columns of a raw.csv line.
inline Case_id mesh_id(const std::string& series, const std::string& name, const Mesh& mesh,
                       const std::string& function = std::string())
{
  Case_id id;
  id.series = series; id.mesh = name; id.n = num_vertices(mesh); id.faces = num_faces(mesh); id.function = function;
  return id;
}

} // namespace bench

#endif
