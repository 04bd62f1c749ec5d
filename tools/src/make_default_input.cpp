// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// make_default_input MESH PREFIX [POINTS NOISE SEED]: the main job's input. Samples MESH uniformly by
// area, moves the sample and the mesh to the frame where the sample has its centroid at the origin
// and a unit bounding-box diagonal, and adds Gaussian noise of standard deviation NOISE (a fraction
// of that diagonal). Writes PREFIX_clean.xyz, PREFIX_noisy.xyz and PREFIX_mesh.off (normalised).
// The same arguments give the same files on every machine.

#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>
#include <iostream>

namespace S = CGAL::Nonlocal_smoothing::support;
namespace IO = CGAL::Nonlocal_smoothing::support::io;

namespace {

void write_xyz(const std::string& path, const std::vector<S::Point_3>& points)
{
  IO::Point_set ps;
  for(const S::Point_3& p : points)
    ps.insert(p);
  IO::write_point_set_file_atomically(path, ps, IO::File_format::XYZ, false, "");
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 3 && argc != 6)
  {
    std::cerr << "usage: make_default_input MESH PREFIX [POINTS NOISE SEED]" << std::endl;
    return 2;
  }
  try
  {
    const std::string mesh_path = argv[1], prefix = argv[2];
    std::size_t n = 20000;
    double noise = 0.01;
    unsigned int seed = 1;
    try
    {
      // The same strict number parsing as the tools' options: "-5" or "1e3x" is an error, not a value.
      if(argc == 6)
      {
        n = std::size_t(S::parse_unsigned("POINTS", argv[3], 100, 1u << 30));
        noise = S::parse_number("NOISE", argv[4], 0, true);
        seed = unsigned(S::parse_unsigned("SEED", argv[5], 0, 0xffffffffu));
      }
    }
    catch(const S::Option_error& e)
    {
      std::cerr << "make_default_input: error: " << e.what() << std::endl;
      return 2;
    }

    S::Surface_mesh mesh = S::read_mesh(mesh_path);
    std::vector<S::Point_3> clean = S::sample_mesh(mesh, n, seed);
    S::normalize(clean, mesh);
    std::vector<S::Point_3> noisy = clean;
    S::add_gaussian_noise(noisy, noise, seed);

    write_xyz(prefix + "_clean.xyz", clean);
    write_xyz(prefix + "_noisy.xyz", noisy);
    if(!CGAL::IO::write_polygon_mesh(prefix + "_mesh.off", mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write " + prefix + "_mesh.off");
    std::cout << "make_default_input: " << n << " points on " << mesh_path << ", noise " << noise
              << " of the bounding-box diagonal, seed " << seed << " -> " << prefix << "_{clean,noisy}.xyz, "
              << prefix << "_mesh.off" << std::endl;
  }
  catch(const std::exception& e)
  {
    std::cerr << "make_default_input: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
