// Stage 4: canonical frames and the paper's 8-flip octant test. The fast sigma (stored signed axes,
// 64 dot products) equals a literal flip-split-PCA per pair; a patch and a rotated, reflected copy
// are aligned back onto each other; degenerate patches give finite frames; the float screening of
// best_flip stays within its error bound and picks the double test's flip; its AVX2 form (run where
// the processor has AVX2) computes the same sigma and makes the same decisions.
#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_alignment.h>
#include <CGAL/Nonlocal_smoothing/internal/paper/flip_screening_avx2.h>
#include "test_support.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;
typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Matrix;

static Matrix random_patch(std::mt19937& rng, int k)
{
  std::normal_distribution<double> g;
  Matrix m(3, k);
  for(int c = 0; c < k; ++c)
    m.col(c) = Eigen::Vector3d(3. * g(rng), 1.5 * g(rng), 0.3 * g(rng) + 0.1 * g(rng) * g(rng));
  return m.colwise() - m.rowwise().mean();
}

static NL::Canonical_patch canonical(const Matrix& centred)
{
  return NL::make_canonical_patch(Eigen::Vector3d::Zero(), centred);
}

// Literal Eq. (match_patch_by_eight): flip the candidate's canonical patch, split both into octants,
// PCA (centred) each octant with >= 3 points, sum min(|a - b|, |a + b|) over octants valid in both.
static void literal_sigma(const Matrix& query_canonical, const Matrix& candidate_canonical, double sigma[8])
{
  auto octant_axis = [](const Matrix& pts, int q, Eigen::Vector3d& axis) -> bool
  {
    std::vector<Eigen::Vector3d> sel;
    for(Eigen::Index c = 0; c < pts.cols(); ++c)
      if(NL::octant_of(pts.col(c)) == q)
        sel.push_back(pts.col(c));
    if(sel.size() < 3)
      return false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for(const auto& p : sel) mean += p;
    mean /= double(sel.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(const auto& p : sel) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    axis = es.eigenvectors().col(2);
    return true;
  };
  for(int f = 0; f < 8; ++f)
  {
    Matrix flipped = candidate_canonical;
    for(Eigen::Index c = 0; c < flipped.cols(); ++c)
      flipped.col(c) = NL::apply_flip(f, flipped.col(c));
    double s = 0.;
    for(int q = 0; q < 8; ++q)
    {
      Eigen::Vector3d a, b;
      if(octant_axis(flipped, q, a) && octant_axis(query_canonical, q, b))
        s += (std::min)((a - b).norm(), (a + b).norm());
    }
    sigma[f] = s;
  }
}

int main()
{
  std::mt19937 rng(7);

  // Frame: rows are unit eigenvectors, eigenvalues decreasing, each with positive skew.
  const Matrix p = random_patch(rng, 80);
  const NL::Canonical_patch cp = canonical(p);
  NL_CHECK((cp.frame * cp.frame.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  const Matrix can = cp.frame * p;
  const Eigen::Vector3d var = can.rowwise().squaredNorm();
  NL_CHECK(var(0) >= var(1) && var(1) >= var(2));
  for(int r = 0; r < 3; ++r)
    NL_CHECK(can.row(r).array().cube().sum() > 0.);
  // The signs are intrinsic: a rotated copy gets the rotated frame.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(2.2, Eigen::Vector3d(3., -1., 1.).normalized()).toRotationMatrix();
  const NL::Canonical_patch rotated = canonical(rot * p);
  NL_CHECK((rotated.frame * rot - cp.frame).norm() < 1e-9);
  NL_CHECK((cp.centre - can.col(0)).norm() < 1e-12);

  // Fast sigma == literal sigma, on random pairs (including sparse octants with < 3 points).
  for(int t = 0; t < 50; ++t)
  {
    const Matrix a = random_patch(rng, 10 + t), b = random_patch(rng, 60 - t);
    const NL::Canonical_patch ca = canonical(a), cb = canonical(b);
    double fast[8], literal[8];
    NL::flip_offsets(ca, cb, fast);
    literal_sigma(ca.frame * a, cb.frame * b, literal);
    for(int f = 0; f < 8; ++f)
      NL_CHECK_NEAR(fast[f], literal[f], 1e-12);
    // sigma is symmetric in the pair (each flip is an involution).
    double back[8];
    NL::flip_offsets(cb, ca, back);
    for(int f = 0; f < 8; ++f)
      NL_CHECK_NEAR(back[f], fast[f], 1e-12);
  }

  // A copy rotated and reflected in space lands on the same canonical central point after the flip
  // the octant test picks: all 8 sign patterns are recovered.
  for(int f = 0; f < 8; ++f)
  {
    const Matrix x = random_patch(rng, 120);
    const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.3 + f, Eigen::Vector3d(1., 2., 3.).normalized()).toRotationMatrix();
    Matrix y = x;
    for(Eigen::Index c = 0; c < y.cols(); ++c)
      y.col(c) = rotation * NL::apply_flip(f, x.col(c));
    const NL::Canonical_patch cx = canonical(x), cy = canonical(y);
    double sigma[8];
    NL::flip_offsets(cx, cy, sigma);
    const int best = NL::best_flip(cx, cy);
    NL_CHECK(sigma[best] < 1e-9);
    NL_CHECK((NL::apply_flip(best, cy.centre) - cx.centre).norm() < 1e-9);
  }

  // Degenerate patches: coincident, collinear, planar: finite frames, no valid-octant NaN.
  Matrix zero = Matrix::Zero(3, 20), line(3, 20), plane(3, 20);
  for(int c = 0; c < 20; ++c)
  {
    line.col(c) = (c - 9.5) * Eigen::Vector3d(1., -1., 2.);
    plane.col(c) = Eigen::Vector3d(c % 5 - 2., c / 5 - 1.5, 0.);
  }
  for(const Matrix* m : { &zero, &line, &plane })
  {
    const NL::Canonical_patch d = canonical(*m);
    NL_CHECK(d.frame.allFinite() && d.centre.allFinite());
    for(int q = 0; q < 8; ++q)
      for(int c = 0; c < 3; ++c)
        NL_CHECK(std::isfinite(d.axes[c][q]));
    const int f = NL::best_flip(d, cp);
    NL_CHECK(f >= 0 && f < 8);
  }
  // A NaN axis (impossible from finite points) leaves the choice to the double test.
  {
    NL::Canonical_patch broken = cp;
    broken.axes_f[1][3] = std::numeric_limits<float>::quiet_NaN();
    broken.valid_octants |= 8;
    const NL::Canonical_patch other = canonical(random_patch(rng, 90));
    NL_CHECK(NL::screened_flips(NL::Screening_query(other), cp, 1e-9) != 0xffu);
    NL_CHECK(NL::screened_flips(NL::Screening_query(broken), other, 1e-9) == 0xffu);
    NL_CHECK(NL::screened_flips(NL::Screening_query(other), broken, 1e-9) == 0xffu);
  }
  // All octants empty on one side: every flip ties at 0 and the identity wins.
  NL_CHECK(NL::best_flip(canonical(zero), canonical(zero)) == 0);
  NL_CHECK(NL::exact_best_flip(canonical(zero), canonical(zero)) == 0);

  // apply_flip by hand: flip 5 negates axes 0 and 2; -0 as a negation would give it.
  NL_CHECK(NL::apply_flip(5, Eigen::Vector3d(1., 2., 3.)) == Eigen::Vector3d(-1., 2., -3.));
  NL_CHECK(std::signbit(NL::apply_flip(1, Eigen::Vector3d(0., 0., 0.)).x()));

  // Near flips by hand: within 1.5 of the smallest (1) are 1 and 2.5, flips 0 and 3.
  const float hand[8] = { 1.f, 3.f, 2.75f, 2.5f, 9.f, 8.f, 7.f, 6.f };
  NL_CHECK(NL::screening_near_flips(hand, 1.5f) == 0x9u);
  // The bound's tiers: none for nearly parallel axes.
  NL_CHECK(NL::screening_bound(1e-5f) < 0.f && NL::screening_bound(1e-3f) > NL::screening_bound(0.5f));

  // The float screening against the double sigma on random pairs: within its bound whenever it has
  // one, identical to the portable form, and the screened best flip equals the double test's. The
  // pairs include near copies (nearly parallel axes, no bound), sparse octants, mirror images (exact
  // ties between flips) and a large tie tolerance.
  {
    std::uniform_real_distribution<double> unit(0., 1.);
    int screened = 0, total = 0, avx2_pairs = 0;
    NL::Canonical_patch previous; // the candidate of the pair before, the second of a screened two
    for(int t = 0; t < 3000; ++t)
    {
      const int k = 8 + int(unit(rng) * 100);
      const Matrix a = random_patch(rng, k);
      Matrix b;
      const int kind = t % 4;
      if(kind == 0)
        b = random_patch(rng, 8 + int(unit(rng) * 100));
      else if(kind == 1) // a near copy, rotated a little
      {
        const double angle = std::pow(10., -1. - 5. * unit(rng));
        b = Eigen::AngleAxisd(angle, Eigen::Vector3d(1., unit(rng), 2.).normalized()).toRotationMatrix() * a;
      }
      else if(kind == 2) // a mirror image
      {
        b = a;
        b.row(t % 3) *= -1.;
      }
      else // a noisy copy
      {
        std::normal_distribution<double> g(0., std::pow(10., -4. * unit(rng)));
        b = a;
        for(Eigen::Index c = 0; c < b.cols(); ++c)
          b.col(c) += Eigen::Vector3d(g(rng), g(rng), g(rng));
      }
      const NL::Canonical_patch ca = canonical(a), cb = canonical(b);
      double exact[8];
      float fast[8], portable[8];
      NL::flip_offsets(ca, cb, exact);
      const float closest = NL::screening_flip_offsets(ca, cb, fast);
      NL_CHECK(NL::screening_flip_offsets_scalar(ca, cb, portable) == closest);
      for(int f = 0; f < 8; ++f)
        NL_CHECK(fast[f] == portable[f]);
      const float bound = NL::screening_bound(closest);
      if(bound >= 0.f)
        for(int f = 0; f < 8; ++f)
          NL_CHECK(std::abs(double(fast[f]) - exact[f]) <= bound);
#ifdef CGAL_NONLOCAL_SMOOTHING_AVX2
      // The AVX2 form, where the processor has it: the same sigma and the same decisions.
      if(NL::avx2_screening_available())
      {
        float wide[8];
        NL_CHECK(NL::screening_flip_offsets_avx2(ca, cb, wide) == closest);
        for(int f = 0; f < 8; ++f)
          NL_CHECK(wide[f] == portable[f]);
        for(double tolerance : { 1e-9, 0.05 })
        {
          NL_CHECK(NL::screened_flips_avx2(ca, cb, tolerance) == NL::screened_flips(NL::Screening_query(ca), cb, tolerance));
          NL_CHECK(NL::best_flip_avx2(ca, cb, tolerance) == NL::exact_best_flip(ca, cb, tolerance));
          // Two candidates screened at once: the flips of each alone.
          const NL::Canonical_patch* const two[2] = { &cb, &previous };
          int flips[2] = { -1, -1 };
          NL::best_flips_avx2<2>(ca, two, flips, tolerance);
          NL_CHECK(flips[0] == NL::exact_best_flip(ca, cb, tolerance));
          NL_CHECK(flips[1] == NL::exact_best_flip(ca, previous, tolerance));
        }
        // ... and their sigmas to the last bit.
        const NL::Canonical_patch* const two[2] = { &previous, &cb };
        float lanes[2][8], closests[2], alone[8];
        NL::screening_flip_offsets_avx2<2>(ca, two, lanes, closests);
        NL_CHECK(closests[0] == NL::screening_flip_offsets_avx2(ca, previous, alone) && closests[1] == closest);
        for(int f = 0; f < 8; ++f)
          NL_CHECK(lanes[0][f] == alone[f] && lanes[1][f] == portable[f]);
        ++avx2_pairs;
      }
#endif
      previous = cb;
      for(double tolerance : { 1e-9, 0.05 })
      {
        NL_CHECK(NL::best_flip(ca, cb, tolerance) == NL::exact_best_flip(ca, cb, tolerance));
        const unsigned near = NL::screened_flips(NL::Screening_query(ca), cb, tolerance);
        screened += (near & (near - 1)) == 0 ? 1 : 0;
        ++total;
      }
    }
    // The screening must decide a fair share of the pairs (nearly all random ones; near copies have
    // nearly parallel axes and mirror images exact ties, both left to the double test).
    NL_CHECK(screened > total / 8);
    NL_CHECK(screened < total);
    std::printf("AVX2 screening %s (%d pairs compared)\n",
                NL::avx2_screening_available() ? "available" : "not available or not compiled", avx2_pairs);
  }
#ifdef CGAL_NONLOCAL_SMOOTHING_AVX2
  // The NaN guard of the AVX2 form.
  if(NL::avx2_screening_available())
  {
    NL::Canonical_patch broken = cp;
    broken.axes_f[1][3] = std::numeric_limits<float>::quiet_NaN();
    broken.valid_octants |= 8;
    NL_CHECK(NL::screened_flips_avx2(broken, cp, 1e-9) == 0xffu);
    NL_CHECK(NL::screened_flips_avx2(cp, broken, 1e-9) == 0xffu);
  }
#endif
  return nonlocal_test_result();
}
