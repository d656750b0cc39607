// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Log-log plots in SVG, drawn here (no plotting library).

#ifndef REEB_GRAPH_BENCHMARK_SVG_H
#define REEB_GRAPH_BENCHMARK_SVG_H

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace bench {

struct Series_plot
{
  std::string label, color;
  bool dashed = false, markers_only = false;
  std::vector<std::pair<double, double> > points;   // (n, value)
  std::vector<std::pair<double, double> > stopped;  // (n, lower bound)
};

// One log-log panel at (x0, y0) of size w x h, its decades covering [xmin, xmax] x [ymin, ymax].
class Svg_panel
{
public:
  Svg_panel(double x0, double y0, double w, double h, double xmin, double xmax, double ymin, double ymax);
  double X(double v) const;
  double Y(double v) const;
  // Frame, decade grid, tick labels (n on x, ytick(v) on y), title and axis labels.
  void axes(std::ostream& os, const std::string& title, const std::string& ylabel,
            const std::function<std::string(double)>& ytick) const;
  // Polyline and markers, and a triangle at each lower bound.
  void series(std::ostream& os, const Series_plot& s) const;

private:
  double x0_, y0_, w_, h_, lx0_, lx1_, ly0_, ly1_;
};

} // namespace bench

#endif
