// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "format.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace bench {

std::string fmt(double x, int digits)
{
  if(std::isnan(x)) return "–";
  std::ostringstream os;
  if(x != 0 && std::abs(x) < std::pow(10.0, -digits)) os << std::setprecision(digits) << x;
  else if(std::abs(x) >= std::pow(10.0, digits)) os << std::fixed << std::setprecision(0) << x;
  else os << std::setprecision(digits) << x;
  return os.str();
}

std::string fmt_ms(double seconds) { return std::isnan(seconds) ? "–" : fmt(seconds * 1000); }

std::string fmt_n(std::size_t n)
{
  std::ostringstream os;
  if(n >= 1000000) os << std::setprecision(3) << double(n) / 1e6 << "M";
  else if(n >= 1000) os << std::setprecision(3) << double(n) / 1e3 << "k";
  else os << n;
  return os.str();
}

std::string ratio(double a, double b) { return (std::isnan(a) || std::isnan(b) || b <= 0) ? "–" : fmt(a / b, 3); }

std::string verdict(bool wall, bool cpu)
{
  return wall && cpu ? std::string("met") : !wall && !cpu ? std::string("NOT met") : std::string(cpu ? "met on CPU time only" : "met on wall time only");
}

std::string one_line(std::string s)
{
  for(char& c : s) if(c == '\n' || c == '\r' || c == ',' || c == '|') c = ' ';
  return s;
}

} // namespace bench
