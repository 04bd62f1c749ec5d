// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// cpp_call_time IN OUT K ITERATIONS [callback]: the C++ side of binding_overhead.py. Reads N x 3
// doubles (raw, row-major), times the plain call of CGAL::nonlocal_position_smooth_point_set() on a
// std::vector<Point_3> (Parallel_tag, no callback; with "callback", one that only returns true, as
// the module's does), writes the result the same way and prints the wall-clock and CPU seconds
// (all threads of the process) of the call alone.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;

int main(int argc, char** argv)
{
  const bool with_callback = argc == 6 && std::string(argv[5]) == "callback";
  if(argc != 5 && !with_callback)
  {
    std::cerr << "usage: cpp_call_time IN OUT K ITERATIONS [callback]" << std::endl;
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::vector<double> xyz;
  double v;
  while(in.read(reinterpret_cast<char*>(&v), sizeof v))
    xyz.push_back(v);
  std::vector<Point> points;
  for(std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);

  namespace NLP = CGAL::Nonlocal_smoothing::parameters;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(
    points, NLP::combine(CGAL::parameters::number_of_iterations(unsigned(std::atoi(argv[4])))
                           .callback(with_callback ? std::function<bool(double)>([](double) { return true; })
                                                   : std::function<bool(double)>()),
                         NLP::number_of_neighbors(unsigned(std::atoi(argv[3])))));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  std::ofstream out(argv[2], std::ios::binary);
  for(const Point& p : points)
    for(int a = 0; a < 3; ++a)
    {
      const double c = p[a];
      out.write(reinterpret_cast<const char*>(&c), sizeof c);
    }
  std::cout << seconds << " " << cpu_seconds << std::endl;
  return out ? 0 : 1;
}
