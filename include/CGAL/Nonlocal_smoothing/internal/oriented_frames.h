// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_ORIENTED_FRAMES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_ORIENTED_FRAMES_H

#include <CGAL/Nonlocal_smoothing/internal/patches.h>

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
// `mst_orient_frames()` makes consistent over the cloud.
struct Oriented_frame
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d tangent1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d tangent2 = Eigen::Vector3d::UnitY();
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
  f.tangent2 = f.normal.cross(f.tangent1).normalized();
  return f;
}

template <typename ConcurrencyTag>
std::vector<Oriented_frame> compute_pca_frames(const std::vector<Eigen::Vector3d>& points, const Patches& patches)
{
  std::vector<Oriented_frame> frames(points.size());
  const std::vector<Index> ids = iota_indices(points.size());
  CGAL::for_each<ConcurrencyTag>(ids, [&](Index i) -> bool
  {
    frames[i] = pca_frame(points, patches.begin(i), patches.end(i));
    return true;
  });
  return frames;
}

inline void flip(Oriented_frame& f)
{
  f.normal = -f.normal;
  f.tangent2 = -f.tangent2; // stays right-handed
}

// Hoppe-style consistent orientation of the frames' normals from positions only (the rule of
// `CGAL::mst_orient_normals()`, but on our own index-based graph so that the points are not
// reordered): the Riemannian graph joins each point to the first `graph_k` other members of its
// patch (symmetrised), with edge weight 1 - |n_i . n_j|; a minimum spanning tree grown by Prim's
// algorithm from one seed per connected component orients each normal like its tree parent. The
// seed is the point farthest from the centroid, its normal pointing away from the centroid
// (outwards on a closed surface). Ties are broken by index, so the result is deterministic.
// Returns the number of connected components.
inline std::size_t mst_orient_frames(const std::vector<Eigen::Vector3d>& points, const Patches& patches,
                                     std::vector<Oriented_frame>& frames, unsigned int graph_k = 10)
{
  const std::size_t n = points.size();
  std::vector<std::vector<Index> > adjacency(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    unsigned int taken = 0;
    for(const Index* it = patches.begin(i); it != patches.end(i) && taken < graph_k; ++it)
    {
      if(*it == Index(i))
        continue;
      adjacency[i].push_back(*it);
      adjacency[*it].push_back(Index(i));
      ++taken;
    }
  }
  for(std::vector<Index>& a : adjacency)
  {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }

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
      if(v != parent && frames[v].normal.dot(frames[parent].normal) < 0.)
        flip(frames[v]);
      for(Index w : adjacency[v])
        if(!done[w])
          heap.push(Item(1. - std::abs(frames[v].normal.dot(frames[w].normal)), std::make_pair(w, v)));
    }
  }
  return components;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_ORIENTED_FRAMES_H
