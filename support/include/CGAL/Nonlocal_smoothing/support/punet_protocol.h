// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for benchmarks (not part of the installed package): the PUNet denoising protocol
// of the point-cloud denoising literature (ScoreDenoise and the methods compared with it since):
// unit-sphere normalisation, Chamfer distance and point-to-mesh distance, so that the numbers are
// comparable with the published tables (which report both x1e4).

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_PUNET_PROTOCOL_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_PUNET_PROTOCOL_H

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/metrics.h>

#include <CGAL/centroid.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

/// Reads the first three numbers of every non-empty line (the data set's `.xyz` clouds).
/// Throws `std::runtime_error` on a line with fewer than three numbers or a non-finite one.
inline std::vector<Point_3> read_xyz_points(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
    throw std::runtime_error("read_xyz_points: cannot read '" + path + "'");
  std::vector<Point_3> points;
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line))
  {
    ++line_number;
    if(line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::istringstream words(line);
    double x, y, z;
    if(!(words >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw std::runtime_error("read_xyz_points: '" + path + "':" + std::to_string(line_number) +
                               ": expected three finite numbers");
    points.emplace_back(x, y, z);
  }
  if(points.empty())
    throw std::runtime_error("read_xyz_points: '" + path + "' holds no point");
  return points;
}

/// The protocol's frame: centre = centre of the axis-aligned bounding box, radius = largest
/// distance of a point from that centre; `normalized = (original - centre) / radius` puts the
/// points in the unit sphere.
struct Unit_sphere_frame
{
  Point_3 centre = CGAL::ORIGIN;
  double radius = 1;

  Point_3 to_normalized(const Point_3& p) const { return CGAL::ORIGIN + (p - centre) / radius; }
  Point_3 to_original(const Point_3& p) const { return centre + (p - CGAL::ORIGIN) * radius; }
};

/// The unit-sphere frame of `points`. Throws `std::invalid_argument` if they are empty or all equal.
inline Unit_sphere_frame unit_sphere_frame(const std::vector<Point_3>& points)
{
  if(points.empty())
    throw std::invalid_argument("unit_sphere_frame: no points");
  CGAL::Bbox_3 box = points.front().bbox();
  for(const Point_3& p : points)
    box += p.bbox();
  Unit_sphere_frame f;
  f.centre = Point_3(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()),
                     0.5 * (box.zmin() + box.zmax()));
  double r2 = 0;
  for(const Point_3& p : points)
    r2 = (std::max)(r2, CGAL::to_double(CGAL::squared_distance(p, f.centre)));
  f.radius = std::sqrt(r2);
  if(!(f.radius > 0) || !std::isfinite(f.radius))
    throw std::invalid_argument("unit_sphere_frame: the points are all equal or not finite");
  return f;
}

/// The unit-sphere frame of the vertices of `mesh` (the frame of the P2M metric).
inline Unit_sphere_frame unit_sphere_frame(const Surface_mesh& mesh)
{
  std::vector<Point_3> v;
  v.reserve(num_vertices(mesh));
  for(auto vd : vertices(mesh))
    v.push_back(mesh.point(vd));
  return unit_sphere_frame(v);
}

/// CD of the protocol (both clouds in the clean cloud's unit-sphere frame): mean over `result` of
/// the squared distance to the nearest clean point plus mean over `clean` of the squared distance
/// to the nearest result point. A sum, not halved: `chamfer_distance()` of metrics.h.
inline double punet_chamfer_distance(const std::vector<Point_3>& clean, const std::vector<Point_3>& result)
{
  return chamfer_distance(clean, result);
}

/// The two terms of the protocol's P2M (`mesh` and `result` in the unit-sphere frame of the mesh
/// vertices); `total()` is what the literature reports (x1e4).
struct Point_to_mesh
{
  double points_to_mesh = 0;    ///< mean over result points of the squared distance to the mesh
  double triangles_to_points = 0; ///< mean over triangles of the squared distance to the nearest result point
  double total() const { return points_to_mesh + triangles_to_points; }
};

namespace internal {

// CGAL's point-triangle distance goes through the supporting plane, which a degenerate (flat)
// triangle does not have: such a triangle is the union of its edges.
inline double squared_distance_to_triangle(const Point_3& p, const Kernel::Triangle_3& t)
{
  if(!t.is_degenerate())
    return CGAL::to_double(CGAL::squared_distance(p, t));
  double d = std::numeric_limits<double>::infinity();
  for(int j = 0; j < 3; ++j)
    d = (std::min)(d, CGAL::to_double(CGAL::squared_distance(p, Kernel::Segment_3(t[j], t[(j + 1) % 3]))));
  return d;
}

} // namespace internal

/// P2M of the protocol, with the mesh's search structures built once for many results. Every
/// triangle of the mesh counts once in the second term, whatever its area, degenerate ones
/// included (their distance is that of their edges), as in the literature's evaluation
/// (pytorch3d's point_mesh_face_distance). The mesh must be a non-empty triangle mesh.
class Punet_point_to_mesh
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Surface_mesh>;
  using Aabb_tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> >;
  using Traits = CGAL::Search_traits_3<Kernel>;
  using Incremental_search = CGAL::Orthogonal_incremental_neighbor_search<Traits>;
  using Kd_tree = Incremental_search::Tree;

  Aabb_tree m_tree;
  std::vector<Kernel::Triangle_3> m_triangles;
  std::vector<Point_3> m_centroids;
  std::vector<double> m_reach; // largest centroid-vertex distance

public:
  /// Keeps a reference to `mesh`, which must outlive the object.
  explicit Punet_point_to_mesh(const Surface_mesh& mesh)
  {
    if(faces(mesh).empty() || !CGAL::is_triangle_mesh(mesh))
      throw std::invalid_argument("Punet_point_to_mesh: the mesh must be a non-empty triangle mesh");
    m_tree.insert(faces(mesh).first, faces(mesh).second, mesh);
    m_tree.build();
    m_tree.accelerate_distance_queries();
    for(auto f : faces(mesh))
    {
      auto h = halfedge(f, mesh);
      m_triangles.emplace_back(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)),
                               mesh.point(target(next(h, mesh), mesh)));
      const Kernel::Triangle_3& t = m_triangles.back();
      m_centroids.push_back(CGAL::centroid(t[0], t[1], t[2]));
      double r = 0;
      for(int j = 0; j < 3; ++j)
        r = (std::max)(r, std::sqrt(CGAL::to_double(CGAL::squared_distance(m_centroids.back(), t[j]))));
      m_reach.push_back(r);
    }
    // The first query builds the AABB tree's internal search structure, before parallel queries.
    m_tree.squared_distance(m_triangles.front()[0]);
  }

  Point_to_mesh operator()(const std::vector<Point_3>& result) const
  {
    if(result.empty())
      throw std::invalid_argument("Punet_point_to_mesh: no result point");
    Point_to_mesh out;
    std::vector<double> to_mesh(result.size());
    std::vector<std::size_t> indices(result.size());
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    CGAL::for_each<CGAL::Parallel_if_available_tag>(indices, [&](std::size_t i) {
      to_mesh[i] = CGAL::to_double(m_tree.squared_distance(result[i]));
      return true;
    });
    out.points_to_mesh = std::accumulate(to_mesh.begin(), to_mesh.end(), 0.) / double(to_mesh.size());

    // Triangle -> nearest point. The points come in increasing distance r from the triangle's
    // centroid c; every point of the triangle is within R (m_reach) of c, so a point at r is at
    // least r - R from the triangle and the search stops once r - R reaches the best distance
    // found: the exact minimum over the points, not the distance to the centroid's nearest point.
    Kd_tree tree(result.begin(), result.end());
    tree.build(); // before the (possibly parallel) const queries
    std::vector<double> nearest(m_triangles.size());
    indices.resize(m_triangles.size());
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    CGAL::for_each<CGAL::Parallel_if_available_tag>(indices, [&](std::size_t i) {
      const double R = m_reach[i];
      double best = std::numeric_limits<double>::infinity(); // squared
      Incremental_search search(tree, m_centroids[i]);
      for(auto it = search.begin(); it != search.end(); ++it)
      {
        const double r = std::sqrt(it->second);
        if(r > R && (r - R) * (r - R) >= best)
          break;
        best = (std::min)(best, internal::squared_distance_to_triangle(it->first, m_triangles[i]));
      }
      nearest[i] = best;
      return true;
    });
    out.triangles_to_points = std::accumulate(nearest.begin(), nearest.end(), 0.) / double(nearest.size());
    return out;
  }
};

/// P2M of the protocol for one result (`mesh` and `result` in the unit-sphere frame of the mesh
/// vertices): `Punet_point_to_mesh(mesh)(result)`.
inline Point_to_mesh punet_point_to_mesh(const Surface_mesh& mesh, const std::vector<Point_3>& result)
{
  return Punet_point_to_mesh(mesh)(result);
}

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_PUNET_PROTOCOL_H
