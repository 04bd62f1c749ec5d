// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_NORMALIZED_FRAME_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_NORMALIZED_FRAME_H

#include <CGAL/double.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The frame in which the similarity threshold is defined: bounding-box centre at the origin, unit
// bounding-box diagonal (the paper's data is normalised this way). Working in it also keeps large
// coordinate offsets from eating the precision of the patch statistics.
//
// Every finite input has a frame. The diagonal is kept as 2^exponent * scaled_diagonal with
// scaled_diagonal in [1, 2 sqrt(3)): squaring the extents directly overflows from coordinates of
// about 1e154 and underflows to zero below spreads of about 1e-162, and dividing by the diagonal
// overflows or loses every digit at the ends of the range. Scaling by a power of two is exact, so
// where the direct formulas neither overflow nor underflow, this frame gives the same bits as
// they do. Only the diagonal itself may not be representable (extents above ~1e308): `diagonal()`
// is then +inf; the length conversions below stay exact.
class Normalized_frame
{
public:
  // Reads the positions, rejecting non-finite coordinates and clouds whose points are all identical.
  template <typename PointIterator, typename PointMap>
  Normalized_frame(PointIterator begin, PointIterator end, PointMap point_map)
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    std::size_t index = 0;
    for(PointIterator it = begin; it != end; ++it, ++index)
    {
      const auto& p = get(point_map, *it);
      const Eigen::Vector3d q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      if(!q.allFinite())
        throw std::invalid_argument("nonlocal_position_smooth_point_set: point " + std::to_string(index) +
                                    " has a non-finite coordinate");
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
      m_points.push_back(q);
    }
    if(m_points.empty())
      return;

    Eigen::Vector3d extent; // hi - lo, or its half where hi - lo overflows
    bool halved = false;
    for(int a = 0; a < 3; ++a)
    {
      const double sum = lo[a] + hi[a];
      // Halving after the sum is exact for subnormal bounds, halving first cannot overflow.
      m_center[a] = std::isfinite(sum) ? 0.5 * sum : 0.5 * lo[a] + 0.5 * hi[a];
      extent[a] = hi[a] - lo[a];
      halved = halved || !std::isfinite(extent[a]);
    }
    if(halved)
      extent = 0.5 * hi - 0.5 * lo;
    const double largest = extent.maxCoeff();
    if(!(largest > 0.))
      throw std::invalid_argument("nonlocal_position_smooth_point_set: all points are identical");
    // The largest extent scaled into [1, 2); extents below 2^-1000 of it may lose digits, which
    // cannot change the diagonal.
    m_exponent = std::ilogb(largest) + (halved ? 1 : 0);
    for(int a = 0; a < 3; ++a)
      extent[a] = std::ldexp(extent[a], (halved ? 1 : 0) - m_exponent);
    m_scaled_diagonal = extent.norm();

    for(Eigen::Vector3d& q : m_points)
      q = to_normalized(q);
  }

  // The bounding-box diagonal in input units: 0 for no point, +inf if it exceeds the largest double.
  double diagonal() const { return std::ldexp(m_scaled_diagonal, m_exponent); }
  const Eigen::Vector3d& center() const { return m_center; }

  // The input in the normalised frame, in input order; empty once handed over by `take_points()`,
  // so that the frame does not keep a copy of the cloud (`to_normalized()` of an input point gives
  // the same bits again).
  const std::vector<Eigen::Vector3d>& points() const { return m_points; }
  std::vector<Eigen::Vector3d> take_points()
  {
    std::vector<Eigen::Vector3d> points;
    points.swap(m_points);
    return points;
  }

  // |p - centre| never exceeds the largest double and scaling by a power of two is exact, so every
  // input point has a normalised position, with the input's relative precision.
  Eigen::Vector3d to_normalized(const Eigen::Vector3d& p) const
  {
    Eigen::Vector3d q;
    for(int a = 0; a < 3; ++a)
      q[a] = std::ldexp(p[a] - m_center[a], -m_exponent) / m_scaled_diagonal;
    return q;
  }

  // The input-frame position of normalised position `p`; infinite where it is beyond the largest
  // double by more than the rounding of the conversion.
  Eigen::Vector3d to_input(const Eigen::Vector3d& p) const
  {
    const double largest = (std::numeric_limits<double>::max)();
    Eigen::Vector3d q;
    for(int a = 0; a < 3; ++a)
    {
      q[a] = std::ldexp(p[a] * m_scaled_diagonal, m_exponent) + m_center[a];
      if(std::isfinite(q[a]))
        continue;
      // The offset from the centre alone may overflow where the position does not (a centre near
      // one end of the range), and a point at the end of the range may come back a few units in
      // the last place beyond it: halves are added, and such a point is the largest double.
      const double half = std::ldexp(p[a] * m_scaled_diagonal, m_exponent - 1) + 0.5 * m_center[a];
      q[a] = 2. * half;
      if(!std::isfinite(q[a]) && std::abs(half) <= 0.5 * largest * (1. + 8. * std::numeric_limits<double>::epsilon()))
        q[a] = std::copysign(largest, half);
    }
    return q;
  }

  // Lengths (radii, displacements) between the two frames, exact where diagonal() is not.
  double to_normalized_length(double length) const
  {
    return std::ldexp(length, -m_exponent) / m_scaled_diagonal;
  }
  double to_input_length(double length) const { return std::ldexp(length * m_scaled_diagonal, m_exponent); }

private:
  std::vector<Eigen::Vector3d> m_points;
  Eigen::Vector3d m_center = Eigen::Vector3d::Zero();
  int m_exponent = 0;
  double m_scaled_diagonal = 0.; // diagonal / 2^m_exponent
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_NORMALIZED_FRAME_H
