// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// evaluate_smoothing CLEAN MESH CLOUD...: the quality figures of each CLOUD against the clean sample
// CLEAN and the clean surface MESH (all in the same frame, as make_default_input writes them).

#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/metrics.h>

#include <cstdio>
#include <iostream>

namespace S = CGAL::Nonlocal_smoothing::support;
namespace IO = CGAL::Nonlocal_smoothing::support::io;

namespace {

std::vector<S::Point_3> read_points(const std::string& path)
{
  IO::Point_set ps;
  IO::read_point_set_file(path, ps);
  return std::vector<S::Point_3>(ps.points().begin(), ps.points().end());
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 4)
  {
    std::cerr << "usage: evaluate_smoothing CLEAN MESH CLOUD..." << std::endl;
    return 2;
  }
  try
  {
    const std::vector<S::Point_3> clean = read_points(argv[1]);
    const S::Surface_mesh mesh = S::read_mesh(argv[2]);
    std::printf("%-28s %8s %12s %12s %12s %12s %12s\n", "cloud", "points", "CD x1e-5", "MSE10 x1e-3",
                "MSE10p x1e-3", "P2S mean e-3", "P2S p95 e-3");
    for(int i = 3; i < argc; ++i)
    {
      const std::vector<S::Point_3> cloud = read_points(argv[i]);
      const S::Scores s = S::evaluate(clean, mesh, cloud);
      std::string name = argv[i];
      name = name.substr(name.find_last_of('/') + 1);
      std::printf("%-28s %8zu %12.3f %12.4f %12.4f %12.4f %12.4f\n", name.c_str(), cloud.size(),
                  s.chamfer * 1e5, s.mse10 * 1e3, s.mse10_paper * 1e3, s.to_surface.mean * 1e3,
                  s.to_surface.p95 * 1e3);
    }
    std::printf("(CD: chamfer distance, squared, both ways; MSE10: mean distance to the 10 nearest clean points "
                "(Pointfilter); MSE10p: the paper's squared formula; P2S: distance to the clean surface; "
                "unit bounding-box diagonal)\n");
  }
  catch(const std::exception& e)
  {
    std::cerr << "evaluate_smoothing: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
