// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "options.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace bench {

namespace {

std::set<std::string> parse_sections(const std::string& list)
{
  std::set<std::string> sections;
  std::istringstream in(list);
  std::string s;
  while(std::getline(in, s, ','))
    if(s == "graph" || s == "paths" || s == "functions" || s == "frames") sections.insert(s);
    else { std::cerr << "unknown section " << s << " (graph, paths, functions, frames)\n"; std::exit(2); }
  return sections;
}

std::string parse_contouring(const std::string& name)
{
  if(name == "automatic" || name == "all_saddles" || name == "loop_saddles") return name;
  std::cerr << "unknown contouring " << name << " (automatic, all_saddles, loop_saddles)\n";
  std::exit(2);
}

} // namespace

Options parse_options(int argc, char** argv)
{
  Options opt;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(2); }
      return argv[++i];
    };
    if(a == "--quick") opt.quick = true;
    else if(a == "--out") opt.out_dir = value();
    else if(a == "--data") opt.data_dir = value();
    else if(a == "--no-vtk") opt.vtk = false;
    else if(a == "--only") opt.only = value();
    else if(a == "--max-n") opt.max_n = std::size_t(std::atof(value().c_str()));
    else if(a == "--vtk-budget") opt.vtk_budget = std::atof(value().c_str());
    else if(a == "--incremental-budget") opt.incremental_budget = std::atof(value().c_str());
    else if(a == "--mem-limit-gb") opt.mem_limit_gb = std::atof(value().c_str());
    else if(a == "--cpu") {
      const std::string v = value();
      opt.cpu = v == "any" ? any_cpu : std::atoi(v.c_str());
    }
    else if(a == "--max-L") opt.max_L = std::size_t(std::atof(value().c_str()));
    else if(a == "--profile") opt.profile = value();
    else if(a == "--function") opt.profile_function = value();
    else if(a == "--repeat") opt.profile_repeat = std::atoi(value().c_str());
    else if(a == "--profile-cc") opt.profile_cc = true;
    else if(a == "--parallel") opt.profile_parallel = true;
    else if(a == "--child") opt.profile_child = true;
    else if(a == "--contouring") opt.profile_contouring = parse_contouring(value());
    else if(a == "--sections") opt.sections = parse_sections(value());
    else if(a == "--function-budget") opt.function_budget = std::atof(value().c_str());
    else if(a == "--frames") opt.frames = std::max(1, std::atoi(value().c_str()));
    else {
      std::cerr << "usage: " << argv[0]
                << " [--quick] [--out DIR] [--data DIR] [--no-vtk] [--only SUBSTRING] [--max-n N] [--vtk-budget S]"
                   " [--incremental-budget S] [--mem-limit-gb G] [--max-L L] [--cpu K|any]\n"
                   "         [--sections graph,paths,functions,frames] [--function-budget S] [--frames K]\n       "
                << argv[0] << " --profile torus:N|loop:NAME:LEVELS|FILE [--function smooth|noisy|pruned] [--repeat K] [--profile-cc] [--parallel] [--child]\n"
                   "         [--contouring automatic|all_saddles|loop_saddles]\n";
      std::exit(2);
    }
  }
  return opt;
}

void apply_quick_budgets(Options& opt)
{
  opt.vtk_budget = 8;
  opt.vtk_budget_real = 8;
  opt.vtk_max_n = 12000;
  opt.vtk_repeat_limit = 1;
  opt.incremental_budget = 3;
  opt.max_L = 1000000;
  opt.function_budget = 60;
  opt.frames = 8;
}

} // namespace bench
