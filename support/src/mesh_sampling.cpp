// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The definitions of mesh_sampling.h, compiled once for the programs that link nonlocal_support.

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/point_generators_3.h>
#include <CGAL/Random.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

Surface_mesh read_mesh(const std::string& path)
{
  Surface_mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh))
    throw std::runtime_error("read_mesh: cannot read a polygon mesh from '" + path + "'");
  if(faces(mesh).empty())
    throw std::runtime_error("read_mesh: '" + path + "' contains no face");
  if(!CGAL::is_triangle_mesh(mesh))
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
  return mesh;
}

std::vector<Point_3> sample_mesh(const Surface_mesh& mesh, std::size_t n, unsigned int seed)
{
  if(faces(mesh).empty())
    throw std::invalid_argument("sample_mesh: the mesh has no face");
  if(!CGAL::is_triangle_mesh(mesh))
    throw std::invalid_argument("sample_mesh: the mesh is not a triangle mesh");
  std::vector<std::array<Point_3, 3> > triangles;
  std::vector<double> cumulative_area;
  double area = 0;
  for(auto f : faces(mesh))
  {
    std::array<Point_3, 3> t;
    std::size_t i = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
      t[i++] = mesh.point(target(h, mesh));
    const double a = std::sqrt(CGAL::to_double(Kernel::Triangle_3(t[0], t[1], t[2]).squared_area()));
    if(!(a > 0))
      continue; // degenerate faces cannot be chosen anyway
    area += a;
    triangles.push_back(t);
    cumulative_area.push_back(area);
  }
  if(!(area > 0) || !std::isfinite(area))
    throw std::invalid_argument("sample_mesh: the mesh has zero or non-finite area");

  CGAL::Random random(seed);
  std::vector<Point_3> points;
  points.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const double r = random.get_double(0, area);
    std::size_t t = std::size_t(std::upper_bound(cumulative_area.begin(), cumulative_area.end(), r) -
                                cumulative_area.begin());
    t = (std::min)(t, triangles.size() - 1);
    CGAL::Random_points_in_triangle_3<Point_3> generator(triangles[t][0], triangles[t][1], triangles[t][2], random);
    points.push_back(*generator);
  }
  return points;
}

double bounding_box_diagonal(const std::vector<Point_3>& points)
{
  if(points.empty())
    return 0;
  CGAL::Bbox_3 box = points.front().bbox();
  for(const Point_3& p : points)
    box += p.bbox();
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

Normalization normalize(std::vector<Point_3>& points, Surface_mesh& mesh)
{
  if(points.empty())
    throw std::invalid_argument("normalize: no points");
  const double diagonal = bounding_box_diagonal(points);
  if(!(diagonal > 0) || !std::isfinite(diagonal))
    throw std::invalid_argument("normalize: the points have a degenerate bounding box");

  // Plain double sums: the same result whatever CGAL::centroid does internally.
  double sx = 0, sy = 0, sz = 0;
  for(const Point_3& p : points)
  {
    sx += p.x();
    sy += p.y();
    sz += p.z();
  }
  const double n = double(points.size());
  Normalization t;
  t.centre = Point_3(sx / n, sy / n, sz / n);
  t.scale = 1. / diagonal;

  for(Point_3& p : points)
    p = t.to_normalized(p);
  for(auto v : vertices(mesh))
    mesh.point(v) = t.to_normalized(mesh.point(v));
  return t;
}

void add_gaussian_noise(std::vector<Point_3>& points, double sigma, std::uint64_t seed)
{
  if(!(sigma >= 0) || !std::isfinite(sigma))
    throw std::invalid_argument("add_gaussian_noise: sigma must be finite and >= 0");
  std::mt19937_64 engine(seed);
  // 53 random bits -> (0, 1], never 0 so that log() is finite.
  auto uniform = [&engine]() { return (double(engine() >> 11) + 1.) * (1. / 9007199254740992.); };
  const double two_pi = 6.283185307179586476925286766559;
  bool has_spare = false;
  double spare = 0;
  auto normal = [&]() {
    if(has_spare)
    {
      has_spare = false;
      return spare;
    }
    const double r = std::sqrt(-2. * std::log(uniform()));
    const double a = two_pi * uniform();
    spare = r * std::sin(a);
    has_spare = true;
    return r * std::cos(a);
  };
  for(Point_3& p : points)
  {
    const double dx = normal(), dy = normal(), dz = normal();
    p = Point_3(p.x() + sigma * dx, p.y() + sigma * dy, p.z() + sigma * dz);
  }
}

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL
