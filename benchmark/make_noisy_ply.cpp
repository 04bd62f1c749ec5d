// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// make_noisy_ply MESH N NOISE SEED OUTPUT.ply: N points sampled uniformly by area on MESH, with
// Gaussian noise of standard deviation NOISE (a fraction of the sample's bounding-box diagonal),
// written as binary PLY (double x, y, z): the input of benchmark/run_tiled.sh. The same arguments
// give the same file on every machine.

#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Nonlocal_smoothing/support/io/atomic_file.h>
#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>

#include <ostream>
#include <iostream>
#include <string>

namespace S = CGAL::Nonlocal_smoothing::support;

int main(int argc, char** argv)
{
  if(argc != 6)
  {
    std::cerr << "usage: make_noisy_ply MESH N NOISE SEED OUTPUT.ply" << std::endl;
    return 2;
  }
  try
  {
    const S::Surface_mesh mesh = S::read_mesh(argv[1]);
    const unsigned int seed = unsigned(std::stoul(argv[4]));
    std::vector<S::Point_3> points = S::sample_mesh(mesh, std::stoul(argv[2]), seed);
    S::add_gaussian_noise(points, std::stod(argv[3]) * S::bounding_box_diagonal(points), seed + 1);
    // Written in full or not at all, so that an interrupted run leaves no truncated input.
    CGAL::Nonlocal_smoothing::support::io::write_file_atomically(argv[5], [&](std::ostream& os) {
      CGAL::IO::set_binary_mode(os);
      return CGAL::IO::write_PLY(os, points) && os.flush();
    });
  }
  catch(const std::exception& e)
  {
    std::cerr << "make_noisy_ply: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
