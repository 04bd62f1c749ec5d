// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_BLOCK_NEAREST_SEARCH_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_BLOCK_NEAREST_SEARCH_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/cache_owner.h>
#include <CGAL/Nonlocal_smoothing/internal/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/neighbor_index.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The k - 1 nearest other points of every point, exactly, at a fraction of the cost of one
// KD-tree k-nearest query per point (whose traversal and sort of the reported neighbours were
// half of the improved variant's time), for points taken in the blocks of `block_size`
// consecutive points of a visit order (a Hilbert order keeps a block within a small region):
//  - the block's middle point L gets a k-nearest query, of radius r_L; a range query, every point
//    within R = r_L + 2 s of L (s: the block's spread around L, at most r_L / 2), is the block's
//    superset;
//  - a point i at distance d from L whose k-th nearest point among the superset is at distance r
//    with r + d < R has every point within r of it within R of L, hence in the superset, so the
//    nearest points chosen in the superset are its nearest points in the cloud. That holds for
//    every point within s of L (its radius is at most r_L + d); a point that fails the test is
//    queried on its own;
//  - a known radius r_j bounds every other point's: the k points within r_j of j are within
//    r_j + |p_i - p_j| of i, so only the superset points within that distance of i are candidates
//    (j: the leader, or the last point of the block served by the thread; the bound only saves
//    work and does not change the result).
// The points are listed in the order of the block's superset, ties at the k-th distance resolved
// in that order: the result depends on the block only, not on which thread visits which part of
// it, so sequential and parallel runs stay bitwise equal.
//
// Each thread keeps the superset of its last block in thread-local storage, tagged with the object
// that filled it (a fresh id per object), so that objects never share a stale superset.
class Block_nearest_search
{
public:
  Block_nearest_search(const Neighbor_index& index, const std::vector<Index>& order, unsigned int k,
                       unsigned int block_size = 32)
    : m_index(index), m_order(order), m_k((unsigned int)((std::min<std::size_t>)(k, index.size()))),
      m_block_size((std::max)(block_size, 1u)), m_id(next_cache_owner_id())
  {
    CGAL_precondition(order.size() == index.size());
  }

  // k, or the number of points if smaller.
  unsigned int size() const { return m_k; }

  // The point at `rank` in the visit order.
  Index point_at(std::size_t rank) const { return m_order[rank]; }

  // The size() - 1 nearest points of the point at `rank` other than itself (fewer with duplicate
  // points reported in its place), in thread-local storage valid until the thread's next call.
  const std::vector<Index>& others(std::size_t rank) const
  {
    const Index i = point_at(rank);
    Cache& c = cache();
    const std::size_t block = rank / m_block_size;
    if(c.owner != m_id || c.block != block)
      fill(c, block);
    if(m_k <= 1)
    {
      c.selected.clear();
      return c.selected;
    }
    if(c.leader_radius >= 0.)
    {
      const double to_leader = std::sqrt(m_index.squared_distance(i, c.leader));
      double bound = c.leader_radius + to_leader;
      if(c.last_radius >= 0.)
        bound = (std::min)(bound, c.last_radius + std::sqrt(m_index.squared_distance(i, c.last)));
      double kth = 0.;
      if(select(c, i, bound, to_leader, kth))
      {
        c.last = i;
        c.last_radius = kth;
        return c.selected;
      }
    }
    // On its own.
    c.row.resize(m_k);
    const Index m = m_index.query(i, m_k, 0., c.row.data());
    c.selected.assign(c.row.begin() + 1, c.row.begin() + m);
    return c.selected;
  }

private:
  struct Cache
  {
    std::uint64_t owner = 0;
    std::size_t block = 0;
    Index leader = 0;
    std::vector<Index> superset;
    double radius = 0.;         // every point within it of the leader is in the superset
    double leader_radius = -1.; // the leader's k-th nearest distance (negative: no superset)
    Index last = 0;             // the last point served from the superset, and its radius
    double last_radius = -1.;
    std::vector<std::pair<double, Index> > candidates;
    std::vector<double> distances;
    std::vector<Index> row, selected;
  };

  static Cache& cache()
  {
    static thread_local Cache c;
    return c;
  }

  void fill(Cache& c, std::size_t block) const
  {
    const std::size_t first = block * m_block_size;
    const std::size_t last = (std::min)(first + m_block_size, m_order.size());
    c.owner = m_id;
    c.block = block;
    c.leader = m_order[(first + last) / 2];
    c.leader_radius = -1.;
    c.last_radius = -1.;
    if(m_k <= 1)
      return;
    c.row.resize(m_k);
    const Index m = m_index.query(c.leader, m_k, 0., c.row.data());
    double r2 = 0., spread2 = 0.;
    for(Index j = 0; j < m; ++j)
      r2 = (std::max)(r2, m_index.squared_distance(c.row[j], c.leader));
    for(std::size_t j = first; j < last; ++j)
      spread2 = (std::max)(spread2, m_index.squared_distance(m_order[j], c.leader));
    const double r = std::sqrt(r2);
    // A block that leaves the surface and comes back (the Hilbert curve's jumps) would make the
    // superset as large as the block's spread: its far points are queried on their own instead.
    // The slack keeps the block's farthest point (d = s) inside the strict test.
    c.radius = (r + 2. * (std::min)(std::sqrt(spread2), 0.5 * r)) * (1. + 1e-6);
    if(!(c.radius > 0.))
      return;
    m_index.ball(c.leader, c.radius, c.superset);
    c.leader_radius = r;
  }

  // The nearest other points of i chosen in the block's superset among the points within `bound`
  // of i (`to_leader` from the block's leader), in c.selected, and in `kth` the distance of the
  // farthest; false when the superset may miss some of i's nearest points.
  bool select(Cache& c, Index i, double bound, double to_leader, double& kth) const
  {
    const std::size_t wanted = m_k - 1;
    // The margins cover the rounding of the distances of the triangle inequalities.
    const double bound2 = bound * bound * (1. + 1e-9);
    c.candidates.clear();
    for(Index q : c.superset)
    {
      if(q == i)
        continue;
      const double x = m_index.squared_distance(q, i);
      if(x <= bound2)
        c.candidates.emplace_back(x, q);
    }
    if(c.candidates.size() < wanted)
      return false;
    c.distances.resize(c.candidates.size());
    for(std::size_t j = 0; j < c.candidates.size(); ++j)
      c.distances[j] = c.candidates[j].first;
    std::nth_element(c.distances.begin(), c.distances.begin() + std::ptrdiff_t(wanted - 1), c.distances.end());
    const double t = c.distances[wanted - 1];
    kth = std::sqrt(t);
    const bool whole_cloud = c.superset.size() == m_index.size();
    if(!whole_cloud && !(kth + to_leader < c.radius * (1. - 1e-9)))
      return false;
    std::size_t below = 0;
    for(const auto& x : c.candidates)
      below += x.first < t ? 1 : 0;
    std::size_t ties = wanted - below;
    c.selected.clear();
    for(const auto& x : c.candidates)
    {
      if(x.first < t || (x.first == t && ties > 0 && ties--))
        c.selected.push_back(x.second);
      if(c.selected.size() == wanted)
        break;
    }
    CGAL_assertion(c.selected.size() == wanted);
    return true;
  }

  const Neighbor_index& m_index;
  const std::vector<Index>& m_order;
  const unsigned int m_k;
  const unsigned int m_block_size;
  const std::uint64_t m_id;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_BLOCK_NEAREST_SEARCH_H
