// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_SIMILAR_PATCH_SEARCH_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_SIMILAR_PATCH_SEARCH_H

#include <CGAL/Nonlocal_smoothing/internal/cache_owner.h>
#include <CGAL/Nonlocal_smoothing/internal/patches.h>

#include <CGAL/Dimension.h>
#include <CGAL/Euclidean_distance.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits.h>
#include <CGAL/Splitters.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Squared Euclidean distance between two descriptors, summed in a fixed order so that the tree
// search and a brute-force scan agree to the last bit.
template <std::size_t D>
double squared_descriptor_distance(const std::array<double, D>& a, const std::array<double, D>& b)
{
  double s = 0.;
  for(std::size_t d = 0; d < D; ++d)
    s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}

// All patches j with ||v_i - v_j|| < theta (strict, as the paper), found with a CGAL KD-tree in
// descriptor space and a fuzzy-sphere range query instead of the paper's O(N^2) scan.
//
// Results are *search positions*: the rank of a patch in the tree's leaf order (`index_of()` maps
// back). A query reports leaves in storage order, so per-patch data laid out by search position
// is read nearly sequentially by the update loop instead of at random: on 50k points this is the
// difference between a memory-bound and a compute-bound update.
// Without a cap, queries come in blocks of `block_size` consecutive search positions (patches of
// neighbouring leaves, hence of nearby descriptors): the block's middle descriptor c gets one range
// query of radius theta + s, s being the largest distance from c of the block's descriptors within
// theta / 2 of it, and each of those descriptors keeps the superset's points within theta of it.
// The triangle inequality makes that set exact, and the tree reports its points in leaf order
// whatever the query, so the result is the direct query's, in the same order; only the work
// differs: one range query per block, and a scan of a contiguous copy of the superset per query,
// instead of one tree traversal per query (a quarter of the paper variant's time before). A
// descriptor farther than theta / 2 from c gets its own range query.
// With a cap, only the `cap` nearest in descriptor space are kept: they are found by a k-nearest
// query (then filtered by theta) rather than by capping the range query, so that the cost per point
// stays bounded when the similar sets grow with the density of the cloud.
//
// Identical descriptors (identical patches: an exact lattice, a plane sampled on a grid) are one
// point of the tree: CGAL's KD-tree cannot split a cell of identical points and peels them off one
// level at a time, a tree as deep as the copies are many, built in quadratic time (10 s for 20k
// copies) and recursed through by the build and the searches until the stack overflows (at ~200k
// copies on an 8 MB stack, sooner on a worker thread). Each tree point stands for a group of patches, in increasing
// index, with consecutive search positions; a query expands the groups it reports. Without identical
// descriptors every group is one patch and the tree, the positions and the results are those of a
// tree built over the patches themselves.
template <std::size_t D>
class Similar_patch_search
{
public:
  typedef std::array<double, D> Descriptor;

  // Reusable per-thread buffers, the superset of the thread's last block included (tagged with the
  // search that filled it: a fresh id per object, so that a new search never reads a stale block).
  struct Scratch
  {
    std::vector<std::pair<double, Index> > found; // (squared distance, group)
    std::uint64_t owner = 0;
    std::size_t block = std::size_t(-1);
    Descriptor centre = {};
    double spread = -1.;                          // queries within it of the centre use the superset
    std::vector<Index> groups;                    // the superset, in leaf order
    std::array<std::vector<double>, D> coordinates; // its descriptors, one array per coordinate
    std::vector<double> squared_distances;
  };

private:
  struct Entry
  {
    Descriptor coordinates;
    Index group;
  };
  struct Construct_iterator
  {
    typedef const double* result_type;
    const double* operator()(const Entry& e) const { return e.coordinates.data(); }
    const double* operator()(const Entry& e, int) const { return e.coordinates.data() + D; }
  };
  typedef CGAL::Search_traits<double, Entry, const double*, Construct_iterator, CGAL::Dimension_tag<int(D)> > Traits;
  typedef CGAL::Kd_tree<Traits> Tree;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, CGAL::Euclidean_distance<Traits>,
                                             CGAL::Sliding_midpoint<Traits>, Tree> Knn;

  // The KD-tree copies and assigns its output iterator, which a lambda cannot be.
  struct Collector
  {
    const Similar_patch_search* search;
    const Descriptor* query;
    std::vector<std::pair<double, Index> >* out;
    void operator()(const Entry& e) const
    {
      const double d2 = squared_descriptor_distance(*query, e.coordinates);
      if(d2 < search->m_squared_theta)
        out->emplace_back(d2, e.group);
    }
  };

  struct Superset_collector
  {
    Scratch* scratch;
    void operator()(const Entry& e) const
    {
      scratch->groups.push_back(e.group);
      for(std::size_t d = 0; d < D; ++d)
        scratch->coordinates[d].push_back(e.coordinates[d]);
    }
  };

  // Groups are bitwise-identical descriptors: the order on bit patterns is total, so a NaN
  // coordinate cannot break the sort's strict weak ordering.
  static int bitwise_compare(const Descriptor& a, const Descriptor& b)
  {
    return std::memcmp(a.data(), b.data(), sizeof(Descriptor));
  }

public:
  Similar_patch_search(const std::vector<Descriptor>& descriptors, double theta, unsigned int block_size = 32)
    : m_descriptors(descriptors), m_theta(theta), m_squared_theta(theta * theta),
      m_block_size((std::max)(block_size, 1u)), m_id(next_cache_owner_id())
  {
    const std::size_t n = descriptors.size();
    // Groups of identical descriptors, numbered in the order of their first patch.
    std::vector<Index> sorted = iota_indices(n);
    std::sort(sorted.begin(), sorted.end(), [&](Index a, Index b)
    {
      const int c = bitwise_compare(descriptors[a], descriptors[b]);
      return c < 0 || (c == 0 && a < b);
    });
    std::vector<Index> leader(n); // per patch, the first patch with its descriptor
    for(std::size_t s = 0; s < n; ++s)
      leader[sorted[s]] = (s > 0 && bitwise_compare(descriptors[sorted[s]], descriptors[sorted[s - 1]]) == 0)
                          ? leader[sorted[s - 1]] : sorted[s];
    std::vector<Index> group_of(n);
    std::vector<Entry> entries;
    for(std::size_t i = 0; i < n; ++i)
    {
      if(leader[i] == i)
      {
        group_of[i] = Index(entries.size());
        entries.push_back(Entry{ descriptors[i], Index(entries.size()) });
      }
      else
        group_of[i] = group_of[leader[i]];
    }
    const std::size_t groups = entries.size();
    // Members of each group in increasing index (counting sort).
    std::vector<Index> member_start(groups + 1, 0);
    for(std::size_t i = 0; i < n; ++i)
      ++member_start[group_of[i] + 1];
    for(std::size_t g = 0; g < groups; ++g)
      member_start[g + 1] += member_start[g];
    std::vector<Index> members(n);
    {
      std::vector<Index> next(member_start.begin(), member_start.end() - 1);
      for(std::size_t i = 0; i < n; ++i)
        members[next[group_of[i]]++] = Index(i);
    }

    m_tree.insert(entries.begin(), entries.end());
    m_tree.build(); // reorders its points by leaf
    m_group_first.resize(groups);
    m_group_size.resize(groups);
    m_order.reserve(n);
    for(const Entry& e : m_tree)
    {
      m_group_first[e.group] = Index(m_order.size());
      m_group_size[e.group] = member_start[e.group + 1] - member_start[e.group];
      m_order.insert(m_order.end(), members.begin() + member_start[e.group],
                     members.begin() + member_start[e.group + 1]);
    }
    m_position.resize(n);
    for(std::size_t p = 0; p < m_order.size(); ++p)
      m_position[m_order[p]] = Index(p);
  }

  std::size_t size() const { return m_order.size(); }
  Index index_of(Index position) const { return m_order[position]; }
  Index position_of(Index index) const { return m_position[index]; }
  const std::vector<Index>& order() const { return m_order; }

  // Search positions of the patches similar to patch `i` (i itself included).
  void find(std::size_t i, std::size_t cap, std::vector<Index>& out, Scratch& scratch) const
  {
    out.clear();
    std::vector<std::pair<double, Index> >& found = scratch.found;
    found.clear();
    const Descriptor& v = m_descriptors[i];
    if(cap > 0)
    {
      // The `cap` nearest groups hold at least `cap` patches, the `cap` nearest among them.
      const Knn knn(m_tree, Entry{ v, Index(0) }, unsigned(cap), 0., true, CGAL::Euclidean_distance<Traits>(), true);
      std::size_t count = 0;
      for(const auto& hit : knn)
      {
        const double d2 = squared_descriptor_distance(v, hit.first.coordinates);
        if(d2 < m_squared_theta)
        {
          found.emplace_back(d2, hit.first.group);
          count += m_group_size[hit.first.group];
        }
      }
      Index partial = Index(-1), partial_size = 0; // the farthest kept group, if kept in part
      if(count > cap)
      {
        // Only with identical descriptors: the nearest groups, ties by search position so that the
        // result does not depend on the tree's order among equal distances; the farthest kept group
        // gives its first patches, and patch i if it is one of them.
        std::sort(found.begin(), found.end(),
                  [this](const std::pair<double, Index>& a, const std::pair<double, Index>& b)
                  { return a.first < b.first || (a.first == b.first && m_group_first[a.second] < m_group_first[b.second]); });
        std::size_t kept = 0, g = 0;
        while(kept < cap)
          kept += m_group_size[found[g++].second];
        partial = found[g - 1].second;
        partial_size = Index(m_group_size[partial] - (kept - cap));
        found.resize(g);
      }
      std::sort(found.begin(), found.end(),
                [this](const std::pair<double, Index>& a, const std::pair<double, Index>& b)
                { return m_group_first[a.second] < m_group_first[b.second]; });
      expand(found, partial, partial_size, m_position[i], out);
    }
    else
    {
      const std::size_t block = m_position[i] / m_block_size;
      if(scratch.owner != m_id || scratch.block != block)
        fill_block(scratch, block);
      if(std::sqrt(squared_descriptor_distance(scratch.centre, v)) <= scratch.spread)
        select_from_superset(v, scratch);
      else
      {
        // The fuzzy sphere reports points at distance <= theta; the strict test is redone exactly.
        Sphere sphere(Entry{ v, Index(0) }, m_theta, 0.);
        m_tree.search(boost::make_function_output_iterator(Collector{ this, &v, &found }), sphere);
      }
      expand(found, Index(-1), 0, m_position[i], out);
    }
  }

private:
  // The superset of the block of search positions [block * m_block_size, ...): every point within
  // theta + spread of the centre, with a margin for the rounding of the distances.
  void fill_block(Scratch& scratch, std::size_t block) const
  {
    const std::size_t first = block * m_block_size;
    const std::size_t last = (std::min)(first + m_block_size, m_order.size());
    scratch.owner = m_id;
    scratch.block = block;
    scratch.centre = m_descriptors[m_order[first + (last - first) / 2]];
    scratch.spread = 0.;
    for(std::size_t p = first; p < last; ++p)
    {
      const double d = std::sqrt(squared_descriptor_distance(scratch.centre, m_descriptors[m_order[p]]));
      if(d <= 0.5 * m_theta)
        scratch.spread = (std::max)(scratch.spread, d);
    }
    scratch.groups.clear();
    for(std::size_t d = 0; d < D; ++d)
      scratch.coordinates[d].clear();
    Sphere sphere(Entry{ scratch.centre, Index(0) }, (m_theta + scratch.spread) * (1. + 1e-9), 0.);
    m_tree.search(boost::make_function_output_iterator(Superset_collector{ &scratch }), sphere);
  }

  // The superset's groups within theta of v, in the superset's (leaf) order, with the same strict
  // test as the direct query. The distances first, in a loop the compiler can vectorise.
  void select_from_superset(const Descriptor& v, Scratch& scratch) const
  {
    const std::size_t m = scratch.groups.size();
    scratch.squared_distances.assign(m, 0.);
    double* s = scratch.squared_distances.data();
    for(std::size_t d = 0; d < D; ++d)
    {
      const double* x = scratch.coordinates[d].data();
      const double c = v[d];
      for(std::size_t j = 0; j < m; ++j)
        s[j] += (c - x[j]) * (c - x[j]);
    }
    // Branch-free compaction: about half of the superset passes, a branch would mispredict.
    std::vector<std::pair<double, Index> >& found = scratch.found;
    found.resize(m);
    std::size_t kept = 0;
    for(std::size_t j = 0; j < m; ++j)
    {
      found[kept] = std::make_pair(s[j], scratch.groups[j]);
      kept += s[j] < m_squared_theta ? 1 : 0;
    }
    found.resize(kept);
  }

  // The search positions of the groups in `found`, in its order. Group `partial` gives only its
  // first `partial_size` patches, but always the query's own position `self` if `self` is in it, so
  // that a patch is similar to itself as without a cap.
  void expand(const std::vector<std::pair<double, Index> >& found, Index partial, Index partial_size, Index self, std::vector<Index>& out) const
  {
    std::size_t count = 0;
    for(const auto& f : found)
      count += f.second == partial ? partial_size : m_group_size[f.second];
    out.reserve(count);
    for(const auto& f : found)
    {
      const Index first = m_group_first[f.second];
      if(f.second != partial)
      {
        for(Index p = first; p < first + m_group_size[f.second]; ++p)
          out.push_back(p);
        continue;
      }
      const bool self_cut = self >= first + partial_size && self < first + m_group_size[f.second];
      for(Index p = first; p < first + partial_size - (self_cut ? 1 : 0); ++p)
        out.push_back(p);
      if(self_cut)
        out.push_back(self);
    }
  }

private:
  const std::vector<Descriptor>& m_descriptors;
  double m_theta;
  double m_squared_theta;
  unsigned int m_block_size;
  std::uint64_t m_id;
  Tree m_tree;
  std::vector<Index> m_order;       // search position -> patch index
  std::vector<Index> m_position;    // patch index -> search position
  std::vector<Index> m_group_first; // group -> search position of its first patch
  std::vector<Index> m_group_size;  // group -> number of patches
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_SIMILAR_PATCH_SEARCH_H
