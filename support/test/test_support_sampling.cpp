// Sampling, normalisation and noise of support/mesh_sampling.h: determinism and statistics.
#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/metrics.h>

#include "test_support.h"

#include <CGAL/boost/graph/generators.h>

#include <fstream>
#include <string>
#include <vector>

namespace NS = CGAL::Nonlocal_smoothing::support;
using NS::Point_3;

int main()
{
  // Two triangles in the plane z = 0 with areas 1 and 3: area-uniform sampling puts ~1/4 on the first.
  NS::Surface_mesh mesh;
  {
    auto a = mesh.add_vertex(Point_3(0, 0, 0)), b = mesh.add_vertex(Point_3(2, 0, 0)),
         c = mesh.add_vertex(Point_3(0, 1, 0));
    auto d = mesh.add_vertex(Point_3(10, 0, 0)), e = mesh.add_vertex(Point_3(13, 0, 0)),
         f = mesh.add_vertex(Point_3(10, 2, 0));
    mesh.add_face(a, b, c);
    mesh.add_face(d, e, f);
  }
  const std::size_t n = 20000;
  const std::vector<Point_3> s1 = NS::sample_mesh(mesh, n, 7);
  const std::vector<Point_3> s2 = NS::sample_mesh(mesh, n, 7);
  const std::vector<Point_3> s3 = NS::sample_mesh(mesh, n, 8);
  NL_CHECK(s1.size() == n);
  NL_CHECK(s1 == s2);
  NL_CHECK(s1 != s3);
  {
    std::size_t first = 0;
    for(const Point_3& p : s1)
    {
      NL_CHECK(p.z() == 0);
      if(p.x() < 5)
        ++first;
    }
    // Binomial(n, 1/4): standard deviation ~0.003 of n; 0.02 is > 6 standard deviations.
    NL_CHECK(std::abs(double(first) / n - 0.25) < 0.02);
  }
  NL_CHECK(NS::sample_mesh(mesh, 0, 1).empty());
  NL_CHECK_THROWS_AS(NS::sample_mesh(NS::Surface_mesh(), 10, 1), std::invalid_argument);

  // Normalisation: centroid at the origin, unit bounding-box diagonal, mesh moved with the points.
  {
    NS::Surface_mesh ico;
    CGAL::make_icosahedron(ico, Point_3(5, -3, 2), 40.);
    std::vector<Point_3> p = NS::sample_mesh(ico, 3000, 1);
    const std::vector<Point_3> original = p;
    const NS::Normalization t = NS::normalize(p, ico);
    double cx = 0, cy = 0, cz = 0;
    for(const Point_3& q : p)
    {
      cx += q.x();
      cy += q.y();
      cz += q.z();
    }
    NL_CHECK(std::abs(cx / p.size()) < 1e-12 && std::abs(cy / p.size()) < 1e-12 && std::abs(cz / p.size()) < 1e-12);
    NL_CHECK_CLOSE(NS::bounding_box_diagonal(p), 1., 1e-12);
    NL_CHECK(NS::point_to_surface_distance(ico, p).max < 1e-12);
    NL_CHECK(std::sqrt(CGAL::squared_distance(t.to_original(p[10]), original[10])) < 1e-10);
    std::vector<Point_3> same(3, Point_3(1, 1, 1));
    NL_CHECK_THROWS_AS(NS::normalize(same, ico), std::invalid_argument);
  }

  // Noise: deterministic, zero mean, standard deviation sigma per coordinate.
  {
    const std::vector<Point_3> base(30000, Point_3(1, 2, 3));
    std::vector<Point_3> a = base, b = base, c = base;
    const double sigma = 0.01;
    NS::add_gaussian_noise(a, sigma, 123);
    NS::add_gaussian_noise(b, sigma, 123);
    NS::add_gaussian_noise(c, sigma, 124);
    NL_CHECK(a == b);
    NL_CHECK(a != c);
    double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
    std::size_t beyond_3sigma = 0;
    for(const Point_3& p : a)
    {
      const double d[3] = {p.x() - 1, p.y() - 2, p.z() - 3};
      for(int j = 0; j < 3; ++j)
      {
        sum[j] += d[j];
        sq[j] += d[j] * d[j];
        if(std::abs(d[j]) > 3 * sigma)
          ++beyond_3sigma;
      }
    }
    const double m = double(a.size());
    for(int j = 0; j < 3; ++j)
    {
      // Standard error of the mean is sigma/sqrt(m) ~ 0.006 sigma; of the std ~ 0.004 sigma.
      NL_CHECK(std::abs(sum[j] / m) < 0.03 * sigma);
      NL_CHECK(std::abs(std::sqrt(sq[j] / m) / sigma - 1) < 0.02);
    }
    // Gaussian tails: 0.27% beyond 3 sigma (a uniform or triangular deviate would give ~0).
    NL_CHECK(std::abs(double(beyond_3sigma) / (3 * m) - 0.0027) < 0.001);
    std::vector<Point_3> z = base;
    NS::add_gaussian_noise(z, 0., 5);
    NL_CHECK(z == base);
    NL_CHECK_THROWS_AS(NS::add_gaussian_noise(z, -1., 5), std::invalid_argument);
  }

  // Reading: a clear error on a missing file; a real CGAL mesh if the data set is there.
  NL_CHECK_THROWS_AS(NS::read_mesh("/nonexistent/mesh.off"), std::runtime_error);
  {
    const std::string path = std::string(NONLOCAL_MESH_DIR) + "/fandisk_large.off";
    if(std::ifstream(path).good())
    {
      NS::Surface_mesh fandisk = NS::read_mesh(path);
      NL_CHECK(CGAL::is_triangle_mesh(fandisk));
      NL_CHECK(faces(fandisk).size() > 1000);
      const std::vector<Point_3> p = NS::sample_mesh(fandisk, 1000, 0);
      NL_CHECK(p == NS::sample_mesh(fandisk, 1000, 0));
      NL_CHECK(NS::point_to_surface_distance(fandisk, p).max < 1e-9 * NS::bounding_box_diagonal(p));
    }
    else
      std::cout << "note: " << path << " not found, real-mesh checks skipped" << std::endl;
  }

  return nonlocal_test_result();
}
