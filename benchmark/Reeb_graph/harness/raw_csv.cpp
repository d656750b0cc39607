// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "raw_csv.h"

#include "format.h"

namespace bench {

Raw_csv::Raw_csv(const std::string& path) : out_(path)
{
  out_ << "series,mesh,n,faces,function,s,s_multiplicity,noise_amplitude,method,repeat,status,seconds,"
          "setup,order,classify,trace,cut,patches,assemble,peak_kb,child_maxrss_kb,nodes,arcs,contours,L,cut_vertices,extra,message\n";
}

void Raw_csv::row(const Case_id& c, const std::string& method, int repeat, const Child_result& r, const std::string& extra)
{
  auto g = [&](const char* k) { return r.str(k); };
  out_ << c.series << ',' << c.mesh << ',' << c.n << ',' << c.faces << ',' << c.function << ',' << c.s << ','
       << c.s_mult << ',' << c.noise_amplitude << ',' << method << ',' << repeat << ',' << r.status << ','
       << g("seconds") << ',' << g("setup") << ',' << g("order") << ',' << g("classify") << ',' << g("trace") << ','
       << g("cut") << ',' << g("patches") << ',' << g("assemble") << ',' << g("peak_kb") << ',' << r.maxrss_kb << ','
       << g("nodes") << ','
       << g("arcs") << ',' << g("contours") << ',' << g("L") << ',' << g("cut_vertices") << ',' << one_line(extra)
       << ',' << one_line(r.message) << '\n';
  out_.flush();
}

Child_result with_values(const Child_result& r, const std::map<std::string, std::string>& values)
{
  Child_result part;
  part.status = r.status; part.message = r.message; part.maxrss_kb = r.maxrss_kb; part.kv = values;
  return part;
}

} // namespace bench
