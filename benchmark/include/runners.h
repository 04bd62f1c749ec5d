// Runs one benchmark method on a point cloud, in place.
#ifndef NONLOCAL_BENCHMARK_RUNNERS_H
#define NONLOCAL_BENCHMARK_RUNNERS_H

#include "method_spec.h"

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>

#include <string>
#include <vector>

namespace nonlocal_benchmark {

using Point_3 = CGAL::Nonlocal_smoothing::support::Point_3;

struct Run_output
{
  double seconds = 0;          ///< wall time of the method alone (parameter derivation excluded)
  unsigned int iterations = 1; ///< to report time per iteration
  std::string params;          ///< the parameters actually used, resolved (K, radii, ...)
  std::string notes;           ///< e.g. mean similar-patch count, unoriented normals
  bool skipped = false;        ///< max_n exceeded: not run
};

// The paper's K for a cloud of n points (Experimental Setup): 50 / 80 / 100 / 120.
inline unsigned int paper_number_of_neighbors(std::size_t n)
{
  return n < 20000 ? 50 : n < 40000 ? 80 : n < 80000 ? 100 : 120;
}

inline unsigned int resolve_K(const Method& m, const std::string& key, std::size_t n, unsigned int fallback)
{
  if(!m.has(key) || m.text(key, "") == "auto")
    return fallback;
  const double k = m.number(key, 0);
  if(!(k >= 1))
    throw std::invalid_argument("method '" + m.name + "': " + key + " must be >= 1 or auto");
  (void)n;
  return static_cast<unsigned int>(k);
}

Run_output run_nonlocal(const Method& m, std::vector<Point_3>& points);
// Throws std::invalid_argument naming the method and the key on a bad nonlocal method, so that a
// methods file is checked before hours of runs rather than at its bad row.
void check_nonlocal_method(const Method& m);
Run_output run_peer(const Method& m, std::vector<Point_3>& points);
bool have_pcl();

inline Run_output run_method(const Method& m, std::vector<Point_3>& points)
{
  if(m.has("max_n") && double(points.size()) > m.number("max_n", 0))
  {
    Run_output out;
    out.skipped = true;
    out.notes = "skipped: more than max_n points";
    return out;
  }
  if(m.family == "nonlocal")
    return run_nonlocal(m, points);
  return run_peer(m, points);
}

} // namespace nonlocal_benchmark

#endif
