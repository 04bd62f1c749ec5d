// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_ORIENTED_FRAMES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_ORIENTED_FRAMES_H

#include <CGAL/Nonlocal_smoothing/internal/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/point_loop.h>

#include <CGAL/for_each.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The PCA frame of a patch: its mean, the normal (smallest-eigenvalue eigenvector) and a
// right-handed tangent basis (tangent1 = largest-eigenvalue eigenvector, tangent2 = normal x
// tangent1). Only the normal's sign matters to the height-based components; it is what
// `mst_orient_frames()` makes consistent over the cloud. tangent2 is computed, not stored (24 bytes
// per point less): every frame, the flipped and tilted ones too, has exactly this tangent2.
struct Oriented_frame
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d tangent1 = Eigen::Vector3d::UnitX();

  Eigen::Vector3d tangent2() const { return normal.cross(tangent1).normalized(); }
};

inline Oriented_frame pca_frame(const std::vector<Eigen::Vector3d>& points, const Index* begin, const Index* end)
{
  Oriented_frame f;
  const double n = double(end - begin);
  for(const Index* it = begin; it != end; ++it)
    f.mean += points[*it];
  f.mean /= n;
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for(const Index* it = begin; it != end; ++it)
  {
    const Eigen::Vector3d d = points[*it] - f.mean;
    c.noalias() += d * d.transpose();
  }
  // Eigenvalues ascending; a degenerate patch (all points equal) keeps a valid orthonormal frame.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c);
  f.normal = solver.eigenvectors().col(0).normalized();
  f.tangent1 = solver.eigenvectors().col(2).normalized();
  return f;
}

// The PCA frame of every patch, one unit of progress per point; false if `advance` stopped it.
template <typename ConcurrencyTag, typename PatchRows, typename Advance>
bool compute_pca_frames(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches, Advance& advance,
                        std::vector<Oriented_frame>& frames)
{
  frames.resize(points.size());
  return for_each_point<ConcurrencyTag>(points.size(), patches.visit_order, advance, [&](Index i)
  {
    static thread_local std::vector<Index> buffer;
    const Patch_row row = patches.row(i, buffer);
    frames[i] = pca_frame(points, row.begin(), row.end());
  });
}

template <typename ConcurrencyTag, typename PatchRows>
std::vector<Oriented_frame> compute_pca_frames(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches)
{
  std::vector<Oriented_frame> frames;
  No_progress always;
  compute_pca_frames<ConcurrencyTag>(points, patches, always, frames);
  return frames;
}

// The Riemannian graph of `mst_orient_frames()` in compressed rows: each point joined to the first
// `graph_k` other members of its patch, symmetrised, each row sorted and without repeats. Rows are
// filled in parallel from the patches and the reversed edges counted first, so that the graph
// takes two arrays (about 2 graph_k indices per point) instead of one vector per point.
struct Riemannian_graph
{
  std::vector<std::size_t> offsets; // row i is neighbors[offsets[i], offsets[i + 1])
  std::vector<Index> neighbors;

  const Index* begin(std::size_t i) const { return neighbors.data() + offsets[i]; }
  const Index* end(std::size_t i) const { return neighbors.data() + offsets[i + 1]; }
};

template <typename ConcurrencyTag, typename PatchRows>
Riemannian_graph riemannian_graph(const PatchRows& patches, unsigned int graph_k)
{
  const std::size_t n = patches.size();
  std::vector<Index> buffer; // the rows are read sequentially
  auto out_edges = [&](std::size_t i, auto&& visit)
  {
    unsigned int taken = 0;
    const Patch_row row = patches.row(i, buffer);
    for(const Index* it = row.begin(); it != row.end() && taken < graph_k; ++it)
      if(*it != Index(i))
      {
        visit(*it);
        ++taken;
      }
  };
  // Degrees: the out-edges of i plus the edges pointing at i (counted sequentially: a scatter).
  std::vector<std::size_t> degree(n + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    out_edges(i, [&](Index j) { ++degree[i]; ++degree[j]; });
  Riemannian_graph g;
  g.offsets.assign(n + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    g.offsets[i + 1] = g.offsets[i] + degree[i];
  g.neighbors.resize(g.offsets[n]);
  std::vector<std::size_t>& fill = degree; // reused as the write position of each row
  for(std::size_t i = 0; i < n; ++i)
    fill[i] = g.offsets[i];
  for(std::size_t i = 0; i < n; ++i)
    out_edges(i, [&](Index j) { g.neighbors[fill[i]++] = j; g.neighbors[fill[j]++] = Index(i); });
  // Sorted rows without repeats, compacted in place (rows only shrink).
  No_progress always;
  for_each_point<ConcurrencyTag>(n, always, [&](Index i)
  {
    Index* b = g.neighbors.data() + g.offsets[i];
    Index* e = g.neighbors.data() + g.offsets[i + 1];
    std::sort(b, e);
    fill[i] = std::size_t(std::unique(b, e) - b);
  });
  std::size_t written = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t begin = g.offsets[i];
    g.offsets[i] = written;
    std::copy(g.neighbors.begin() + begin, g.neighbors.begin() + begin + fill[i], g.neighbors.begin() + written);
    written += fill[i];
  }
  g.offsets[n] = written;
  g.neighbors.resize(written);
  g.neighbors.shrink_to_fit();
  return g;
}

inline void flip(Oriented_frame& f)
{
  f.normal = -f.normal; // tangent2 = normal x tangent1 turns with it: the frame stays right-handed
}

// Hoppe-style consistent orientation of the frames' normals from positions only (the rule of
// `CGAL::mst_orient_normals()`, but on our own index-based graph so that the points are not
// reordered): the Riemannian graph joins each point to the first `graph_k` other members of its
// patch (symmetrised), with edge weight 1 - |n_i . n_j|; a minimum spanning tree grown by Prim's
// algorithm from one seed per connected component orients each normal like its tree parent. The
// seed is the point farthest from the centroid, its normal pointing away from the centroid
// (outwards on a closed surface). Ties are broken by index, so the result is deterministic.
// Returns the number of connected components. One unit of progress per point; when `advance`
// returns false the orientation stops there (the frames are then partly oriented).
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PatchRows = Patches, typename Advance = No_progress>
std::size_t mst_orient_frames(const std::vector<Eigen::Vector3d>& points, const PatchRows& patches,
                              std::vector<Oriented_frame>& frames, unsigned int graph_k = 10,
                              Advance&& advance = Advance())
{
  const std::size_t n = points.size();
  const Riemannian_graph adjacency = riemannian_graph<ConcurrencyTag>(patches, graph_k);

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : points)
    centroid += p;
  centroid /= double(n);

  // Seeds in order of decreasing distance to the centroid (ties: smaller index first).
  std::vector<Index> order(n);
  for(std::size_t i = 0; i < n; ++i)
    order[i] = Index(i);
  std::vector<double> far(n);
  for(std::size_t i = 0; i < n; ++i)
    far[i] = (points[i] - centroid).squaredNorm();
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return far[a] > far[b]; });

  typedef std::pair<double, std::pair<Index, Index> > Item; // (weight, (vertex, parent))
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > heap;
  std::vector<char> done(n, 0);
  std::size_t components = 0;
  for(Index seed : order)
  {
    if(done[seed])
      continue;
    ++components;
    if(frames[seed].normal.dot(points[seed] - centroid) < 0.)
      flip(frames[seed]);
    heap.push(Item(0., std::make_pair(seed, seed)));
    while(!heap.empty())
    {
      const Item top = heap.top();
      heap.pop();
      const Index v = top.second.first, parent = top.second.second;
      if(done[v])
        continue;
      done[v] = 1;
      if(!advance())
        return components;
      if(v != parent && frames[v].normal.dot(frames[parent].normal) < 0.)
        flip(frames[v]);
      for(const Index* w = adjacency.begin(v); w != adjacency.end(v); ++w)
        if(!done[*w])
          heap.push(Item(1. - std::abs(frames[v].normal.dot(frames[*w].normal)), std::make_pair(*w, v)));
    }
  }
  return components;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_ORIENTED_FRAMES_H
