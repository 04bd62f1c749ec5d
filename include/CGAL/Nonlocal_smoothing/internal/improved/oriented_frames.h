// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_ORIENTED_FRAMES_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_ORIENTED_FRAMES_H

#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>
#include <CGAL/Nonlocal_smoothing/internal/common/point_loop.h>

#include <CGAL/assertions.h>
#include <CGAL/for_each.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <boost/heap/d_ary_heap.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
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

// The Riemannian graph of `mst_orient_frames()`: each point joined to the first `graph_k` other
// members of its patch, symmetrised. Those out-edges are read from the patch rows, where they are
// stored already; the graph holds only the edges pointing at a point that it does not point back
// at (j names i, i does not name j), in compressed rows: on a surface about 3 indices per point
// where a symmetrised copy took 14 (with its offsets, 64 bytes per point at the orientation's
// peak). `for_each_graph_neighbor()` visits a point's neighbours, each once.
struct Riemannian_graph
{
  unsigned int graph_k = 0;
  std::vector<std::size_t> offsets; // row i of `incoming` is [offsets[i], offsets[i + 1])
  std::vector<Index> incoming;      // the points naming i that i does not name
};

// `visit(j, c)` for the first `graph_k` members j of patch i other than i, c = 0, 1, ...
template <typename PatchRows, typename Visit>
void for_each_graph_edge(const PatchRows& patches, std::size_t i, unsigned int graph_k,
                         std::vector<Index>& buffer, const Visit& visit)
{
  unsigned int taken = 0;
  const Patch_row row = patches.leading(i, std::size_t(graph_k) + 1, buffer);
  for(const Index* it = row.begin(); it != row.end() && taken < graph_k; ++it)
    if(*it != Index(i))
      visit(*it, taken++);
}

// `visit(j)` for every neighbour j of i in `graph` (built by `riemannian_graph()` from `patches`):
// its out-edges, then its incoming edges that are not mutual.
template <typename PatchRows, typename Visit>
void for_each_graph_neighbor(const PatchRows& patches, const Riemannian_graph& graph, std::size_t i,
                             std::vector<Index>& buffer, const Visit& visit)
{
  for_each_graph_edge(patches, i, graph.graph_k, buffer, [&](Index j, unsigned int) { visit(j); });
  for(std::size_t e = graph.offsets[i]; e < graph.offsets[i + 1]; ++e)
    visit(graph.incoming[e]);
}

// `graph_k` is at most 16 (one bit per out-edge below).
template <typename ConcurrencyTag, typename PatchRows>
Riemannian_graph riemannian_graph(const PatchRows& patches, unsigned int graph_k)
{
  CGAL_precondition(graph_k <= 16);
  const std::size_t n = patches.size();
  No_progress always;
  // Bit c of mutual[i]: the c-th out-edge (i, j) of i is one of j's out-edges too, so that j
  // reaches i by its own row.
  std::vector<std::uint16_t> mutual(n, 0);
  for_each_point<ConcurrencyTag>(n, always, [&](Index i)
  {
    static thread_local std::vector<Index> own, other;
    for_each_graph_edge(patches, i, graph_k, own, [&](Index j, unsigned int c)
    {
      bool found = false;
      for_each_graph_edge(patches, j, graph_k, other, [&](Index l, unsigned int) { found = found || l == i; });
      if(found)
        mutual[i] = std::uint16_t(mutual[i] | (1u << c));
    });
  });
  // The incoming rows by a counting sort (sequential: a scatter). offsets[j] first counts the
  // edges into j, then, summed, is the end of row j; each edge written moves it down by one, so that
  // it ends at the start of row j.
  Riemannian_graph g;
  g.graph_k = graph_k;
  g.offsets.assign(n + 1, 0);
  std::vector<Index> buffer; // the rows are read sequentially
  for(std::size_t i = 0; i < n; ++i)
    for_each_graph_edge(patches, i, graph_k, buffer, [&](Index j, unsigned int c)
    {
      if(!((mutual[i] >> c) & 1u))
        ++g.offsets[j];
    });
  for(std::size_t i = 1; i <= n; ++i)
    g.offsets[i] += g.offsets[i - 1];
  g.incoming.resize(g.offsets[n]);
  for(std::size_t i = 0; i < n; ++i)
    for_each_graph_edge(patches, i, graph_k, buffer, [&](Index j, unsigned int c)
    {
      if(!((mutual[i] >> c) & 1u))
        g.incoming[--g.offsets[j]] = Index(i);
    });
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

  // Seeds in order of decreasing distance to the centroid (ties: smaller index first); the
  // distances are computed in the comparison rather than stored (8 bytes per point at the stage's
  // peak), by the same expression, so the order is that of stored distances.
  // (std::sort with the index as the tie-break: the order of std::stable_sort, without its
  // buffer of n indices.)
  std::vector<Index> order(n);
  for(std::size_t i = 0; i < n; ++i)
    order[i] = Index(i);
  std::sort(order.begin(), order.end(), [&](Index a, Index b)
  {
    const double da = (points[a] - centroid).squaredNorm(), db = (points[b] - centroid).squaredNorm();
    return da > db || (da == db && a < b);
  });

  // Prim's frontier holds each vertex once, with its lightest edge to the tree so far (weight, then
  // parent, smallest first) lowered as lighter ones appear: the vertices leave it in the order, and
  // with the parents, in which a queue of every edge met (the textbook lazy version) would first
  // yield them, but the frontier of a surface is far smaller than the edges met (the lazy queue was
  // the largest array of the iteration, up to 20 edges of 16 bytes per point).
  typedef std::pair<double, std::pair<Index, Index> > Item; // (weight, (vertex, parent))
  typedef boost::heap::d_ary_heap<Item, boost::heap::arity<4>, boost::heap::mutable_<true>,
                                  boost::heap::compare<std::greater<Item> > > Frontier;
  Frontier frontier;
  std::vector<Frontier::handle_type> in_frontier(n);
  enum State : char { UNSEEN, IN_FRONTIER, DONE };
  std::vector<char> state(n, UNSEEN);
  std::size_t components = 0;
  std::vector<Index> buffer;
  for(Index seed : order)
  {
    if(state[seed] == DONE)
      continue;
    ++components;
    if(frames[seed].normal.dot(points[seed] - centroid) < 0.)
      flip(frames[seed]);
    in_frontier[seed] = frontier.push(Item(0., std::make_pair(seed, seed)));
    state[seed] = IN_FRONTIER;
    while(!frontier.empty())
    {
      const Item top = frontier.top();
      frontier.pop();
      const Index v = top.second.first, parent = top.second.second;
      state[v] = DONE;
      if(!advance())
        return components;
      if(v != parent && frames[v].normal.dot(frames[parent].normal) < 0.)
        flip(frames[v]);
      // The frontier keeps each vertex's least item, and items are totally ordered: the order in
      // which the neighbours are visited does not change the tree.
      for_each_graph_neighbor(patches, adjacency, v, buffer, [&](Index w)
      {
        if(state[w] == DONE)
          return;
        const Item edge(1. - std::abs(frames[v].normal.dot(frames[w].normal)), std::make_pair(w, v));
        if(state[w] == UNSEEN)
        {
          in_frontier[w] = frontier.push(edge);
          state[w] = IN_FRONTIER;
        }
        else if(edge < *in_frontier[w])
          frontier.update(in_frontier[w], edge);
      });
    }
  }
  return components;
}

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_IMPROVED_ORIENTED_FRAMES_H
