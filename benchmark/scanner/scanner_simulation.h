// A scanner-like sampling of a triangle mesh: rays cast from a few sensor positions on a regular
// azimuth/elevation grid, first hit by CGAL's AABB tree, noise along the ray that grows with the
// range, and mixed pixels at depth discontinuities. Real scans are not isotropic Poisson clouds:
// their density falls with the range squared and is anisotropic (scan lines), occluded parts have
// no point, the error is along the line of sight, and silhouettes leave points between the surfaces.
// The model and the reason of each constant: benchmark/README.md, "Scanner-like benchmark".
#ifndef NONLOCAL_BENCHMARK_SCANNER_SIMULATION_H
#define NONLOCAL_BENCHMARK_SCANNER_SIMULATION_H

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/for_each.h>

#include <boost/variant/get.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace nonlocal_benchmark {
namespace scanner {

using Kernel = CGAL::Nonlocal_smoothing::support::Kernel;
using Point_3 = CGAL::Nonlocal_smoothing::support::Point_3;
using Vector_3 = CGAL::Nonlocal_smoothing::support::Vector_3;
using Surface_mesh = CGAL::Nonlocal_smoothing::support::Surface_mesh;

/// First hits of rays and distances to a triangle mesh, with one AABB tree built once.
/// Keeps a reference to the mesh, which must outlive the object.
class Ray_caster
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Surface_mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> >;
  Tree m_tree;

public:
  explicit Ray_caster(const Surface_mesh& mesh)
  {
    if(faces(mesh).empty() || !CGAL::is_triangle_mesh(mesh))
      throw std::invalid_argument("Ray_caster: the mesh must be a non-empty triangle mesh");
    m_tree.insert(faces(mesh).first, faces(mesh).second, mesh);
    m_tree.build();
    m_tree.accelerate_distance_queries();
    // The first distance query builds the internal search structure: before any parallel query.
    m_tree.squared_distance(CGAL::ORIGIN);
  }

  /// Distance from `origin` to the first surface point along the unit `direction`, +infinity for a
  /// miss. A ray in the plane of a triangle meets it in a segment: its near end is the hit.
  double first_hit_range(const Point_3& origin, const Vector_3& direction) const
  {
    const auto hit = m_tree.first_intersection(Kernel::Ray_3(origin, direction));
    if(!hit)
      return std::numeric_limits<double>::infinity();
    if(const Point_3* p = boost::get<Point_3>(&hit->first))
      return std::sqrt(CGAL::to_double(CGAL::squared_distance(origin, *p)));
    const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&hit->first);
    return std::sqrt((std::min)(CGAL::to_double(CGAL::squared_distance(origin, s->source())),
                                CGAL::to_double(CGAL::squared_distance(origin, s->target()))));
  }

  double squared_distance(const Point_3& p) const { return CGAL::to_double(m_tree.squared_distance(p)); }

  /// Mean over `points` of the squared distance to the mesh (0 for no point).
  double mean_squared_distance(const std::vector<Point_3>& points) const
  {
    std::vector<double> d(points.size());
    std::vector<std::size_t> indices(points.size());
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    CGAL::for_each<CGAL::Parallel_if_available_tag>(indices, [&](std::size_t i) {
      d[i] = squared_distance(points[i]);
      return true;
    });
    return points.empty() ? 0. : std::accumulate(d.begin(), d.end(), 0.) / double(points.size());
  }
};

/// A sensor at `position` whose scan grid is centred on the direction to `target`; its scan lines
/// are horizontal for the world's z axis (or x, if it looks along z).
struct Sensor
{
  Point_3 position;
  Point_3 target;
};

/// The sensor's orthonormal frame: `forward` to the target, `left` and `up` across.
struct Sensor_frame
{
  Vector_3 forward, left, up;

  explicit Sensor_frame(const Sensor& s)
  {
    forward = s.target - s.position;
    const double length = std::sqrt(CGAL::to_double(forward.squared_length()));
    if(!(length > 0) || !std::isfinite(length))
      throw std::invalid_argument("Sensor_frame: the sensor is at its target");
    forward = forward / length;
    Vector_3 world_up(0, 0, 1);
    if(std::abs(CGAL::to_double(forward * world_up)) > 0.99)
      world_up = Vector_3(1, 0, 0);
    left = CGAL::cross_product(world_up, forward);
    left = left / std::sqrt(CGAL::to_double(left.squared_length()));
    up = CGAL::cross_product(forward, left);
  }

  /// The unit ray direction at `azimuth` (positive to the left) and `elevation` (positive up), radians.
  Vector_3 direction(double azimuth, double elevation) const
  {
    return std::cos(elevation) * (std::cos(azimuth) * forward + std::sin(azimuth) * left) + std::sin(elevation) * up;
  }
};

/// The regular ray grid of a sensor: elevation rows (the scan lines), azimuth columns, centred on
/// the forward direction. Row r is at elevation (r - (rows-1)/2) * elevation_step, likewise columns.
struct Scan_pattern
{
  double azimuth_step = 0;   ///< radians, along a scan line
  double elevation_step = 0; ///< radians, between scan lines
  std::size_t rows = 0, columns = 0;

  double azimuth(std::size_t column) const { return (double(column) - 0.5 * double(columns - 1)) * azimuth_step; }
  double elevation(std::size_t row) const { return (double(row) - 0.5 * double(rows - 1)) * elevation_step; }

  /// The grid that covers a cone of `half_angle` (radians) with the given steps.
  static Scan_pattern covering(double half_angle, double azimuth_step, double elevation_step)
  {
    if(!(half_angle > 0) || !(azimuth_step > 0) || !(elevation_step > 0))
      throw std::invalid_argument("Scan_pattern: the angles must be > 0");
    Scan_pattern p;
    p.azimuth_step = azimuth_step;
    p.elevation_step = elevation_step;
    p.columns = 2 * std::size_t(std::ceil(half_angle / azimuth_step)) + 1;
    p.rows = 2 * std::size_t(std::ceil(half_angle / elevation_step)) + 1;
    return p;
  }
};

/// Standard deviation of the range noise: `constant + per_unit_range * range`.
struct Range_noise
{
  double constant = 0;
  double per_unit_range = 0;
  double sigma(double range) const { return constant + per_unit_range * range; }
};

/// A ray whose clean range differs by more than `jump_threshold` from that of a neighbouring ray
/// (left, right, or in the next scan line up or down) that also hits straddles a depth
/// discontinuity; with `probability` it returns a mixed pixel: a range uniform between the near and
/// the far range of that largest jump, along its own direction. A neighbour that misses does not
/// count (no background return).
struct Mixed_pixels
{
  double jump_threshold = std::numeric_limits<double>::infinity();
  double probability = 0;
};

struct Scanner_settings
{
  std::vector<Sensor> sensors;
  Scan_pattern pattern;
  Range_noise noise;
  Mixed_pixels mixed;
  std::uint64_t seed = 1;
};

/// One return of the scanner.
struct Scan_point
{
  Point_3 point;        ///< the measured point: sensor + noisy range x direction
  Point_3 clean_hit;    ///< the true first hit of the ray (the ground truth of the point)
  double clean_range = 0;
  double range = 0;     ///< the measured range (mixed and noisy)
  std::size_t sensor = 0, row = 0, column = 0;
  bool mixed = false;
};

namespace internal {

// SplitMix64: a counter-based generator, so that each ray's draws depend on (seed, sensor, row,
// column) only and the scan is the same whatever the order or the threads of the casting.
inline std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

class Ray_random
{
  std::uint64_t m_state;

public:
  Ray_random(std::uint64_t seed, std::size_t sensor, std::size_t row, std::size_t column)
    : m_state(splitmix64(splitmix64(splitmix64(seed) ^ std::uint64_t(sensor)) ^ std::uint64_t(row)) ^
              (std::uint64_t(column) << 1))
  {}
  /// Uniform in (0, 1]: never 0, so that log() is finite.
  double uniform()
  {
    m_state = splitmix64(m_state);
    return (double(m_state >> 11) + 1.) * (1. / 9007199254740992.);
  }
  /// A standard normal deviate (Box-Muller, the same with every standard library).
  double normal()
  {
    const double r = std::sqrt(-2. * std::log(uniform()));
    return r * std::cos(6.283185307179586476925286766559 * uniform());
  }
};

} // namespace internal

/// Casts every ray of every sensor and returns the hits, sensor by sensor, row by row, column by
/// column. Occluded surfaces get no point: only the first hit of a ray is returned.
inline std::vector<Scan_point> scan(const Ray_caster& caster, const Scanner_settings& settings)
{
  const Scan_pattern& grid = settings.pattern;
  if(grid.rows == 0 || grid.columns == 0)
    throw std::invalid_argument("scan: empty scan pattern");
  if(!(settings.mixed.probability >= 0 && settings.mixed.probability <= 1))
    throw std::invalid_argument("scan: the mixed-pixel probability must be in [0, 1]");
  std::vector<Scan_point> out;
  for(std::size_t s = 0; s < settings.sensors.size(); ++s)
  {
    const Sensor& sensor = settings.sensors[s];
    const Sensor_frame frame(sensor);
    const std::size_t n = grid.rows * grid.columns;
    std::vector<double> range(n);
    std::vector<std::size_t> indices(n);
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    CGAL::for_each<CGAL::Parallel_if_available_tag>(indices, [&](std::size_t i) {
      range[i] = caster.first_hit_range(sensor.position, frame.direction(grid.azimuth(i % grid.columns),
                                                                           grid.elevation(i / grid.columns)));
      return true;
    });
    for(std::size_t row = 0; row < grid.rows; ++row)
      for(std::size_t column = 0; column < grid.columns; ++column)
      {
        const double r = range[row * grid.columns + column];
        if(!std::isfinite(r))
          continue;
        // The largest jump to a neighbour that hits.
        double jump = 0, other = r;
        const auto consider = [&](std::size_t rr, std::size_t cc) {
          const double q = range[rr * grid.columns + cc];
          if(std::isfinite(q) && std::abs(q - r) > jump)
          {
            jump = std::abs(q - r);
            other = q;
          }
        };
        if(column > 0) consider(row, column - 1);
        if(column + 1 < grid.columns) consider(row, column + 1);
        if(row > 0) consider(row - 1, column);
        if(row + 1 < grid.rows) consider(row + 1, column);

        internal::Ray_random random(settings.seed, s, row, column);
        Scan_point p;
        p.sensor = s;
        p.row = row;
        p.column = column;
        p.clean_range = r;
        p.range = r;
        // Always two draws, whether the ray is a silhouette ray or not: its noise does not depend
        // on the threshold.
        const double mix_draw = random.uniform(), mix_position = random.uniform();
        if(jump > settings.mixed.jump_threshold && mix_draw <= settings.mixed.probability)
        {
          p.mixed = true;
          p.range = (std::min)(r, other) + mix_position * jump;
        }
        p.range += settings.noise.sigma(p.range) * random.normal();
        const Vector_3 d = frame.direction(grid.azimuth(column), grid.elevation(row));
        p.clean_hit = sensor.position + r * d;
        p.point = sensor.position + p.range * d;
        out.push_back(p);
      }
  }
  return out;
}

inline std::vector<Point_3> measured_points(const std::vector<Scan_point>& scan)
{
  std::vector<Point_3> points;
  points.reserve(scan.size());
  for(const Scan_point& p : scan)
    points.push_back(p.point);
  return points;
}

inline std::vector<Point_3> clean_hits(const std::vector<Scan_point>& scan)
{
  std::vector<Point_3> points;
  points.reserve(scan.size());
  for(const Scan_point& p : scan)
    points.push_back(p.clean_hit);
  return points;
}

} // namespace scanner
} // namespace nonlocal_benchmark

#endif
