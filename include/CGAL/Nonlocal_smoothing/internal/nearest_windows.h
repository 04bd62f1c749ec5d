// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_NEAREST_WINDOWS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_NEAREST_WINDOWS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/patches.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The k nearest points of every point, at a fraction of the cost of one KD-tree query per point:
// the update's peer window (5K points) queried point by point was half of the improved variant's
// time, most of it in the tree's k-nearest traversal and in sorting the reported neighbours.
//
// The points are taken in blocks of `block_size` consecutive points of the patches' visit order
// (a Hilbert order, which keeps a block within a small region). One range query, every point within
// R of the block's middle point L, serves the whole block:
//  - a point i at distance d from L whose k-th nearest point among the superset is at distance r
//    with r + d < R has every point within r of it within R of L, hence in the superset, so the
//    k nearest points chosen in the superset are its k nearest points in the cloud; a point that
//    fails the test is queried on its own (k-nearest query);
//  - R is an estimate of the window radius (L's patch radius times 1.25 sqrt(k / K), the ratio on a
//    surface), plus twice the block's spread around L (at most a quarter of that estimate), grown
//    until L's own window passes the test;
//  - a known window radius r_j bounds every other window's: the k points within r_j of j are within
//    r_j + |p_i - p_j| of i, so only the superset points within that distance of i are candidates
//    (j: the leader, or the last point of the block served by the thread; the bound only saves
//    work and does not change the window).
//
// A window lists i's patch first (as the patch row has it: the update leaves the own patch out),
// then the other points in the order of the block's superset, not by distance to i: the rows
// depend on the block only, not on which thread visits which part of it, so sequential and
// parallel runs stay bitwise equal; and no sort is needed. Ties at the k-th distance are resolved
// in the same order.
//
// Each thread keeps the superset of its last block in thread-local storage, tagged with the object
// that filled it (a fresh id per object), so that objects never share a stale superset.
class Nearest_windows
{
public:
  Nearest_windows(const Neighbor_index& index, const std::vector<Eigen::Vector3d>& points,
                  const Patches& patches, unsigned int k, unsigned int block_size = 32)
    : m_index(index), m_points(points), m_patches(patches),
      m_k((unsigned int)((std::min<std::size_t>)(k, points.size()))), m_block_size((std::max)(block_size, 1u)),
      m_radius_factor(1.25 * std::sqrt(double(m_k) / double((std::max<std::size_t>)(patches.stride, 1)))),
      m_id(next_id())
  {
    CGAL_precondition(patches.visit_order.size() == points.size());
  }

  unsigned int size() const { return m_k; }

  // The point at `rank` in the visit order.
  Index point_at(std::size_t rank) const { return m_patches.visit_order[rank]; }

  // Writes the window of the point at `rank` in the visit order into `row` (room for size()
  // entries); returns its size. A point the block's superset cannot serve is queried on its own.
  Index query(std::size_t rank, Index* row) const
  {
    const Index i = point_at(rank);
    Cache& c = cache();
    const std::size_t block = rank / m_block_size;
    if(c.owner != m_id || c.block != block)
      fill(c, block);
    if(c.leader_radius > 0.)
    {
      // The tighter of the two bounds on i's window radius, from the leader's window and from the
      // last window of this block that this thread chose.
      double bound = c.leader_radius + (m_points[i] - m_points[c.leader]).norm();
      if(c.last_radius > 0.)
        bound = (std::min)(bound, c.last_radius + (m_points[i] - m_points[c.last]).norm());
      double kth = 0.;
      Index size = 0;
      if(select(c, i, bound, row, &size, &kth))
      {
        c.last = i;
        c.last_radius = kth;
        return size;
      }
    }
    // On its own: the nearest points, rearranged with the patch first like the others.
    c.row.resize(m_k);
    const Index m = m_index.query(i, m_k, 0., c.row.data());
    std::size_t w = mark_patch(c, i, row);
    for(Index j = 0; j < m && w < m_k; ++j)
      if(!c.in_patch[c.row[j]])
        row[w++] = c.row[j];
    unmark_patch(c, i);
    return Index(w);
  }

private:
  struct Cache
  {
    std::uint64_t owner = 0;
    std::size_t block = 0;
    Index leader = 0;
    std::vector<Index> superset;
    double radius = 0.;        // every point within it of the leader is in the superset
    double leader_radius = 0.; // the leader's k-th nearest distance (0: unknown)
    Index last = 0;            // the last point served from the superset, and its window radius
    double last_radius = 0.;
    std::vector<double> distances;
    std::vector<std::pair<double, Index> > candidates;
    std::vector<Index> row;
    std::vector<unsigned char> in_patch; // one flag per point, all cleared between windows
  };

  static Cache& cache()
  {
    static thread_local Cache c;
    return c;
  }

  static std::uint64_t next_id()
  {
    static std::atomic<std::uint64_t> counter(0);
    return ++counter;
  }

  void fill(Cache& c, std::size_t block) const
  {
    const std::vector<Index>& order = m_patches.visit_order;
    const std::size_t first = block * m_block_size;
    const std::size_t last = (std::min)(first + m_block_size, order.size());
    if(c.owner != m_id)
      c.in_patch.assign(m_points.size(), 0);
    c.owner = m_id;
    c.block = block;
    c.leader = order[(first + last) / 2];
    const Eigen::Vector3d& p = m_points[c.leader];
    double spread = 0., patch_radius = 0.;
    for(std::size_t j = first; j < last; ++j)
      spread = (std::max)(spread, (m_points[order[j]] - p).norm());
    for(const Index* it = m_patches.begin(c.leader); it != m_patches.end(c.leader); ++it)
      patch_radius = (std::max)(patch_radius, (m_points[*it] - p).norm());
    // A block that leaves the surface and comes back (the Hilbert curve's jumps) would make the
    // superset as large as the block's spread: the block's far points query on their own instead.
    const double window_radius = m_radius_factor * patch_radius;
    c.radius = window_radius + 2. * (std::min)(spread, 0.25 * window_radius);
    c.leader_radius = 0.;
    c.last_radius = 0.;
    c.row.resize(m_k);
    for(int round = 0; round < 4 && c.radius > 0.; ++round, c.radius *= 1.5)
    {
      m_index.ball(c.leader, c.radius, c.superset);
      double kth = 0.;
      Index size = 0;
      if(select(c, c.leader, c.radius, c.row.data(), &size, &kth))
      {
        c.leader_radius = kth;
        return;
      }
    }
  }

  // Writes i's patch to the front of `row` and flags its points; returns its size.
  std::size_t mark_patch(Cache& c, Index i, Index* row) const
  {
    std::size_t w = 0;
    for(const Index* it = m_patches.begin(i); it != m_patches.end(i) && w < m_k; ++it)
    {
      row[w++] = *it;
      c.in_patch[*it] = 1;
    }
    return w;
  }

  void unmark_patch(Cache& c, Index i) const
  {
    for(const Index* it = m_patches.begin(i); it != m_patches.end(i); ++it)
      c.in_patch[*it] = 0;
  }

  // The window of i chosen in the block's superset among the points within `bound` of i, its size
  // (k, less if ties at the patch's radius left patch points out of the k nearest) in `size`, and
  // in `kth` the distance of its k-th nearest point; false (and `row` unspecified) when the
  // superset may miss some of i's nearest points.
  bool select(Cache& c, Index i, double bound, Index* row, Index* size, double* kth) const
  {
    const Eigen::Vector3d& p = m_points[i];
    const double d = (p - m_points[c.leader]).norm();
    // The margins cover the rounding of the distances of the triangle inequalities.
    const double bound2 = bound * bound * (1. + 1e-9);
    c.candidates.clear();
    for(Index q : c.superset)
    {
      const double x = (m_points[q] - p).squaredNorm();
      if(x <= bound2)
        c.candidates.emplace_back(x, q);
    }
    if(c.candidates.size() < m_k)
      return false;
    c.distances.resize(c.candidates.size());
    for(std::size_t j = 0; j < c.candidates.size(); ++j)
      c.distances[j] = c.candidates[j].first;
    std::nth_element(c.distances.begin(), c.distances.begin() + std::ptrdiff_t(m_k - 1), c.distances.end());
    const double t = c.distances[m_k - 1];
    const bool whole_cloud = c.superset.size() == m_points.size();
    if(!whole_cloud && !(std::sqrt(t) + d < c.radius * (1. - 1e-9)))
      return false;
    std::size_t below = 0;
    for(const auto& x : c.candidates)
      below += x.first < t ? 1 : 0;
    // The own patch first (the update skips it as a prefix), then the other chosen points.
    std::size_t w = mark_patch(c, i, row);
    std::size_t ties = m_k - below;
    for(const auto& x : c.candidates)
    {
      if(w == m_k)
        break;
      if((x.first < t || (x.first == t && ties > 0 && ties--)) && !c.in_patch[x.second])
        row[w++] = x.second;
    }
    unmark_patch(c, i);
    *size = Index(w);
    if(kth != nullptr)
      *kth = std::sqrt(t);
    return true;
  }

  const Neighbor_index& m_index;
  const std::vector<Eigen::Vector3d>& m_points;
  const Patches& m_patches;
  const unsigned int m_k;
  const unsigned int m_block_size;
  const double m_radius_factor;
  const std::uint64_t m_id;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_NEAREST_WINDOWS_H
