// Stage 5: the paper's position update p_new = mean_i + F_i^T mean_j S_fj F_j (p_j - mean_j),
// checked on hand-computable cases.
#include <CGAL/Nonlocal_smoothing/internal/paper/canonical_mean_update.h>
#include "test_support.h"

#include <Eigen/Geometry>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;
typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Matrix;

int main()
{
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  Matrix x(3, 60);
  for(int c = 0; c < 60; ++c)
    x.col(c) = Eigen::Vector3d(2. * g(rng), g(rng), 0.2 * g(rng) + 0.05 * g(rng) * g(rng));
  x = x.colwise() - x.rowwise().mean();
  const Eigen::Vector3d mean_a(1., 2., 3.), mean_b(-4., 0.5, 7.);

  // Patch b: a rotated and reflected copy of patch a, elsewhere in space.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0., 1., 1.).normalized()).toRotationMatrix();
  Matrix y = x;
  for(Eigen::Index c = 0; c < y.cols(); ++c)
    y.col(c) = rot * NL::apply_flip(5, x.col(c));
  std::vector<NL::Canonical_patch> cp = { NL::make_canonical_patch(mean_a, x), NL::make_canonical_patch(mean_b, y) };

  // T_i = {i}: the point does not move (F^T F = I and its own best flip is the identity).
  const Eigen::Vector3d self = NL::canonical_mean_update(0, { 0 }, cp);
  NL_CHECK((self - (mean_a + x.col(0))).norm() < 1e-12);

  // T_i = {a, b} with b an aligned copy of a: the central points agree in canonical space, so the
  // point still does not move; from b's side too.
  const Eigen::Vector3d both = NL::canonical_mean_update(0, { 0, 1 }, cp);
  NL_CHECK((both - (mean_a + x.col(0))).norm() < 1e-9);
  const Eigen::Vector3d from_b = NL::canonical_mean_update(1, { 0, 1 }, cp);
  NL_CHECK((from_b - (mean_b + y.col(0))).norm() < 1e-9);

  // A copy whose central point is another point of the patch: the update is the midpoint, in
  // canonical coordinates, of the two central points, mapped back (computed by hand here).
  Matrix z = x;
  std::swap(z(0, 0), z(0, 1)); std::swap(z(1, 0), z(1, 1)); std::swap(z(2, 0), z(2, 1));
  cp.push_back(NL::make_canonical_patch(mean_b, z));
  const Eigen::Vector3d mid = NL::canonical_mean_update(0, { 0, 2 }, cp);
  const NL::Canonical_patch& a = cp[0];
  const NL::Canonical_patch& c = cp[2];
  const Eigen::Vector3d expected = mean_a + a.frame.transpose() *
    (0.5 * (a.centre + NL::apply_flip(NL::best_flip(a, c), c.centre)));
  NL_CHECK((mid - expected).norm() < 1e-12);
  // z has the same covariance as x (same points, reordered): same frame, no flip, so the expected
  // position is the mean of points 0 and 1 of the patch around a's mean.
  NL_CHECK((mid - (mean_a + 0.5 * (x.col(0) + x.col(1)))).norm() < 1e-9);
  return nonlocal_test_result();
}
