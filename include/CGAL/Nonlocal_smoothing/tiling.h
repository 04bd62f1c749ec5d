// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_TILING_H
#define CGAL_NONLOCAL_SMOOTHING_TILING_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {

/*!
  \ingroup PkgNonlocalSmoothingRef

  Spatial tiles for smoothing a cloud in parts (`CGAL::nonlocal_position_smooth_point_set_in_tiles()`,
  the tool's `--tile-points`): a kd-split of space at medians, each cell (a tile's *core*) holding
  at most `tile_points` points, and a *halo*: the points within `halo` (along each axis) of a core are read
  with it, so that the core's points see their neighbourhoods whole.

  The split is made on a sample of the cloud: every `sample_stride(n)`-th point, in input order, so
  that a program that streams the cloud and one that holds it find the same tiles. A cell is split at
  the median sample point along the axis whose cut has the fewest sample points within the halo width
  (the widest axis without a halo or on a tie); a point equal to the split value goes to the upper
  side, so every point has exactly one tile, wherever it lies (also outside the sample's bounding box).
*/
class Tiling
{
public:
  /// A point: x, y, z.
  typedef std::array<double, 3> Point;

  /// The stride of the sample of `n` points: every point up to 2^20 points, then 2^20 points at most.
  static std::size_t sample_stride(std::size_t n)
  {
    const std::size_t most = std::size_t(1) << 20;
    return n <= most ? 1 : (n + most - 1) / most;
  }

  /// A single tile holding everything.
  Tiling() { m_nodes.push_back(Node()); m_tiles = 1; }

  /// Splits the cloud whose sample is `sample` (each sample point standing for `stride` points of the
  /// cloud) until every tile holds at most `tile_points` points; `halo` is the width of the halos.
  /// \pre `tile_points >= 1`, `halo >= 0`.
  Tiling(std::vector<Point> sample, std::size_t stride, std::size_t tile_points, double halo)
    : m_halo(halo)
  {
    if(tile_points == 0 || stride == 0)
      throw std::invalid_argument("Tiling: tile_points and the sample stride must be positive");
    if(!(halo >= 0.) || !std::isfinite(halo))
      throw std::invalid_argument("Tiling: the halo width must be non-negative and finite");
    // The number of sample points a tile may hold.
    const std::size_t most = (std::max<std::size_t>)(1, tile_points / stride);
    split(sample.begin(), sample.end(), most);
  }

  /// The number of tiles.
  std::size_t size() const { return m_tiles; }

  /// The width of the halos.
  double halo() const { return m_halo; }

  /// The tile whose core holds `p`.
  std::size_t tile_of(const Point& p) const
  {
    std::size_t node = 0;
    while(m_nodes[node].axis >= 0)
      node = p[m_nodes[node].axis] < m_nodes[node].split ? m_nodes[node].lower : m_nodes[node].upper;
    return m_nodes[node].tile;
  }

  /// Calls `f(t)` for every tile `t` whose core or halo holds `p`, in increasing order of `t`:
  /// the tiles whose core, widened by the halo width along every axis, contains `p`.
  template <typename Function>
  void for_each_tile_reaching(const Point& p, Function f) const
  {
    visit(0, p, f);
  }

  /// Whether the core or the halo of tile `t` holds `p`.
  bool reaches(std::size_t t, const Point& p) const
  {
    bool found = false;
    for_each_tile_reaching(p, [&](std::size_t u) { found = found || u == t; });
    return found;
  }

private:
  struct Node
  {
    int axis = -1;           // -1 for a leaf
    double split = 0.;
    std::size_t lower = 0, upper = 0;
    std::size_t tile = 0;    // the leaf's tile
  };

  typedef std::vector<Point>::iterator Iterator;

  std::size_t split(Iterator begin, Iterator end, std::size_t most)
  {
    const std::size_t node = m_nodes.size();
    m_nodes.push_back(Node());
    const std::size_t count = std::size_t(end - begin);
    int axis = -1;
    double split_value = 0.;
    Iterator middle = begin;
    if(count > most)
    {
      Point lo, hi;
      lo.fill(std::numeric_limits<double>::infinity());
      hi.fill(-std::numeric_limits<double>::infinity());
      for(Iterator it = begin; it != end; ++it)
        for(int a = 0; a < 3; ++a)
        {
          lo[a] = (std::min)(lo[a], (*it)[a]);
          hi[a] = (std::max)(hi[a], (*it)[a]);
        }
      // Of the three median splits, the one that puts the fewest points within the halo width of
      // the cut (each of them is read twice): a cut along a dense sheet of the surface would put the
      // whole sheet in both halos. Without a halo, or on a tie, the widest axis.
      Iterator median = begin + std::ptrdiff_t(count / 2);
      std::size_t fewest = count + 1;
      for(int a = 0; a < 3; ++a)
      {
        if(!(hi[a] > lo[a]))
          continue;
        std::nth_element(begin, median, end, [a](const Point& p, const Point& q) { return p[a] < q[a]; });
        const double value = (*median)[a];
        std::size_t near = 0;
        if(m_halo > 0.)
          for(Iterator it = begin; it != end; ++it)
            near += std::abs((*it)[a] - value) < m_halo;
        if(near < fewest || (near == fewest && hi[a] - lo[a] > hi[axis] - lo[axis]))
        {
          fewest = near;
          axis = a;
          split_value = value;
        }
      }
      if(axis >= 0) // else all sample points are equal
        middle = std::partition(begin, end, [axis, split_value](const Point& p) { return p[axis] < split_value; });
      // A median equal to the lowest value (many equal coordinates) splits nothing below it: the
      // cell is a tile, however many points it has.
      if(axis >= 0 && (middle == begin || middle == end))
        axis = -1;
    }
    if(axis < 0)
    {
      m_nodes[node].tile = m_tiles++;
      return node;
    }
    const std::size_t lower = split(begin, middle, most);
    const std::size_t upper = split(middle, end, most);
    m_nodes[node].axis = axis;
    m_nodes[node].split = split_value;
    m_nodes[node].lower = lower;
    m_nodes[node].upper = upper;
    return node;
  }

  template <typename Function>
  void visit(std::size_t node, const Point& p, Function& f) const
  {
    const Node& n = m_nodes[node];
    if(n.axis < 0)
    {
      f(n.tile);
      return;
    }
    // The lower cell is x < split, the upper one x >= split; widened by the halo: x < split + halo
    // and x >= split - halo.
    if(p[n.axis] < n.split + m_halo)
      visit(n.lower, p, f);
    if(p[n.axis] >= n.split - m_halo)
      visit(n.upper, p, f);
  }

  std::vector<Node> m_nodes;
  std::size_t m_tiles = 0;
  double m_halo = 0.;
};

} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_TILING_H
