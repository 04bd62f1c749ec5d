// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_BLOCK_NEAREST_SEARCH_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_BLOCK_NEAREST_SEARCH_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/Nonlocal_smoothing/internal/common/bucket_select.h>
#include <CGAL/Nonlocal_smoothing/internal/common/cache_owner.h>
#include <CGAL/Nonlocal_smoothing/internal/common/indices.h>
#include <CGAL/Nonlocal_smoothing/internal/common/neighbor_index.h>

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
//    within R = r_L + 2 s of L (s: the block's spread around L, at most r_L), is the block's
//    superset;
//  - a point i at distance d from L whose k-th nearest point among the superset is at distance r
//    with r + d < R has every point within r of it within R of L, hence in the superset, so the
//    nearest points chosen in the superset are its nearest points in the cloud. That holds for
//    every point within s of L (its radius is at most r_L + d); a point that fails the test is
//    queried on its own;
//  - a known radius r_j bounds every other point's: the k points within r_j of j are within
//    r_j + |p_i - p_j| of i, so only the superset points within that distance of i are candidates
//    (j: the leader, or the last point of the block served by the thread), and those are within
//    |p_i - L| + that distance of the leader: the superset is stored in shells around the leader
//    and only the inner shells are read. By the same argument r_i >= r_j - |p_i - p_j|: the
//    candidates nearer than that are chosen without being ranked, and `bucket_select()` ranks only
//    the others. These bounds only save work and do not change the result.
// The points are listed in the order of the block's superset (by shell, in the order of the range
// query within a shell), ties at the k-th distance resolved in that order: the result depends on
// the block only, not on which thread visits which part of it, so sequential and parallel runs
// stay bitwise equal.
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

  // The nearest points of a point and their squared distances to it, in the same order.
  struct Neighbors
  {
    const std::vector<Index>& points;
    const std::vector<double>& squared_distances;
  };

  // The size() - 1 nearest points of the point at `rank` other than itself (fewer with duplicate
  // points reported in its place) with their squared distances, in thread-local storage valid until
  // the thread's next call. Every squared distance is `squared_distance()` of the two points'
  // coordinates, whichever way the point was served, so two searches (of different k) over the same
  // index give the same value for the same pair.
  Neighbors others(std::size_t rank) const
  {
    const Index i = point_at(rank);
    Cache& c = cache();
    const Neighbors result{c.selected, c.selected_distances};
    const std::size_t block = rank / m_block_size;
    if(c.owner != m_id || c.block != block)
      fill(c, block);
    if(m_k <= 1)
    {
      c.selected.clear();
      c.selected_distances.clear();
      return result;
    }
    if(c.leader_radius >= 0.)
    {
      // The k-th distance of i is within |p_i - p_j| of that of j (j: the leader, the last point).
      const double to_leader = std::sqrt(m_index.squared_distance(i, c.leader));
      double bound = c.leader_radius + to_leader, lower = c.leader_radius - to_leader;
      if(c.last_radius >= 0.)
      {
        const double to_last = std::sqrt(m_index.squared_distance(i, c.last));
        bound = (std::min)(bound, c.last_radius + to_last);
        lower = (std::max)(lower, c.last_radius - to_last);
      }
      double kth = 0.;
      if(select(c, i, bound, lower, to_leader, kth))
      {
        c.last = i;
        c.last_radius = kth;
        return result;
      }
    }
    // On its own.
    c.row.resize(m_k);
    const Index m = m_index.query(i, m_k, 0., c.row.data());
    c.selected.assign(c.row.begin() + 1, c.row.begin() + m);
    const typename Neighbor_index::Point& p = m_index.point(i);
    c.selected_distances.clear();
    for(Index q : c.selected)
    {
      const typename Neighbor_index::Point& o = m_index.point(q);
      c.selected_distances.push_back(squared_distance(o.x(), o.y(), o.z(), p.x(), p.y(), p.z()));
    }
    return result;
  }

  // The squared distance of (x, y, z) to (px, py, pz), as every result of the search computes it.
  static double squared_distance(double x, double y, double z, double px, double py, double pz)
  {
    const double dx = x - px, dy = y - py, dz = z - pz;
    return dx * dx + dy * dy + dz * dz;
  }

private:
  struct Cache
  {
    std::uint64_t owner = 0;
    std::size_t block = 0;
    Index leader = 0;
    // The superset by shells around the leader, with its coordinates.
    std::vector<Index> superset, sorted;
    std::vector<double> x, y, z;
    std::vector<unsigned char> shell_of;
    std::vector<std::size_t> shell_end, shell_next;
    double radius = 0.;         // every point within it of the leader is in the superset
    double leader_radius = -1.; // the leader's k-th nearest distance (negative: no superset)
    Index last = 0;             // the last point served from the superset, and its radius
    double last_radius = -1.;
    std::vector<Index> candidates;
    std::vector<double> candidate_distances, distances, bucket;
    std::vector<std::uint32_t> counts;
    std::vector<Index> row, selected;
    std::vector<double> selected_distances;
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
    // Up to s = r_L the larger superset costs little (each point reads only its inner shells) and
    // spares most of the queries on their own (on fandisk at 300k points, 26% of the points of
    // 120-point patches with s at most r_L / 2, 4% with s at most r_L).
    // The slack keeps the block's farthest point (d = s) inside the strict test.
    c.radius = (r + 2. * (std::min)(std::sqrt(spread2), r)) * (1. + 1e-6);
    if(!(c.radius > 0.))
      return;
    m_index.ball(c.leader, c.radius, c.superset);
    // The superset in shells of equal area around the leader (counting sort on the squared
    // distance, ball order within a shell): a point's candidates are the first shells.
    const std::size_t size = c.superset.size();
    const double radius2 = c.radius * c.radius;
    c.shell_of.resize(size);
    c.shell_end.assign(shells + 1, 0);
    for(std::size_t j = 0; j < size; ++j)
    {
      const double d2 = m_index.squared_distance(c.superset[j], c.leader);
      // Clamped before the conversion: the range query may report points on its border.
      const std::size_t s = std::size_t((std::min)(d2 / radius2 * double(shells), double(shells - 1)));
      c.shell_of[j] = (unsigned char)(s);
      ++c.shell_end[s + 1];
    }
    for(std::size_t s = 0; s < shells; ++s)
      c.shell_end[s + 1] += c.shell_end[s];
    c.x.resize(size);
    c.y.resize(size);
    c.z.resize(size);
    c.sorted.resize(size);
    std::vector<std::size_t>& next = c.shell_next;
    next.assign(c.shell_end.begin(), c.shell_end.end() - 1);
    for(std::size_t j = 0; j < size; ++j)
    {
      const std::size_t at = next[c.shell_of[j]]++;
      const Index q = c.superset[j];
      c.sorted[at] = q;
      const typename Neighbor_index::Point& p = m_index.point(q);
      c.x[at] = p.x();
      c.y[at] = p.y();
      c.z[at] = p.z();
    }
    c.superset.swap(c.sorted);
    c.leader_radius = r;
  }

  // The nearest other points of i chosen in the block's superset among the points within `bound`
  // of i (`to_leader` from the block's leader), in c.selected, and in `kth` the distance of the
  // farthest; false when the superset may miss some of i's nearest points. The k-th distance is at
  // least `lower`: the points nearer than that are chosen without being ranked.
  bool select(Cache& c, Index i, double bound, double lower, double to_leader, double& kth) const
  {
    const std::size_t wanted = m_k - 1;
    // The margins cover the rounding of the distances of the triangle inequalities.
    const double bound2 = bound * bound * (1. + 1e-9);
    const double lower2 = lower > 0. ? lower * lower * (1. - 1e-9) : 0.;
    // A superset point farther than to_leader + bound from the leader is farther than bound from i.
    const double reach = to_leader + bound;
    const double reach_shells = reach * reach * (1. + 1e-9) / (c.radius * c.radius) * double(shells);
    const std::size_t end = c.shell_end[reach_shells >= double(shells) ? shells : std::size_t(reach_shells) + 1];
    const typename Neighbor_index::Point& p = m_index.point(i);
    const double px = p.x(), py = p.y(), pz = p.z();
    // Candidates (the points within bound of i) and the band (those not nearer than lower),
    // written without branches: every point is written, and the count moves on if it qualifies.
    c.candidate_distances.resize(end);
    c.candidates.resize(end);
    c.distances.resize(end);
    const double* xs = c.x.data();
    const double* ys = c.y.data();
    const double* zs = c.z.data();
    const Index* superset = c.superset.data();
    double* candidate_distances = c.candidate_distances.data();
    Index* candidates = c.candidates.data();
    double* band = c.distances.data();
    std::size_t count = 0, in_band = 0;
    for(std::size_t j = 0; j < end; ++j)
    {
      const double x = squared_distance(xs[j], ys[j], zs[j], px, py, pz);
      const Index q = superset[j];
      const std::size_t in = std::size_t(x <= bound2) & std::size_t(q != i);
      candidate_distances[count] = x;
      candidates[count] = q;
      band[in_band] = x;
      count += in;
      in_band += in & std::size_t(x >= lower2);
    }
    if(count < wanted)
      return false;
    std::size_t sure = count - in_band;
    double band_low = lower2;
    if(sure >= wanted) // only the rounding of the bounds: rank every candidate
    {
      sure = 0;
      band_low = 0.;
      std::copy(candidate_distances, candidate_distances + count, band);
      in_band = count;
    }
    const double t = bucket_select(band, in_band, wanted - sure - 1, band_low, bound2, c.counts, c.bucket);
    kth = std::sqrt(t);
    const bool whole_cloud = c.superset.size() == m_index.size();
    if(!whole_cloud && !(kth + to_leader < c.radius * (1. - 1e-9)))
      return false;
    std::size_t below = 0, at = 0;
    for(std::size_t j = 0; j < count; ++j)
    {
      below += std::size_t(candidate_distances[j] < t);
      at += std::size_t(candidate_distances[j] == t);
    }
    c.selected.resize(wanted);
    c.selected_distances.resize(wanted);
    Index* selected = c.selected.data();
    double* selected_distances = c.selected_distances.data();
    std::size_t ties = wanted - below;
    if(ties == at) // every candidate at distance t is chosen: all those not farther
    {
      std::size_t w = 0;
      for(std::size_t j = 0; j < count && w < wanted; ++j)
      {
        selected[w] = candidates[j];
        selected_distances[w] = candidate_distances[j];
        w += std::size_t(candidate_distances[j] <= t);
      }
    }
    else // the first of the tied candidates, in the superset's order
    {
      std::size_t w = 0;
      for(std::size_t j = 0; j < count && w < wanted; ++j)
      {
        const double x = candidate_distances[j];
        if(x < t || (x == t && ties > 0 && ties--))
        {
          selected[w] = candidates[j];
          selected_distances[w++] = x;
        }
      }
    }
    CGAL_assertion(c.selected.size() == wanted);
    return true;
  }

  static constexpr std::size_t shells = 32;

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

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_BLOCK_NEAREST_SEARCH_H
