// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_HEIGHT_RING_DESCRIPTOR_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_HEIGHT_RING_DESCRIPTOR_H

#include <CGAL/Nonlocal_smoothing/internal/improved/compact_patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/freed_memory.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/height_fits.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>
#include <CGAL/Nonlocal_smoothing/internal/improved/ring_count_histogram.h>

#include <CGAL/for_each.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// Ring layout of the descriptor: ring r holds the neighbours with rho / r0 in [edge_r, edge_{r+1})
// (the last ring is unbounded), rho the tangential distance from the central point and r0 a
// cloud-wide radius (the median patch radius), so that all descriptors sample the same scale.
// Per ring: the mean height and the magnitudes of the first `harmonics` angular Fourier
// coefficients of the heights (2 |mean(h e^{i q phi})|), which do not depend on the rotation of the
// tangent axes about the normal. The central point is left out: its own noise must not decide
// which patches look like it.
struct Height_ring_layout
{
  static constexpr std::size_t rings = 4;
  static constexpr std::size_t harmonics = 2;
  static constexpr std::size_t dimension = rings * (1 + harmonics);
  std::array<double, rings> edges = {{0., 0.35, 0.6, 0.8}};
};

typedef std::array<double, Height_ring_layout::dimension> Height_ring_descriptor;

// The number of points in each ring of a descriptor: what the noise normalisation of
// `normal_noise_estimation.h` needs to know about each component (a harmonic's two coefficients
// share the ring's points, so half the count is behind each).
typedef std::array<std::uint32_t, Height_ring_layout::rings> Ring_counts;

// Descriptor of patch `centre`, and in `counts` the number of points of each ring.
inline Height_ring_descriptor height_ring_descriptor(const std::vector<Eigen::Vector3d>& points,
                                                     const Index* begin, const Index* end, Index centre,
                                                     const Oriented_frame& f, double r0,
                                                     const Height_ring_layout& layout,
                                                     Ring_counts& counts)
{
  constexpr std::size_t R = Height_ring_layout::rings, H = Height_ring_layout::harmonics;
  std::array<double, R> sum_h{}, cnt{};
  std::array<std::array<double, H>, R> re{}, im{};
  const Eigen::Vector3d& p = points[centre];
  const Eigen::Vector3d tangent2 = f.tangent2();
  for(const Index* it = begin; it != end; ++it)
  {
    if(*it == centre)
      continue;
    const Eigen::Vector3d d = points[*it] - p;
    const double u = d.dot(f.tangent1), v = d.dot(tangent2);
    const double h = (points[*it] - f.mean).dot(f.normal);
    const double tangential = std::sqrt(u * u + v * v);
    const double rho = tangential / r0;
    std::size_t r = 0;
    while(r + 1 < R && rho >= layout.edges[r + 1])
      ++r;
    sum_h[r] += h;
    cnt[r] += 1.;
    // e^{i q phi} as the q-th power of (u + i v) / |(u, v)|, without the angle: an atan2 and a
    // sincos per harmonic were 9% of the default call's time. A point over the centre (no
    // direction) counts as phi = 0.
    const double c1 = tangential > 0. ? u / tangential : 1., s1 = tangential > 0. ? v / tangential : 0.;
    double c = c1, s = s1;
    for(std::size_t q = 0; q < H; ++q)
    {
      re[r][q] += h * c;
      im[r][q] += h * s;
      const double next = c * c1 - s * s1;
      s = s * c1 + c * s1;
      c = next;
    }
  }
  Height_ring_descriptor d{};
  std::size_t k = 0;
  for(std::size_t r = 0; r < R; ++r)
  {
    const double c = (std::max)(cnt[r], 1.);
    counts[r] = std::uint32_t(cnt[r]);
    d[k++] = sum_h[r] / c;
    for(std::size_t q = 0; q < H; ++q)
    {
      d[k++] = 2. * std::sqrt(re[r][q] * re[r][q] + im[r][q] * im[r][q]) / c;
    }
  }
  return d;
}

// The descriptor of patch i and its ring counts, for the loops below.
template <typename PatchRows>
struct Height_ring_descriptor_task
{
  const std::vector<Eigen::Vector3d>& points;
  const PatchRows& patches;
  const std::vector<Oriented_frame>& frames;
  double r0;
  const Height_ring_layout& layout;
  Ring_count_histogram<Height_ring_layout::rings>& counts;

  Height_ring_descriptor operator()(Index i) const
  {
    static thread_local std::vector<Index> buffer;
    const Patch_row row = patches.row(i, buffer);
    Ring_counts c;
    const Height_ring_descriptor d =
      height_ring_descriptor(points, row.begin(), row.end(), i, frames[i], r0, layout, c);
    counts.add(c);
    return d;
  }
};

// The descriptor of every patch, and its ring counts added to `counts` (whose maximum count must
// be at least the patches' stride); one unit of progress per point; false if `advance` stopped it.
template <typename ConcurrencyTag, typename PatchRows, typename Advance>
bool compute_height_ring_descriptors(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                                     const std::vector<Oriented_frame>& frames, double r0, Advance& advance,
                                     std::vector<Height_ring_descriptor>& descriptors,
                                     Ring_count_histogram<Height_ring_layout::rings>& counts,
                                     const Height_ring_layout& layout = Height_ring_layout())
{
  descriptors.resize(points.size());
  const Height_ring_descriptor_task<PatchRows> task{points, patches, frames, r0, layout, counts};
  return for_each_point<ConcurrencyTag>(points.size(), patches.visit_order, advance,
                                        [&](Index i) { descriptors[i] = task(i); });
}

// The same, the descriptors being the last stage that reads the rows: each block of rows is freed
// once its descriptors are computed, and all rows at the end (see
// `for_each_point_releasing_rows()`), so that the descriptors and the rows never coexist in full.
// The descriptors are written by rank, in the visit order, into memory not written before, whose
// pages become resident block by block as the rows' pages are returned; they are put in index
// order once the rows are gone.
template <typename ConcurrencyTag, typename Advance>
bool compute_height_ring_descriptors_releasing_rows(const std::vector<Eigen::Vector3d>& points,
                                                    Compact_patches& patches,
                                                    const std::vector<Oriented_frame>& frames, double r0,
                                                    Advance& advance,
                                                    std::vector<Height_ring_descriptor>& descriptors,
                                                    Ring_count_histogram<Height_ring_layout::rings>& counts,
                                                    const Height_ring_layout& layout = Height_ring_layout())
{
  const std::size_t n = points.size();
  const std::vector<Index>& visit_order = patches.visit_order;
  CGAL_precondition(visit_order.size() == n);
  std::unique_ptr<Height_ring_descriptor[]> by_rank(new Height_ring_descriptor[n]); // not initialised
  const Height_ring_descriptor_task<Compact_patches> task{points, patches, frames, r0, layout, counts};
  if(!for_each_point_releasing_rows<ConcurrencyTag>(patches, advance,
                                                    [&](Index i) { by_rank[patches.rank[i]] = task(i); }))
    return false;
  descriptors.resize(n);
  for(std::size_t r = 0; r < n; ++r)
    descriptors[visit_order[r]] = by_rank[r];
  by_rank.reset();
  return_freed_memory();
  return true;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_HEIGHT_RING_DESCRIPTOR_H
