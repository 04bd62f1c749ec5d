// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The definitions of metrics.h, compiled once for the programs that link nonlocal_support.

#include <CGAL/Nonlocal_smoothing/support/metrics.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

std::vector<double> internal::k_nearest_distances(const std::vector<Point_3>& reference,
                                                  const std::vector<Point_3>& queries,
                                                  std::size_t k, std::size_t& k_used)
{
  if(reference.empty() || k == 0)
    throw std::invalid_argument("metrics: empty point set");
  using Traits = CGAL::Search_traits_3<Kernel>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = Search::Tree;

  k_used = (std::min)(k, reference.size());
  Tree tree(reference.begin(), reference.end());
  tree.build(); // before the (possibly parallel) const queries
  std::vector<double> distances(queries.size() * k_used);
  std::vector<std::size_t> indices(queries.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  const std::size_t ku = k_used;
  CGAL::for_each<CGAL::Parallel_if_available_tag>(indices, [&](std::size_t i) {
    Search search(tree, queries[i], static_cast<unsigned int>(ku));
    std::size_t j = 0;
    for(auto it = search.begin(); it != search.end() && j < ku; ++it, ++j)
      distances[i * ku + j] = std::sqrt(it->second);
    return true;
  });
  return distances;
}

void internal::check_not_empty(const std::vector<Point_3>& a, const std::vector<Point_3>& b, const char* what)
{
  if(a.empty() || b.empty())
    throw std::invalid_argument(std::string(what) + ": empty point set");
}

double chamfer_distance(const std::vector<Point_3>& gt, const std::vector<Point_3>& result)
{
  internal::check_not_empty(gt, result, "chamfer_distance");
  std::size_t k;
  const std::vector<double> to_result = internal::k_nearest_distances(result, gt, 1, k);
  const std::vector<double> to_gt = internal::k_nearest_distances(gt, result, 1, k);
  double a = 0, b = 0;
  for(double d : to_result)
    a += d * d;
  for(double d : to_gt)
    b += d * d;
  return a / double(gt.size()) + b / double(result.size());
}

double mse10(const std::vector<Point_3>& gt, const std::vector<Point_3>& result)
{
  internal::check_not_empty(gt, result, "mse10");
  std::size_t k;
  const std::vector<double> d = internal::k_nearest_distances(gt, result, 10, k);
  return std::accumulate(d.begin(), d.end(), 0.) / double(d.size());
}

double mse10_paper(const std::vector<Point_3>& gt, const std::vector<Point_3>& result)
{
  internal::check_not_empty(gt, result, "mse10_paper");
  std::size_t k;
  const std::vector<double> d = internal::k_nearest_distances(result, gt, 10, k);
  double s = 0;
  for(double x : d)
    s += x * x;
  return s / double(d.size());
}

double percentile(std::vector<double> values, double q)
{
  if(values.empty())
    throw std::invalid_argument("percentile: no values");
  if(!(q > 0 && q <= 1))
    throw std::invalid_argument("percentile: q must be in (0,1]");
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * double(values.size())));
  rank = (std::max)(rank, std::size_t(1));
  std::nth_element(values.begin(), values.begin() + (rank - 1), values.end());
  return values[rank - 1];
}

std::vector<double> point_to_surface_distances(const Surface_mesh& mesh,
                                               const std::vector<Point_3>& points)
{
  if(faces(mesh).empty())
    throw std::invalid_argument("point_to_surface_distances: the mesh has no face");
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Surface_mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> >;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  tree.accelerate_distance_queries();
  std::vector<double> distances(points.size());
  if(points.empty())
    return distances;
  // The first query builds the internal search structure, before any parallel query.
  distances[0] = std::sqrt(tree.squared_distance(points[0]));
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  CGAL::for_each<CGAL::Parallel_if_available_tag>(indices, [&](std::size_t i) {
    distances[i] = std::sqrt(tree.squared_distance(points[i]));
    return true;
  });
  return distances;
}

Surface_distance point_to_surface_distance(const Surface_mesh& mesh, const std::vector<Point_3>& points)
{
  if(points.empty())
    throw std::invalid_argument("point_to_surface_distance: no points");
  const std::vector<double> d = point_to_surface_distances(mesh, points);
  Surface_distance s;
  s.mean = std::accumulate(d.begin(), d.end(), 0.) / double(d.size());
  s.max = *std::max_element(d.begin(), d.end());
  s.p95 = percentile(d, 0.95);
  return s;
}

Scores evaluate(const std::vector<Point_3>& gt, const Surface_mesh& mesh, const std::vector<Point_3>& result)
{
  Scores s;
  s.chamfer = chamfer_distance(gt, result);
  s.mse10 = mse10(gt, result);
  s.mse10_paper = mse10_paper(gt, result);
  s.to_surface = point_to_surface_distance(mesh, result);
  return s;
}

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL
