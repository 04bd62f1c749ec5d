// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for tests, benchmarks and tools (not part of the installed package):
// quality metrics between a ground truth and a filtered point cloud. Distances are in the units
// of the input; the benchmark computes them in the normalised frame (unit bbox diagonal).

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_METRICS_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_METRICS_H

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

namespace internal {

// Distances (unsquared, ascending) from each query to its min(k, |reference|) nearest reference
// points, row-major: row i holds the distances of queries[i].
std::vector<double> k_nearest_distances(const std::vector<Point_3>& reference,
                                        const std::vector<Point_3>& queries,
                                        std::size_t k, std::size_t& k_used);

void check_not_empty(const std::vector<Point_3>& a, const std::vector<Point_3>& b, const char* what);

} // namespace internal

/// Chamfer distance, the paper's equation: mean over `gt` of the squared distance to the nearest
/// point of `result`, plus mean over `result` of the squared distance to the nearest point of `gt`.
double chamfer_distance(const std::vector<Point_3>& gt, const std::vector<Point_3>& result);

/// MSE10 as Pointfilter's public evaluation script computes it: for each point of `result`, the
/// mean (unsquared) distance to its 10 nearest points of `gt`, averaged over `result`.
/// (Uses all of `gt` if it has fewer than 10 points.)
double mse10(const std::vector<Point_3>& gt, const std::vector<Point_3>& result);

/// MSE10 as printed in the paper: for each point of `gt`, the mean squared distance to its 10
/// nearest points of `result`, averaged over `gt`.
double mse10_paper(const std::vector<Point_3>& gt, const std::vector<Point_3>& result);

/// The nearest-rank `q`-quantile (`q` in (0,1]): the smallest value v such that at least
/// a fraction `q` of `values` are <= v.
double percentile(std::vector<double> values, double q);

/// Distance of each point to the surface of the triangle mesh `mesh` (AABB tree).
std::vector<double> point_to_surface_distances(const Surface_mesh& mesh,
                                               const std::vector<Point_3>& points);

/// Summary of point-to-surface distances.
struct Surface_distance
{
  double mean = 0;
  double p95 = 0; ///< nearest-rank 95th percentile
  double max = 0;
};

Surface_distance point_to_surface_distance(const Surface_mesh& mesh, const std::vector<Point_3>& points);

/// Every metric of the benchmark at once.
struct Scores
{
  double chamfer = 0;      ///< chamfer_distance()
  double mse10 = 0;        ///< mse10() (Pointfilter's script)
  double mse10_paper = 0;  ///< mse10_paper() (the paper's printed formula)
  Surface_distance to_surface;
};

Scores evaluate(const std::vector<Point_3>& gt, const Surface_mesh& mesh, const std::vector<Point_3>& result);

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_METRICS_H
