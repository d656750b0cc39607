// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "svg.h"

#include "format.h"

#include <cmath>

namespace bench {

Svg_panel::Svg_panel(double x0, double y0, double w, double h, double xmin, double xmax, double ymin, double ymax)
  : x0_(x0), y0_(y0), w_(w), h_(h),
    lx0_(std::floor(std::log10(xmin))), lx1_(std::ceil(std::log10(xmax))),
    ly0_(std::floor(std::log10(ymin))), ly1_(std::ceil(std::log10(ymax)))
{
  if(lx1_ <= lx0_) lx1_ = lx0_ + 1;
  if(ly1_ <= ly0_) ly1_ = ly0_ + 1;
}

double Svg_panel::X(double v) const { return x0_ + (std::log10(v) - lx0_) / (lx1_ - lx0_) * w_; }
double Svg_panel::Y(double v) const { return y0_ + h_ - (std::log10(v) - ly0_) / (ly1_ - ly0_) * h_; }

void Svg_panel::axes(std::ostream& os, const std::string& title, const std::string& ylabel,
                     const std::function<std::string(double)>& ytick) const
{
  os << "<rect x='" << x0_ << "' y='" << y0_ << "' width='" << w_ << "' height='" << h_
     << "' fill='white' stroke='#444'/>\n";
  for(int k = int(lx0_); k <= int(lx1_); ++k) {
    const double x = X(std::pow(10.0, k));
    os << "<line x1='" << x << "' y1='" << y0_ << "' x2='" << x << "' y2='" << y0_ + h_ << "' stroke='#ddd'/>\n";
    os << "<text x='" << x << "' y='" << y0_ + h_ + 16 << "' text-anchor='middle' font-size='12'>"
       << fmt_n(std::size_t(std::pow(10.0, k) + 0.5)) << "</text>\n";
    for(int j = 2; j < 10 && k < int(lx1_); ++j) {
      const double xm = X(j * std::pow(10.0, k));
      os << "<line x1='" << xm << "' y1='" << y0_ + h_ << "' x2='" << xm << "' y2='" << y0_ + h_ - 4 << "' stroke='#888'/>\n";
    }
  }
  for(int k = int(ly0_); k <= int(ly1_); ++k) {
    const double y = Y(std::pow(10.0, k));
    os << "<line x1='" << x0_ << "' y1='" << y << "' x2='" << x0_ + w_ << "' y2='" << y << "' stroke='#ddd'/>\n";
    os << "<text x='" << x0_ - 6 << "' y='" << y + 4 << "' text-anchor='end' font-size='12'>"
       << ytick(std::pow(10.0, k)) << "</text>\n";
  }
  os << "<text x='" << x0_ + w_ / 2 << "' y='" << y0_ - 10 << "' text-anchor='middle' font-size='14' font-weight='bold'>"
     << title << "</text>\n";
  os << "<text x='" << x0_ + w_ / 2 << "' y='" << y0_ + h_ + 34 << "' text-anchor='middle' font-size='12'>"
     << "n (input vertices)</text>\n";
  os << "<text transform='translate(" << x0_ - 62 << "," << y0_ + h_ / 2 << ") rotate(-90)' text-anchor='middle' "
     << "font-size='12'>" << ylabel << "</text>\n";
}

void Svg_panel::series(std::ostream& os, const Series_plot& s) const
{
  if(!s.markers_only && s.points.size() >= 2) {
    os << "<polyline fill='none' stroke='" << s.color << "' stroke-width='2'"
       << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='";
    for(auto& p : s.points) os << X(p.first) << ',' << Y(p.second) << ' ';
    os << "'/>\n";
  }
  for(auto& p : s.points)
    os << "<circle cx='" << X(p.first) << "' cy='" << Y(p.second) << "' r='" << (s.markers_only ? 2.5 : 3.5)
       << "' fill='" << s.color << "'/>\n";
  for(auto& p : s.stopped) {
    const double x = X(p.first), y = Y(p.second);
    os << "<path d='M" << x - 5 << ',' << y + 4 << " L" << x + 5 << ',' << y + 4 << " L" << x << ',' << y - 6
       << " Z' fill='none' stroke='" << s.color << "' stroke-width='1.5'/>\n";
  }
}

} // namespace bench
