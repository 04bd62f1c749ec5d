// Height fit and ring descriptor on hand-computable patches: an exact quadric is fitted exactly,
// a hand-built ring gives known ring means and harmonics, the descriptor does not depend on the
// tangent axes' rotation about the normal and changes sign with the shape (convex vs concave); the
// loop that frees the patch rows as it goes gives the plain loop's descriptors.
#include <CGAL/Nonlocal_smoothing/internal/improved/height_ring_descriptor.h>

#include "random_clouds.h"
#include "test_support.h"

#include <cmath>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// A patch over the z=0 plane: the centre at the origin, then points on circles.
static std::vector<Eigen::Vector3d> paraboloid(double kappa, double rotation)
{
  std::vector<Eigen::Vector3d> p;
  p.push_back(Eigen::Vector3d(0., 0., 0.));
  for(int r = 1; r <= 4; ++r)
    for(int a = 0; a < 9; ++a)
    {
      const double rho = 0.25 * double(r), phi = 2. * M_PI * (double(a) + 0.3 * double(r)) / 9. + rotation;
      const double u = rho * std::cos(phi), v = rho * std::sin(phi);
      p.push_back(Eigen::Vector3d(u, v, kappa * (u * u + 0.5 * v * v) + 0.2 * u * v));
    }
  return p;
}

static std::vector<NL::Index> all_rows(std::size_t n)
{
  std::vector<NL::Index> r(n);
  for(std::size_t i = 0; i < n; ++i) r[i] = NL::Index(i);
  return r;
}

static NL::Oriented_frame z_frame(const std::vector<Eigen::Vector3d>& p, double angle)
{
  NL::Oriented_frame f;
  for(const Eigen::Vector3d& q : p) f.mean += q;
  f.mean /= double(p.size());
  f.normal = Eigen::Vector3d::UnitZ();
  f.tangent1 = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.);
  return f;
}

int main()
{
  // An exact quadric in the frame's coordinates: the fit reproduces the centre height exactly.
  {
    const std::vector<Eigen::Vector3d> p = paraboloid(0.7, 0.);
    const std::vector<NL::Index> row = all_rows(p.size());
    const NL::Oriented_frame f = z_frame(p, 0.4);
    const NL::Height_fit fit = NL::fit_height(p, row.data(), row.data() + row.size(), 0, f, 1.);
    NL_CHECK_NEAR(fit.centre_height, -f.mean.z(), 1e-14);
    NL_CHECK_NEAR(fit.fitted_height(), fit.centre_height, 1e-10);
    NL_CHECK_NEAR(fit.rms_residual, 0., 1e-9);
    NL_CHECK_NEAR(fit.radius, 1., 1e-12);
    // One point raised by 0.1: the residual sum of squares is the data's, checked against a
    // brute-force least-squares solve.
    std::vector<Eigen::Vector3d> q = p;
    q[5].z() += 0.1;
    const NL::Height_fit g = NL::fit_height(q, row.data(), row.data() + row.size(), 0, f, 1.);
    Eigen::MatrixXd A(q.size(), 6);
    Eigen::VectorXd b(q.size());
    for(std::size_t k = 0; k < q.size(); ++k)
    {
      const double u = (q[k] - q[0]).dot(f.tangent1), v = (q[k] - q[0]).dot(f.tangent2());
      A.row(k) << 1., u, v, u * u, u * v, v * v;
      b[k] = (q[k] - f.mean).dot(f.normal);
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    NL_CHECK_NEAR(g.fitted_height(), x[0], 1e-9);
    NL_CHECK_NEAR(g.rms_residual, std::sqrt((A * x - b).squaredNorm() / double(q.size() - 6)), 1e-9);
  }

  // Hand-computable ring: 4 points at rho = 0.5 with heights 1, 0, 1, 0 at angles 0, 90, 180, 270
  // degrees: ring mean 0.5, first harmonic 0, second harmonic 2*|mean(h e^{2i phi})| = 1.
  {
    std::vector<Eigen::Vector3d> p;
    p.push_back(Eigen::Vector3d(0., 0., 5.)); // the centre's height must not enter the descriptor
    p.push_back(Eigen::Vector3d(0.5, 0., 1.));
    p.push_back(Eigen::Vector3d(0., 0.5, 0.));
    p.push_back(Eigen::Vector3d(-0.5, 0., 1.));
    p.push_back(Eigen::Vector3d(0., -0.5, 0.));
    const std::vector<NL::Index> row = all_rows(p.size());
    NL::Oriented_frame f;
    f.mean = Eigen::Vector3d::Zero(); // heights measured from z = 0
    NL::Ring_counts counts;
    const NL::Height_ring_layout layout;
    const NL::Height_ring_descriptor d = NL::height_ring_descriptor(p, row.data(), row.data() + row.size(), 0, f, 1., layout, counts);
    // rho = 0.5 falls in ring 1 ([0.35, 0.6)); ring 1 components are 3, 4, 5
    NL_CHECK_NEAR(d[3], 0.5, 1e-14);
    NL_CHECK_NEAR(d[4], 0., 1e-14);
    NL_CHECK_NEAR(d[5], 1., 1e-14);
    NL_CHECK(counts[0] == 0 && counts[1] == 4 && counts[2] == 0 && counts[3] == 0);
    for(std::size_t k : {0u, 1u, 2u, 6u, 7u, 8u, 9u, 10u, 11u})
      NL_CHECK_NEAR(d[k], 0., 0.);
  }

  // Rotation invariance about the normal, and sign: a concave patch negates the ring means.
  {
    const std::vector<Eigen::Vector3d> p = paraboloid(0.7, 0.);
    const std::vector<NL::Index> row = all_rows(p.size());
    const NL::Height_ring_layout layout;
    NL::Ring_counts c1, c2, c3;
    const NL::Height_ring_descriptor d1 = NL::height_ring_descriptor(p, row.data(), row.data() + row.size(), 0, z_frame(p, 0.), 1., layout, c1);
    const NL::Height_ring_descriptor d2 = NL::height_ring_descriptor(p, row.data(), row.data() + row.size(), 0, z_frame(p, 1.234), 1., layout, c2);
    for(std::size_t k = 0; k < d1.size(); ++k)
      NL_CHECK_NEAR(d1[k], d2[k], 1e-12);
    const std::vector<Eigen::Vector3d> q = paraboloid(-0.7, 0.);
    const NL::Height_ring_descriptor d3 = NL::height_ring_descriptor(q, row.data(), row.data() + row.size(), 0, z_frame(q, 0.), 1., layout, c3);
    double differ = 0.;
    for(std::size_t r = 0; r < NL::Height_ring_layout::rings; ++r)
    {
      const std::size_t k = r * (1 + NL::Height_ring_layout::harmonics);
      NL_CHECK_NEAR(d3[k], -d1[k], 1e-12);
      differ += std::abs(d3[k] - d1[k]);
    }
    NL_CHECK(differ > 0.1); // convex and concave patches are far apart, unlike singular values
  }
  // The loop that frees the rows block by block as it goes gives the descriptors and ring counts of
  // the plain loop, bit for bit, on a cloud of several blocks.
  {
    const std::vector<Eigen::Vector3d> p = random_cube_points(3 * NL::Compact_patches::block_rows + 100, 11);
    const NL::Neighbor_index index(p);
    NL::No_progress always;
    NL::Compact_patches patches;
    NL_CHECK(NL::compute_compact_patches<CGAL::Sequential_tag>(p, index, 24, 0., always, patches));
    std::vector<NL::Oriented_frame> frames(p.size());
    for(std::size_t i = 0; i < p.size(); ++i)
    {
      frames[i].mean = p[i];
      frames[i].tangent1 = Eigen::Vector3d(std::cos(0.1 * double(i % 7)), std::sin(0.1 * double(i % 7)), 0.);
    }
    std::vector<NL::Height_ring_descriptor> plain, released;
    NL::Ring_count_histogram<NL::Height_ring_layout::rings> plain_counts(24), released_counts(24);
    NL_CHECK(NL::compute_height_ring_descriptors<CGAL::Sequential_tag>(p, patches, frames, 0.05, always, plain,
                                                                       plain_counts));
    NL_CHECK(NL::compute_height_ring_descriptors_releasing_rows<CGAL::Parallel_if_available_tag>(
      p, patches, frames, 0.05, always, released, released_counts));
    NL_CHECK(plain == released);
    NL_CHECK(patches.delta_blocks.empty() && patches.sizes.empty());
    double occupied = 0.;
    for(std::size_t r = 0; r < NL::Height_ring_layout::rings; ++r)
    {
      NL_CHECK(plain_counts.median(r) == released_counts.median(r));
      occupied += plain_counts.median(r);
    }
    NL_CHECK(occupied > 0.);
  }
  return nonlocal_test_result();
}
