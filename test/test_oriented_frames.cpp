// PCA frames and their MST orientation: a plane's frame, a right-handed basis, and spheres whose
// normals are randomly flipped come out all pointing outwards (one component per sphere).
#include <CGAL/Nonlocal_smoothing/internal/improved/oriented_frames.h>
#include <CGAL/Nonlocal_smoothing/internal/common/patches.h>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

static std::vector<Eigen::Vector3d> fibonacci_sphere(std::size_t n, const Eigen::Vector3d& c, double r)
{
  std::vector<Eigen::Vector3d> p;
  const double golden = M_PI * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < n; ++i)
  {
    const double z = 1. - 2. * (double(i) + 0.5) / double(n);
    const double s = std::sqrt(1. - z * z);
    p.push_back(c + r * Eigen::Vector3d(s * std::cos(golden * double(i)), s * std::sin(golden * double(i)), z));
  }
  return p;
}

int main()
{
  // A 7x7 grid in a tilted plane: the normal is the plane's, the basis orthonormal and right-handed.
  {
    const Eigen::Vector3d n = Eigen::Vector3d(1., 2., 2.) / 3.;
    const Eigen::Vector3d a = Eigen::Vector3d(2., -1., 0.).normalized(), b = n.cross(a);
    std::vector<Eigen::Vector3d> p;
    std::vector<NL::Index> row;
    for(int i = -3; i <= 3; ++i)
      for(int j = -3; j <= 3; ++j)
      {
        row.push_back(NL::Index(p.size()));
        p.push_back(Eigen::Vector3d(1., 1., 1.) + double(i) * a + 0.5 * double(j) * b);
      }
    const NL::Oriented_frame f = NL::pca_frame(p, row.data(), row.data() + row.size());
    NL_CHECK_NEAR(std::abs(f.normal.dot(n)), 1., 1e-12);
    NL_CHECK_NEAR(std::abs(f.tangent1.dot(a)), 1., 1e-12); // the larger spread is along a
    NL_CHECK_NEAR(f.tangent1.norm(), 1., 1e-12);
    NL_CHECK_NEAR(f.tangent2().norm(), 1., 1e-12);
    NL_CHECK_NEAR(f.normal.cross(f.tangent1).dot(f.tangent2()), 1., 1e-12);
    NL_CHECK((f.mean - Eigen::Vector3d(1., 1., 1.)).norm() < 1e-12);
  }

  // Two spheres far apart, frames flipped at random: after propagation every normal points away
  // from its sphere's centre, and the two spheres are two components.
  {
    const Eigen::Vector3d c1(0., 0., 0.), c2(10., 0., 0.);
    std::vector<Eigen::Vector3d> p = fibonacci_sphere(600, c1, 1.);
    const std::vector<Eigen::Vector3d> q = fibonacci_sphere(400, c2, 0.5);
    p.insert(p.end(), q.begin(), q.end());
    const NL::Patches patches = NL::compute_patches<CGAL::Sequential_tag>(p, 12, 0.);
    std::vector<NL::Oriented_frame> frames = NL::compute_pca_frames<CGAL::Sequential_tag>(p, patches);
    std::mt19937 rng(7);
    std::size_t flipped = 0;
    for(NL::Oriented_frame& f : frames)
      if(rng() & 1u) { NL::flip(f); ++flipped; }
    NL_CHECK(flipped > 300); // the test starts from inconsistent signs
    const std::size_t components = NL::mst_orient_frames(p, patches, frames, 10);
    NL_CHECK(components == 2);
    std::size_t outwards = 0;
    for(std::size_t i = 0; i < p.size(); ++i)
    {
      const Eigen::Vector3d c = i < 600 ? c1 : c2;
      if(frames[i].normal.dot(p[i] - c) > 0.)
        ++outwards;
      NL_CHECK_NEAR(frames[i].normal.cross(frames[i].tangent1).dot(frames[i].tangent2()), 1., 1e-9);
    }
    NL_CHECK(outwards == p.size());

    // The Riemannian graph against the plain construction: one sorted, repeat-free vector per
    // point holding the first graph_k other patch members and the points naming it. The graph
    // visits each of those neighbours once.
    for(unsigned int graph_k : {1u, 4u, 10u, 11u})
    {
      std::vector<std::vector<NL::Index> > plain(p.size());
      for(std::size_t i = 0; i < p.size(); ++i)
      {
        unsigned int taken = 0;
        for(const NL::Index* it = patches.begin(i); it != patches.end(i) && taken < graph_k; ++it)
          if(*it != NL::Index(i))
          {
            plain[i].push_back(*it);
            plain[*it].push_back(NL::Index(i));
            ++taken;
          }
      }
      for(std::vector<NL::Index>& a : plain)
      {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
      }
      for(int parallel = 0; parallel < 2; ++parallel)
      {
        const NL::Riemannian_graph g = parallel ? NL::riemannian_graph<CGAL::Parallel_if_available_tag>(patches, graph_k)
                                                : NL::riemannian_graph<CGAL::Sequential_tag>(patches, graph_k);
        bool same = g.offsets.size() == p.size() + 1 && g.offsets.back() == g.incoming.size();
        std::vector<NL::Index> buffer;
        for(std::size_t i = 0; same && i < p.size(); ++i)
        {
          std::vector<NL::Index> visited;
          NL::for_each_graph_neighbor(patches, g, i, buffer, [&](NL::Index j) { visited.push_back(j); });
          std::sort(visited.begin(), visited.end());
          same = visited == plain[i];
        }
        NL_CHECK(same);
      }
    }

    // A stop during the orientation: it ends at the unit that returned false.
    std::size_t units = 0;
    auto stop_at_100 = [&units]() { return ++units <= 100; };
    NL::mst_orient_frames(p, patches, frames, 10, stop_at_100);
    NL_CHECK(units == 101);
  }
  return nonlocal_test_result();
}
