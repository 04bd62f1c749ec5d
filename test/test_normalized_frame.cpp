// Stage 0: the normalised frame (bounding-box centre at the origin, unit diagonal) on hand-computable
// clouds and across the whole range of doubles: coordinates of 1e300 and up to the largest double,
// spreads of 1e-300 and of a few subnormal units, large offsets with a small spread. The direct
// formulas (squared extents, (p - c) / diagonal) overflow to NaN or report such clouds as "all points
// identical"; the frame must give every finite cloud its normalised positions, with the same bits as
// the direct formulas wherever those are exact enough not to overflow or underflow.
#include <CGAL/Nonlocal_smoothing/internal/common/normalized_frame.h>
#include "test_support.h"

#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// Eigen's vector has x(), y(), z(), which is all the frame reads through the point map.
typedef Eigen::Vector3d Point;
typedef CGAL::Identity_property_map<Point> Map;

static NL::Normalized_frame frame_of(const std::vector<Point>& points)
{
  return NL::Normalized_frame(points.begin(), points.end(), Map());
}

static bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

static const double eps = std::numeric_limits<double>::epsilon();

// A noisy unit-sized cloud, not centred, with a different extent per axis.
static std::vector<Point> unit_cloud(std::size_t n, unsigned int seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Point> points(n);
  for(Point& p : points)
    p = Point(0.3 + u(rng), 0.5 * u(rng) - 0.2, 0.25 * u(rng));
  return points;
}

// to_input(to_normalized(p)) returns p up to the roundings of both conversions: a few units in the
// last place of |p| and of the diagonal. Returns the largest error in those units.
static double round_trip_error(const NL::Normalized_frame& frame, const std::vector<Point>& input)
{
  double worst = 0.;
  const double diagonal_scale = frame.to_input_length(1.);
  for(std::size_t i = 0; i < input.size(); ++i)
  {
    const Point back = frame.to_input(frame.points()[i]);
    for(int a = 0; a < 3; ++a)
    {
      NL_CHECK(std::isfinite(back[a]));
      // With a diagonal beyond the largest double, the half-range of the coordinates bounds it.
      const double scale = std::abs(input[i][a]) +
        (std::isfinite(diagonal_scale) ? diagonal_scale : std::numeric_limits<double>::max());
      worst = (std::max)(worst, std::abs(back[a] - input[i][a]) / (eps * scale));
    }
  }
  return worst;
}

// Tolerance of the round trip, in units of eps * (|p| + diagonal).
static const double round_trip_tolerance = 2.;

// The normalised positions of `scaled` (the unit cloud times s) equal those of the unit cloud: the
// frame is scale-invariant, up to the rounding of the products p * s (an ulp each).
static void check_scale_invariance(const std::vector<Point>& unit, double s)
{
  std::vector<Point> scaled(unit.size());
  for(std::size_t i = 0; i < unit.size(); ++i)
    scaled[i] = unit[i] * s;
  const NL::Normalized_frame a = frame_of(unit);
  const NL::Normalized_frame b = frame_of(scaled);
  NL_CHECK_CLOSE(b.to_input_length(1.) / s, a.diagonal(), 4 * eps);
  double worst = 0.;
  for(std::size_t i = 0; i < unit.size(); ++i)
    worst = (std::max)(worst, (b.points()[i] - a.points()[i]).cwiseAbs().maxCoeff());
  std::cout << "scale " << s << ": normalised positions within " << worst << " of the unit cloud's" << std::endl;
  NL_CHECK(worst <= 8 * eps);
  NL_CHECK(round_trip_error(b, scaled) <= round_trip_tolerance);
}

int main()
{
  // Hand-computable: lo (0, 0, 0), hi (3, 4, 0), centre (1.5, 2, 0), diagonal 5.
  {
    const std::vector<Point> points = { Point(0, 0, 0), Point(3, 0, 0), Point(0, 4, 0), Point(1.5, 2, 0) };
    const NL::Normalized_frame frame = frame_of(points);
    NL_CHECK(frame.diagonal() == 5.);
    NL_CHECK(frame.center() == Point(1.5, 2, 0));
    NL_CHECK(frame.points()[0] == Point(-1.5 / 5., -2. / 5., 0.));
    NL_CHECK(frame.points()[1] == Point(1.5 / 5., -2. / 5., 0.));
    NL_CHECK(frame.points()[2] == Point(-1.5 / 5., 2. / 5., 0.));
    NL_CHECK(frame.points()[3] == Point(0., 0., 0.));
    NL_CHECK(frame.to_normalized_length(5.) == 1.);
    NL_CHECK(frame.to_input_length(0.5) == 2.5);
    NL_CHECK(frame.to_input(Point(0.1, 0.2, 0.)) == Point(0.1 * 5. + 1.5, 0.2 * 5. + 2., 0.));
    NL_CHECK(round_trip_error(frame, points) <= round_trip_tolerance);
    // Handed over, the positions leave the frame; to_normalized() gives their bits again.
    NL::Normalized_frame taken = frame_of(points);
    const std::vector<Point> normalized = taken.take_points();
    NL_CHECK(taken.points().empty() && normalized == frame.points());
    for(std::size_t i = 0; i < points.size(); ++i)
      for(int a = 0; a < 3; ++a)
        NL_CHECK(same_bits(taken.to_normalized(points[i])[a], normalized[i][a]));
  }

  // Where the direct formulas neither overflow nor underflow, the frame gives their bits.
  for(double s : { 1., 1e-3, 7.5e5 })
  {
    std::vector<Point> points = unit_cloud(2000, 5);
    for(Point& p : points)
      p *= s;
    Point lo = points[0], hi = points[0];
    for(const Point& p : points)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Point centre = 0.5 * (lo + hi);
    const double diagonal = (hi - lo).norm();
    const NL::Normalized_frame frame = frame_of(points);
    NL_CHECK(same_bits(frame.diagonal(), diagonal));
    NL_CHECK(same_bits(frame.to_normalized_length(0.01 * s), 0.01 * s / diagonal));
    NL_CHECK(same_bits(frame.to_input_length(0.01), 0.01 * diagonal));
    std::size_t different = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      const Point direct = (points[i] - centre) / diagonal;
      const Point back = direct * diagonal + centre;
      for(int a = 0; a < 3; ++a)
        if(!same_bits(frame.points()[i][a], direct[a]) || !same_bits(frame.to_input(direct)[a], back[a]))
          ++different;
    }
    NL_CHECK(different == 0);
  }

  // Large and small scales: the same normalised positions as at unit scale.
  const std::vector<Point> unit = unit_cloud(3000, 7);
  for(double s : { 1e154, 1e200, 1e300, 1e307, 1e-162, 1e-200, 1e-300, 1e-305 })
    check_scale_invariance(unit, s);

  // Up to the largest double: the extent along x is twice the largest double, the diagonal is not
  // representable, the normalised positions and lengths are. Hand-computable: x in [-M, M], y in
  // [0, M], centre (0, M/2, 0), diagonal M sqrt(5).
  {
    const double M = std::numeric_limits<double>::max();
    const std::vector<Point> points = { Point(-M, 0, 0), Point(M, 0, 0), Point(0, M, 0), Point(M, M, 0) };
    const NL::Normalized_frame frame = frame_of(points);
    NL_CHECK(frame.diagonal() == std::numeric_limits<double>::infinity());
    NL_CHECK(frame.center() == Point(0, 0.5 * M, 0));
    const double r5 = 1. / std::sqrt(5.);
    NL_CHECK_CLOSE(frame.points()[0].x(), -r5, 2 * eps);
    NL_CHECK_CLOSE(frame.points()[0].y(), -0.5 * r5, 2 * eps);
    NL_CHECK_CLOSE(frame.points()[3].x(), r5, 2 * eps);
    NL_CHECK_CLOSE(frame.points()[3].y(), 0.5 * r5, 2 * eps);
    NL_CHECK_CLOSE(frame.to_normalized_length(M), r5, 2 * eps);
    NL_CHECK(frame.to_input_length(1.) == std::numeric_limits<double>::infinity());
    NL_CHECK_CLOSE(frame.to_input_length(0.1), 0.1 * std::sqrt(5.) * M, 4 * eps);
    NL_CHECK(round_trip_error(frame, points) <= round_trip_tolerance);
    // Only positions beyond the largest double are infinite.
    NL_CHECK(frame.to_input(Point(2., 0., 0.)).x() == std::numeric_limits<double>::infinity());
  }
  // All coordinates near the largest double, one sign: lo + hi overflows, the extent does not.
  {
    const double M = std::numeric_limits<double>::max();
    std::vector<Point> points = unit_cloud(500, 9);
    for(Point& p : points)
      p = Point(M * (0.7 + 0.1 * p.x()), M * (0.75 + 0.2 * p.y()), -M * (0.5 + 0.3 * p.z()));
    const NL::Normalized_frame frame = frame_of(points);
    NL_CHECK(std::isfinite(frame.diagonal()));
    NL_CHECK(frame.center().allFinite());
    for(const Point& q : frame.points())
      NL_CHECK(q.allFinite() && q.cwiseAbs().maxCoeff() <= 0.5);
    NL_CHECK(round_trip_error(frame, points) <= round_trip_tolerance);
  }

  // Subnormal spread, hand-computable: x in [0, 3u], y in [0, 4u] with u the smallest subnormal, a
  // diagonal of exactly 5u. The centre (1.5u, 2u) is not representable and rounds to (2u, 2u); the
  // frame stays exact around it and the round trip gives back every point.
  {
    const double u = std::numeric_limits<double>::denorm_min();
    const std::vector<Point> points = { Point(0, 0, 0), Point(3 * u, 0, 0), Point(0, 4 * u, 0), Point(3 * u, 4 * u, 0) };
    const NL::Normalized_frame frame = frame_of(points);
    NL_CHECK(frame.diagonal() == 5 * u);
    NL_CHECK(frame.center() == Point(2 * u, 2 * u, 0));
    NL_CHECK(frame.points()[0] == Point(-0.4, -0.4, 0.));
    NL_CHECK(frame.points()[3] == Point(0.2, 0.4, 0.));
    for(std::size_t i = 0; i < points.size(); ++i)
      NL_CHECK(frame.to_input(frame.points()[i]) == points[i]);
  }

  // A spread of 1e-200 is not "all points identical", nor is one of 1e-300 around 1e-290.
  {
    std::vector<Point> points = unit;
    for(Point& p : points)
      p = Point(1e-290, -1e-290, 3e-291) + p * 1e-300;
    const NL::Normalized_frame frame = frame_of(points);
    NL_CHECK(frame.diagonal() > 0.);
    NL_CHECK(round_trip_error(frame, points) <= round_trip_tolerance);
  }

  // A large offset with a small spread: points on a grid of step 1/8 (exact at 1e15, whose ulp is
  // 1/8) have, by Sterbenz's lemma, exactly the normalised positions of the same grid without the
  // offset.
  {
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> step(-80, 80);
    std::vector<Point> grid(1000), offset(1000);
    const Point shift(1e15, -1e15, 1e15 + 1024.);
    for(std::size_t i = 0; i < grid.size(); ++i)
    {
      grid[i] = Point(step(rng), step(rng), step(rng)) * 0.125;
      offset[i] = grid[i] + shift;
    }
    const NL::Normalized_frame a = frame_of(grid);
    const NL::Normalized_frame b = frame_of(offset);
    NL_CHECK(same_bits(a.diagonal(), b.diagonal()));
    NL_CHECK(b.center() == a.center() + shift);
    std::size_t different = 0;
    for(std::size_t i = 0; i < grid.size(); ++i)
      different += a.points()[i] == b.points()[i] ? 0 : 1;
    NL_CHECK(different == 0);
    NL_CHECK(round_trip_error(b, offset) <= round_trip_tolerance);
  }

  // Bad input: identical points (at any magnitude), non-finite coordinates. No point: an empty frame.
  NL_CHECK_THROWS_AS(frame_of(std::vector<Point>(5, Point(1, 2, 3))), std::invalid_argument);
  NL_CHECK_THROWS_AS(frame_of(std::vector<Point>(5, Point(1e-310, 0, 0))), std::invalid_argument);
  NL_CHECK_THROWS_AS(frame_of(std::vector<Point>(5, Point(1e308, -1e308, 0))), std::invalid_argument);
  NL_CHECK_THROWS(frame_of(std::vector<Point>(1, Point(1, 2, 3))));
  NL_CHECK_THROWS(frame_of({ Point(0, 0, 0), Point(std::nan(""), 0, 0) }));
  NL_CHECK_THROWS(frame_of({ Point(0, 0, 0), Point(0, std::numeric_limits<double>::infinity(), 0) }));
  {
    const NL::Normalized_frame empty = frame_of({});
    NL_CHECK(empty.points().empty());
    NL_CHECK(empty.diagonal() == 0.);
  }
  return nonlocal_test_result();
}
