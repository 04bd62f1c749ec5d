// The PUNet protocol's metrics (punet_protocol.h) against brute force on small inputs: the frame,
// CD, and both terms of P2M, the triangle -> nearest point term with an independent exact
// point-triangle distance (Ericson's closest point on a triangle, not CGAL's) over all pairs.
#include "test_support.h"

#include <CGAL/Nonlocal_smoothing/support/punet_protocol.h>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

namespace NS = CGAL::Nonlocal_smoothing::support;
using NS::Point_3;
using Vector_3 = NS::Kernel::Vector_3;

namespace {

double sq(const Point_3& a, const Point_3& b)
{
  return CGAL::square(a.x() - b.x()) + CGAL::square(a.y() - b.y()) + CGAL::square(a.z() - b.z());
}

double dot(const Vector_3& u, const Vector_3& v) { return u.x() * v.x() + u.y() * v.y() + u.z() * v.z(); }

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5): the Voronoi
// regions of the vertices, then of the edges, then the face.
Point_3 closest_on_triangle(const Point_3& p, const Point_3& a, const Point_3& b, const Point_3& c)
{
  const Vector_3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if(d1 <= 0 && d2 <= 0)
    return a;
  const Vector_3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if(d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + ab * (d1 / (d1 - d3));
  const Vector_3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if(d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1. / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

std::vector<std::array<Point_3, 3> > triangles_of(const NS::Surface_mesh& mesh)
{
  std::vector<std::array<Point_3, 3> > t;
  for(auto f : faces(mesh))
  {
    auto h = halfedge(f, mesh);
    t.push_back({mesh.point(source(h, mesh)), mesh.point(target(h, mesh)), mesh.point(target(next(h, mesh), mesh))});
  }
  return t;
}

double brute_chamfer(const std::vector<Point_3>& clean, const std::vector<Point_3>& result)
{
  auto mean_nn = [](const std::vector<Point_3>& from, const std::vector<Point_3>& to) {
    double s = 0;
    for(const Point_3& p : from)
    {
      double best = std::numeric_limits<double>::infinity();
      for(const Point_3& q : to)
        best = (std::min)(best, sq(p, q));
      s += best;
    }
    return s / double(from.size());
  };
  return mean_nn(result, clean) + mean_nn(clean, result);
}

NS::Point_to_mesh brute_p2m(const NS::Surface_mesh& mesh, const std::vector<Point_3>& result)
{
  const auto tris = triangles_of(mesh);
  NS::Point_to_mesh out;
  for(const Point_3& p : result)
  {
    double best = std::numeric_limits<double>::infinity();
    for(const auto& t : tris)
      best = (std::min)(best, sq(p, closest_on_triangle(p, t[0], t[1], t[2])));
    out.points_to_mesh += best;
  }
  out.points_to_mesh /= double(result.size());
  for(const auto& t : tris)
  {
    double best = std::numeric_limits<double>::infinity();
    for(const Point_3& p : result)
      best = (std::min)(best, sq(p, closest_on_triangle(p, t[0], t[1], t[2])));
    out.triangles_to_points += best;
  }
  out.triangles_to_points /= double(tris.size());
  return out;
}

// A small bent grid of 48 triangles whose sizes grow tenfold across it, so that the large
// triangles have their nearest point far from their centroid.
NS::Surface_mesh small_mesh()
{
  NS::Surface_mesh mesh;
  CGAL::make_grid(4, 6, mesh, [](int i, int j) { return Point_3(0.3 * i * i, 0.2 * j, 0.05 * i * j); }, true);
  return mesh;
}

} // namespace

int main()
{
  // The frame: bounding-box centre and largest distance from it, not the centroid.
  {
    const std::vector<Point_3> p = {Point_3(0, 0, 0), Point_3(0.1, 0, 0), Point_3(0.2, 0, 0), Point_3(4, 2, -2)};
    const NS::Unit_sphere_frame f = NS::unit_sphere_frame(p);
    NL_CHECK_NEAR(f.centre.x(), 2, 1e-15);
    NL_CHECK_NEAR(f.centre.y(), 1, 1e-15);
    NL_CHECK_NEAR(f.centre.z(), -1, 1e-15);
    NL_CHECK_NEAR(f.radius, std::sqrt(6.), 1e-14);
    double max_norm = 0;
    for(const Point_3& q : p)
      max_norm = (std::max)(max_norm, std::sqrt(sq(f.to_normalized(q), CGAL::ORIGIN)));
    NL_CHECK_NEAR(max_norm, 1, 1e-14);
    NL_CHECK_NEAR(f.to_original(f.to_normalized(p[3])).x(), 4, 1e-14);
    NL_CHECK_THROWS(NS::unit_sphere_frame(std::vector<Point_3>(3, Point_3(1, 1, 1))));
  }

  CGAL::Random random(11);
  auto random_cloud = [&](std::size_t n, double spread) {
    std::vector<Point_3> p;
    for(std::size_t i = 0; i < n; ++i)
      p.emplace_back(random.get_double(-spread, spread), random.get_double(-spread, spread),
                     random.get_double(-spread, spread));
    return p;
  };

  // CD against brute force, with clouds of different sizes (the two means have different counts).
  {
    const std::vector<Point_3> clean = random_cloud(300, 1), result = random_cloud(217, 1.2);
    const double expected = brute_chamfer(clean, result);
    NL_CHECK_NEAR(NS::punet_chamfer_distance(clean, result), expected, 1e-12 * expected);
    NL_CHECK(NS::punet_chamfer_distance(clean, clean) == 0);
  }

  // P2M against brute force: points near the mesh, and a sparse cloud far from most triangles (the
  // triangle term then depends on the pruning of the nearest-point search).
  {
    const NS::Surface_mesh mesh = small_mesh();
    NL_CHECK(num_faces(mesh) >= 40);
    std::vector<Point_3> near_points;
    for(const auto& t : triangles_of(mesh))
      for(int k = 0; k < 4; ++k)
      {
        const double u = random.get_double(0, 1), v = random.get_double(0, 1 - u);
        near_points.push_back(t[0] + (t[1] - t[0]) * u + (t[2] - t[0]) * v +
                              Vector_3(random.get_double(-.05, .05), random.get_double(-.05, .05),
                                       random.get_double(-.05, .05)));
      }
    NL_CHECK(near_points.size() >= 160);
    for(const std::vector<Point_3>& result : {near_points, random_cloud(12, 3), random_cloud(400, 1.5)})
    {
      const NS::Point_to_mesh expected = brute_p2m(mesh, result);
      const NS::Point_to_mesh got = NS::punet_point_to_mesh(mesh, result);
      NL_CHECK_NEAR(got.points_to_mesh, expected.points_to_mesh, 1e-10 * expected.points_to_mesh);
      NL_CHECK_NEAR(got.triangles_to_points, expected.triangles_to_points, 1e-10 * expected.triangles_to_points);
      NL_CHECK_NEAR(got.total(), expected.points_to_mesh + expected.triangles_to_points, 1e-10 * got.total());
      NL_CHECK(got.triangles_to_points > 0);
    }

    // One result point: every triangle's nearest point is that point, so the term is the mean of
    // the point-triangle distances, and a point at a vertex is at distance 0 from the mesh.
    const Point_3 v0 = mesh.point(*vertices(mesh).begin());
    const NS::Point_to_mesh single = NS::punet_point_to_mesh(mesh, {v0});
    NL_CHECK_NEAR(single.points_to_mesh, 0, 1e-20);
    double mean = 0;
    const auto tris = triangles_of(mesh);
    for(const auto& t : tris)
      mean += sq(v0, closest_on_triangle(v0, t[0], t[1], t[2]));
    NL_CHECK_NEAR(single.triangles_to_points, mean / double(tris.size()), 1e-12);
    NL_CHECK_THROWS(NS::punet_point_to_mesh(mesh, {}));
  }

  // A degenerate (flat) triangle counts once, as the union of its edges.
  {
    NS::Surface_mesh mesh;
    mesh.add_face(mesh.add_vertex(Point_3(0, 0, 0)), mesh.add_vertex(Point_3(1, 0, 0)), mesh.add_vertex(Point_3(2, 0, 0)));
    const NS::Point_to_mesh d = NS::punet_point_to_mesh(mesh, {Point_3(1, 1, 0), Point_3(3, 0, 0)});
    NL_CHECK_NEAR(d.triangles_to_points, 1, 1e-12);
  }

  // The .xyz reader: three numbers per line, blank lines skipped, a short line is an error.
  {
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::string good = (dir / "punet_protocol_test_good.xyz").string();
    const std::string bad = (dir / "punet_protocol_test_bad.xyz").string();
    std::ofstream(good) << "0.5 -1 2\n\n1e-3 2 3 7\n";
    std::ofstream(bad) << "0.5 -1 2\n1 2\n";
    const std::vector<Point_3> p = NS::read_xyz_points(good);
    NL_CHECK(p.size() == 2);
    NL_CHECK(p.size() == 2 && p[1] == Point_3(1e-3, 2, 3));
    NL_CHECK_THROWS(NS::read_xyz_points(bad));
    std::remove(good.c_str());
    std::remove(bad.c_str());
  }
  return nonlocal_test_result();
}
