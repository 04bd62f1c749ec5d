// Reads an xyz file, runs CGAL::jet_smooth_point_set (or bilateral) with K neighbours, writes xyz.
// Usage: jet_driver IN.xyz OUT.xyz K [iterations]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/Real_timer.h>
#include <fstream>
#include <iostream>
#include <vector>
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
int main(int argc, char** argv)
{
  if (argc < 4) { std::cerr << "usage: jet_driver IN OUT K [iters]\n"; return 1; }
  std::ifstream in(argv[1]);
  std::vector<K::Point_3> pts;
  double x, y, z;
  while (in >> x >> y >> z) pts.emplace_back(x, y, z);
  int k = std::atoi(argv[3]);
  int it = argc > 4 ? std::atoi(argv[4]) : 1;
  CGAL::Real_timer t; t.start();
  for (int i = 0; i < it; ++i)
    CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(pts, k);
  t.stop();
  std::cerr << "jet time " << t.time() << " s\n";
  std::ofstream out(argv[2]);
  out.precision(10);
  for (const auto& p : pts) out << p.x() << " " << p.y() << " " << p.z() << "\n";
}
