// The peers: CGAL's smoothers and PCL's moving least squares, as the benchmark calls them.
#include "runners.h"
#include "resources.h"

#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>

#include <array>
#include <sstream>
#include <utility>

namespace nonlocal_benchmark {

#ifdef NONLOCAL_HAVE_PCL
std::vector<std::array<double, 3> > pcl_mls_smooth(const std::vector<std::array<double, 3> >& in, double radius,
                                                   int order, bool orthogonal, int threads);
bool have_pcl() { return true; }
#else
bool have_pcl() { return false; }
#endif

namespace {

using Kernel = CGAL::Nonlocal_smoothing::support::Kernel;
using Vector_3 = Kernel::Vector_3;
using Point_with_normal = std::pair<Point_3, Vector_3>;

// An absolute radius, or a multiple of CGAL's average spacing (6 neighbours) of the input.
double resolve_radius(const Method& m, const std::vector<Point_3>& points, double fallback, std::string& how)
{
  if(m.has("radius"))
  {
    how = "radius=" + m.text("radius", "");
    return m.number("radius", 0);
  }
  if(m.has("radius_x_spacing"))
  {
    const double spacing = CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(points, 6);
    const double r = m.number("radius_x_spacing", 0) * spacing;
    std::ostringstream s;
    s << "radius=" << m.text("radius_x_spacing", "") << "x spacing (" << spacing << ")=" << r;
    how = s.str();
    return r;
  }
  how = "radius=default";
  return fallback;
}

Run_output run_jet(const Method& m, std::vector<Point_3>& points)
{
  const unsigned int K = resolve_K(m, "K", points.size(), paper_number_of_neighbors(points.size()));
  const unsigned int df = unsigned(m.number("degree_fitting", 2)), dm = unsigned(m.number("degree_monge", 2));
  const unsigned int iters = unsigned(m.number("iters", 1));
  Run_output out;
  Timer timer;
  for(unsigned int i = 0; i < iters; ++i)
    CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(points, K,
                                                    CGAL::parameters::degree_fitting(df).degree_monge(dm));
  out.seconds = timer.seconds();
  out.iterations = iters;
  std::ostringstream p;
  p << "K=" << K << " degree_fitting=" << df << " degree_monge=" << dm << " iters=" << iters;
  out.params = p.str();
  return out;
}

Run_output run_bilateral(const Method& m, std::vector<Point_3>& points)
{
  const unsigned int K = resolve_K(m, "K", points.size(), paper_number_of_neighbors(points.size()));
  const unsigned int normal_K = resolve_K(m, "normal_K", points.size(), K);
  const std::string normals = m.text("normals", "jet");
  if(normals != "jet" && normals != "pca")
    throw std::invalid_argument("method '" + m.name + "': normals must be jet or pca");
  const double sharpness = m.number("sharpness", 30);
  const unsigned int iters = unsigned(m.number("iters", 3));

  std::vector<Point_with_normal> pwn(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    pwn[i].first = points[i];
  const auto np = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                    .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
  Run_output out;
  Timer timer;
  if(normals == "jet")
    CGAL::jet_estimate_normals<CGAL::Parallel_tag>(pwn, normal_K, np);
  else
    CGAL::pca_estimate_normals<CGAL::Parallel_tag>(pwn, normal_K, np);
  // mst_orient_normals reorders: the oriented points first. Unoriented ones are kept, with the
  // sign they have: dropping them would change the point count and the metrics.
  const auto first_unoriented = CGAL::mst_orient_normals(pwn, normal_K, np);
  const std::size_t unoriented = std::size_t(pwn.end() - first_unoriented);
  for(unsigned int i = 0; i < iters; ++i)
    CGAL::bilateral_smooth_point_set<CGAL::Parallel_tag>(pwn, K, np.sharpness_angle(sharpness));
  out.seconds = timer.seconds();
  out.iterations = iters;
  for(std::size_t i = 0; i < points.size(); ++i)
    points[i] = pwn[i].first;
  std::ostringstream p;
  p << "K=" << K << " normals=" << normals << "+mst normal_K=" << normal_K << " sharpness=" << sharpness
    << " iters=" << iters;
  out.params = p.str();
  out.notes = "unoriented normals: " + std::to_string(unoriented);
  return out;
}

Run_output run_wlop(const Method& m, std::vector<Point_3>& points)
{
  const double select = m.number("select", 100);
  const unsigned int iters = unsigned(m.number("iters", 35));
  const bool uniform = m.number("uniform", 0) != 0;
  std::string how;
  const double radius = resolve_radius(m, points, -1, how);
  std::vector<Point_3> output;
  Run_output out;
  Timer timer;
  CGAL::wlop_simplify_and_regularize_point_set<CGAL::Parallel_tag>(
    points, std::back_inserter(output),
    CGAL::parameters::select_percentage(select).neighbor_radius(radius).number_of_iterations(iters)
      .require_uniform_sampling(uniform));
  out.seconds = timer.seconds();
  out.iterations = iters;
  points.swap(output);
  std::ostringstream p;
  p << "select=" << select << "% " << how << " iters=" << iters << " uniform=" << uniform;
  out.params = p.str();
  out.notes = std::to_string(points.size()) + " output points";
  return out;
}

Run_output run_pcl_mls(const Method& m, std::vector<Point_3>& points)
{
  std::string how;
  const double radius = resolve_radius(m, points, 0, how);
  const int order = int(m.number("order", 2));
  const std::string projection = m.text("projection", "simple");
  if(!(radius > 0))
    throw std::invalid_argument("method '" + m.name + "': pcl_mls needs radius or radius_x_spacing");
  if(projection != "simple" && projection != "orthogonal")
    throw std::invalid_argument("method '" + m.name + "': projection must be simple or orthogonal");
  Run_output out;
#ifdef NONLOCAL_HAVE_PCL
  std::vector<std::array<double, 3> > in(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    in[i] = {points[i].x(), points[i].y(), points[i].z()};
  Timer timer;
  const std::vector<std::array<double, 3> > res = pcl_mls_smooth(in, radius, order, projection == "orthogonal", 2);
  out.seconds = timer.seconds();
  points.clear();
  for(const auto& q : res)
    points.emplace_back(q[0], q[1], q[2]);
  out.notes = std::to_string(points.size()) + " output points";
#else
  out.skipped = true;
  out.notes = "skipped: built without PCL";
#endif
  std::ostringstream p;
  p << how << " order=" << order << " projection=" << projection << " threads=2";
  out.params = p.str();
  return out;
}

} // namespace

Run_output run_peer(const Method& m, std::vector<Point_3>& points)
{
  if(m.family == "noisy")
  {
    Run_output out;
    out.params = "-";
    return out;
  }
  if(m.family == "jet")
    return run_jet(m, points);
  if(m.family == "bilateral")
    return run_bilateral(m, points);
  if(m.family == "wlop")
    return run_wlop(m, points);
  if(m.family == "pcl_mls")
    return run_pcl_mls(m, points);
  throw std::invalid_argument("unknown family " + m.family);
}

} // namespace nonlocal_benchmark
