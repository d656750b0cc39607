// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The benchmark's own scalar values: the smooth height, the noisy height calibrated to a
// saddle density, and, independent of the package, the saddle count and the length of the
// critical contours (to report s and to predict the cost of a configuration before running it).

#ifndef REEB_GRAPH_BENCHMARK_SCALAR_VALUES_H
#define REEB_GRAPH_BENCHMARK_SCALAR_VALUES_H

#include "meshes.h"

#include <cstddef>
#include <vector>

namespace bench {

// The direction of the smooth height (normalised in height_values()).
inline const K::Vector_3 height_direction(0.3, 0.5, 0.81);

// The height along height_direction, per vertex index.
std::vector<double> height_values(const Mesh& m);

double mean_edge_length(const Mesh& m);

// Saddles of a vertex function under the order (value, index), with the same link rule as
// the package (closed link: 2(k+1) sign changes; border path link: ceil(runs/2) - 1).
struct Saddle_count { std::size_t saddles = 0, multiplicity = 0, minima = 0, maxima = 0; };
Saddle_count count_saddles(const Mesh& m, const std::vector<double>& f);

// The length L (edges crossed) of the critical contours: from every germ of every saddle (a
// star face whose other two corners lie on both sides of the saddle's level), follow the
// level face to face until it returns to the saddle or reaches the border, as the package's
// trace step does. Stops counting past `cap`. The all-saddle path is O(n + L).
struct Contour_estimate { std::size_t L = 0, contours = 0; bool capped = false; };
Contour_estimate estimate_contours(const Mesh& m, const std::vector<double>& f, std::size_t cap);

// smooth + A * mean_edge_length * noise, with A found by bisection (in log scale) so that the
// number of saddle vertices is close to ratio * n; the noise is uniform in [-1, 1], fixed per
// vertex index.
std::vector<double> noisy_values(const Mesh& m, const std::vector<double>& smooth, double ratio, double& amplitude);

// f as a vertex property map of `mesh` named "v:bench_f" (remove it with remove_property_map).
Scalar_map add_scalar_map(Mesh& mesh, const std::vector<double>& values);

} // namespace bench

#endif
