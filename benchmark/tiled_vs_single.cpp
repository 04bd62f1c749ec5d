// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// nonlocal_tiled_vs_single [N [TILE_POINTS]]: a run in tiles against the single run with the same K
// on N noisy fandisk points (1% noise): the distance between the two results in noise sigmas
// (median, 99th percentile, 99.9th, largest), and both results' Chamfer and mean point-to-surface
// distances to the mesh. Defaults: 100000 points, tiles of 25000.

#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>
#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/metrics.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace S = CGAL::Nonlocal_smoothing::support;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

int main(int argc, char** argv)
{
  const std::size_t n = argc > 1 ? std::stoul(argv[1]) : 100000;
  const std::size_t tile_points = argc > 2 ? std::stoul(argv[2]) : 25000;
  const S::Surface_mesh mesh = S::read_mesh(std::string(NONLOCAL_MESH_DIR) + "/fandisk_large.off");
  const std::vector<S::Point_3> clean = S::sample_mesh(mesh, n, 1);
  const double sigma = 0.01 * S::bounding_box_diagonal(clean);
  std::vector<S::Point_3> noisy = clean;
  S::add_gaussian_noise(noisy, sigma, 2);

  std::vector<S::Point_3> tiled = noisy, single = noisy;
  const auto st = CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Parallel_tag>(tiled, tile_points);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(single, NLP::number_of_neighbors(st.number_of_neighbors));
  std::vector<double> d;
  for(std::size_t i = 0; i < n; ++i)
    d.push_back(std::sqrt(CGAL::squared_distance(tiled[i], single[i])) / sigma);
  std::sort(d.begin(), d.end());
  std::cout << n << " points, " << st.number_of_tiles << " tiles, " << st.points_in_halos << " halo points, K = "
            << st.number_of_neighbors << "\n"
            << "distance tiled - single / sigma: median " << d[n / 2] << ", p99 " << d[n * 99 / 100] << ", p99.9 "
            << d[n * 999 / 1000] << ", max " << d.back() << "\n"
            << "Chamfer distance: noisy " << S::chamfer_distance(clean, noisy) << ", tiled "
            << S::chamfer_distance(clean, tiled) << ", single " << S::chamfer_distance(clean, single) << "\n"
            << "mean point-to-surface distance: tiled " << S::point_to_surface_distance(mesh, tiled).mean
            << ", single " << S::point_to_surface_distance(mesh, single).mean << std::endl;
  return 0;
}
