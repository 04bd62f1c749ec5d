// The metrics of support/metrics.h against brute-force computations on small random inputs.
#include <CGAL/Nonlocal_smoothing/support/metrics.h>

#include "test_support.h"

#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <random>
#include <vector>

namespace NS = CGAL::Nonlocal_smoothing::support;
using NS::Point_3;

static std::vector<Point_3> random_points(std::size_t n, std::mt19937_64& rng, double s = 1)
{
  std::uniform_real_distribution<double> u(-s, s);
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i)
    p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

// Ascending distances from q to every point of ref.
static std::vector<double> sorted_distances(const Point_3& q, const std::vector<Point_3>& ref)
{
  std::vector<double> d;
  for(const Point_3& r : ref)
    d.push_back(std::sqrt(CGAL::squared_distance(q, r)));
  std::sort(d.begin(), d.end());
  return d;
}

static double brute_chamfer(const std::vector<Point_3>& gt, const std::vector<Point_3>& res)
{
  double a = 0, b = 0;
  for(const Point_3& g : gt)
    a += CGAL::square(sorted_distances(g, res).front());
  for(const Point_3& r : res)
    b += CGAL::square(sorted_distances(r, gt).front());
  return a / gt.size() + b / res.size();
}

static double brute_mse10(const std::vector<Point_3>& gt, const std::vector<Point_3>& res)
{
  double s = 0;
  for(const Point_3& r : res)
  {
    const std::vector<double> d = sorted_distances(r, gt);
    const std::size_t k = std::min<std::size_t>(10, d.size());
    double m = 0;
    for(std::size_t j = 0; j < k; ++j)
      m += d[j];
    s += m / k;
  }
  return s / res.size();
}

static double brute_mse10_paper(const std::vector<Point_3>& gt, const std::vector<Point_3>& res)
{
  double s = 0;
  for(const Point_3& g : gt)
  {
    const std::vector<double> d = sorted_distances(g, res);
    const std::size_t k = std::min<std::size_t>(10, d.size());
    double m = 0;
    for(std::size_t j = 0; j < k; ++j)
      m += d[j] * d[j];
    s += m / k;
  }
  return s / gt.size();
}

int main()
{
  std::mt19937_64 rng(42);

  // Several sizes, including fewer than 10 points on either side, and unequal sizes.
  const std::size_t sizes[][2] = {{200, 150}, {37, 301}, {5, 40}, {40, 3}, {1, 1}};
  for(const auto& sz : sizes)
  {
    const std::vector<Point_3> gt = random_points(sz[0], rng);
    std::vector<Point_3> res = random_points(sz[1], rng);
    NL_CHECK_CLOSE(NS::chamfer_distance(gt, res), brute_chamfer(gt, res), 1e-12);
    NL_CHECK_CLOSE(NS::mse10(gt, res), brute_mse10(gt, res), 1e-12);
    NL_CHECK_CLOSE(NS::mse10_paper(gt, res), brute_mse10_paper(gt, res), 1e-12);
    // The two MSE10 are different quantities: they must not coincide by accident.
    if(sz[0] > 10 && sz[1] > 10)
      NL_CHECK(std::abs(NS::mse10(gt, res) - NS::mse10_paper(gt, res)) > 1e-6);
  }

  // Identical clouds: zero chamfer distance.
  {
    const std::vector<Point_3> p = random_points(100, rng);
    NL_CHECK(NS::chamfer_distance(p, p) == 0);
    // A known offset: every point moved by 0.001 along x (much smaller than the spacing).
    std::vector<Point_3> q;
    for(const Point_3& x : p)
      q.emplace_back(x.x() + 1e-3, x.y(), x.z());
    NL_CHECK_CLOSE(NS::chamfer_distance(p, q), 2e-6, 1e-6);
  }

  // Percentile: nearest rank against a sorted copy.
  {
    std::uniform_real_distribution<double> u(0, 1);
    for(std::size_t n : {1u, 2u, 19u, 20u, 21u, 1000u})
    {
      std::vector<double> v(n);
      for(double& x : v)
        x = u(rng);
      std::vector<double> s = v;
      std::sort(s.begin(), s.end());
      const std::size_t rank = std::max<std::size_t>(1, std::size_t(std::ceil(0.95 * n)));
      NL_CHECK(NS::percentile(v, 0.95) == s[rank - 1]);
      NL_CHECK(NS::percentile(v, 1.0) == s.back());
    }
    std::vector<double> v = {4, 1, 3, 2};
    NL_CHECK(NS::percentile(v, 0.5) == 2);
    NL_CHECK_THROWS_AS(NS::percentile(std::vector<double>(), 0.5), std::invalid_argument);
    NL_CHECK_THROWS_AS(NS::percentile(v, 0.), std::invalid_argument);
  }

  // Point-to-surface against the brute-force minimum over every triangle, on an icosahedron.
  {
    NS::Surface_mesh mesh;
    CGAL::make_icosahedron(mesh, Point_3(0.1, -0.2, 0.3), 0.7);
    std::vector<NS::Kernel::Triangle_3> triangles;
    for(auto f : faces(mesh))
    {
      std::vector<Point_3> v;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
        v.push_back(mesh.point(target(h, mesh)));
      triangles.emplace_back(v[0], v[1], v[2]);
    }
    const std::vector<Point_3> q = random_points(300, rng);
    const std::vector<double> d = NS::point_to_surface_distances(mesh, q);
    std::vector<double> brute;
    for(const Point_3& p : q)
    {
      double best = std::numeric_limits<double>::infinity();
      for(const auto& t : triangles)
        best = std::min(best, CGAL::squared_distance(p, t));
      brute.push_back(std::sqrt(best));
    }
    NL_CHECK(d.size() == q.size());
    for(std::size_t i = 0; i < q.size(); ++i)
      NL_CHECK(std::abs(d[i] - brute[i]) <= 1e-12);
    const NS::Surface_distance s = NS::point_to_surface_distance(mesh, q);
    double mean = 0;
    for(double x : brute)
      mean += x;
    mean /= brute.size();
    NL_CHECK_CLOSE(s.mean, mean, 1e-12);
    NL_CHECK(std::abs(s.p95 - NS::percentile(brute, 0.95)) <= 1e-12);
    NL_CHECK(std::abs(s.max - *std::max_element(brute.begin(), brute.end())) <= 1e-12);
    NL_CHECK(s.mean <= s.p95 && s.p95 <= s.max);

    const NS::Scores all = NS::evaluate(q, mesh, q);
    NL_CHECK(all.chamfer == 0);
    NL_CHECK_CLOSE(all.to_surface.mean, mean, 1e-12);
  }

  // Bad input: clear exceptions.
  {
    const std::vector<Point_3> p = random_points(5, rng), empty;
    NL_CHECK_THROWS_AS(NS::chamfer_distance(p, empty), std::invalid_argument);
    NL_CHECK_THROWS_AS(NS::mse10(empty, p), std::invalid_argument);
    NL_CHECK_THROWS_AS(NS::mse10_paper(p, empty), std::invalid_argument);
    NL_CHECK_THROWS_AS(NS::point_to_surface_distances(NS::Surface_mesh(), p), std::invalid_argument);
  }

  return nonlocal_test_result();
}
