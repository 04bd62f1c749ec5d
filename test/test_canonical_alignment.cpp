// Stage 4: canonical frames and the paper's 8-flip octant test. The fast sigma (stored signed axes,
// 64 dot products) equals a literal flip-split-PCA per pair; a patch and a rotated, reflected copy
// are aligned back onto each other; degenerate patches give finite frames.
#include <CGAL/Nonlocal_smoothing/internal/canonical_alignment.h>
#include "test_support.h"

#include <Eigen/Geometry>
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
  // All octants empty on one side: every flip ties at 0 and the identity wins.
  NL_CHECK(NL::best_flip(canonical(zero), canonical(zero)) == 0);
  return nonlocal_test_result();
}
