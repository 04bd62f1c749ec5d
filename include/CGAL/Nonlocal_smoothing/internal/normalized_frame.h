// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_NORMALIZED_FRAME_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_NORMALIZED_FRAME_H

#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The frame in which the similarity threshold is defined: bounding-box centre at the origin, unit
// bounding-box diagonal (the paper's data is normalised this way). Working in it also keeps large
// coordinate offsets from eating the precision of the patch statistics.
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
    m_center = 0.5 * (lo + hi);
    m_diagonal = (hi - lo).norm();
    if(m_points.empty())
      m_diagonal = 0.;
    if(!m_points.empty() && !(m_diagonal > 0.))
      throw std::invalid_argument("nonlocal_position_smooth_point_set: all points are identical");
    for(Eigen::Vector3d& q : m_points)
      q = to_normalized(q);
  }

  double diagonal() const { return m_diagonal; }
  const Eigen::Vector3d& center() const { return m_center; }

  // The input in the normalised frame, in input order.
  const std::vector<Eigen::Vector3d>& points() const { return m_points; }

  Eigen::Vector3d to_normalized(const Eigen::Vector3d& p) const { return (p - m_center) / m_diagonal; }
  Eigen::Vector3d to_input(const Eigen::Vector3d& p) const { return p * m_diagonal + m_center; }

private:
  std::vector<Eigen::Vector3d> m_points;
  Eigen::Vector3d m_center = Eigen::Vector3d::Zero();
  double m_diagonal = 0.;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_NORMALIZED_FRAME_H
