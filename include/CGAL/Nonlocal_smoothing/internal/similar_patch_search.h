// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_SIMILAR_PATCH_SEARCH_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_SIMILAR_PATCH_SEARCH_H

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
// With a cap, only the `cap` nearest in descriptor space are kept: they are found by a k-nearest
// query (then filtered by theta) rather than by capping the range query, so that the cost per point
// stays bounded when the similar sets grow with the density of the cloud.
template <std::size_t D>
class Similar_patch_search
{
public:
  typedef std::array<double, D> Descriptor;
  typedef std::vector<std::pair<double, Index> > Scratch; // reusable per-thread buffer

private:
  struct Entry
  {
    Descriptor coordinates;
    Index index;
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
    Scratch* out;
    void operator()(const Entry& e) const
    {
      const double d2 = squared_descriptor_distance(*query, e.coordinates);
      if(d2 < search->m_squared_theta)
        out->emplace_back(d2, search->m_position[e.index]);
    }
  };

public:
  Similar_patch_search(const std::vector<Descriptor>& descriptors, double theta)
    : m_descriptors(descriptors), m_theta(theta), m_squared_theta(theta * theta)
  {
    std::vector<Entry> entries(descriptors.size());
    for(std::size_t i = 0; i < descriptors.size(); ++i)
      entries[i] = Entry{ descriptors[i], Index(i) };
    m_tree.insert(entries.begin(), entries.end());
    m_tree.build(); // reorders its points by leaf
    m_order.reserve(descriptors.size());
    for(const Entry& e : m_tree)
      m_order.push_back(e.index);
    m_position.resize(descriptors.size());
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
    scratch.clear();
    const Descriptor& v = m_descriptors[i];
    if(cap > 0)
    {
      const Knn knn(m_tree, Entry{ v, Index(i) }, unsigned(cap), 0., true, CGAL::Euclidean_distance<Traits>(), true);
      for(const auto& hit : knn)
      {
        const double d2 = squared_descriptor_distance(v, hit.first.coordinates);
        if(d2 < m_squared_theta)
          scratch.emplace_back(d2, m_position[hit.first.index]);
      }
      std::sort(scratch.begin(), scratch.end(),
                [](const std::pair<double, Index>& a, const std::pair<double, Index>& b)
                { return a.second < b.second; });
    }
    else
    {
      // The fuzzy sphere reports points at distance <= theta; the strict test is redone exactly.
      Sphere sphere(Entry{ v, Index(i) }, m_theta, 0.);
      m_tree.search(boost::make_function_output_iterator(Collector{ this, &v, &scratch }), sphere);
    }
    out.reserve(scratch.size());
    for(const auto& s : scratch)
      out.push_back(s.second);
  }

private:
  const std::vector<Descriptor>& m_descriptors;
  double m_theta;
  double m_squared_theta;
  Tree m_tree;
  std::vector<Index> m_order;    // search position -> patch index
  std::vector<Index> m_position; // patch index -> search position
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_SIMILAR_PATCH_SEARCH_H
