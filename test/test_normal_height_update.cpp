// The normal-height update against a brute-force evaluation of its formula, and its invariants:
// points on an exact quadric do not move, flipping a normal does not change the result, the own
// patch is excluded from the peers, the shrinkage drops insignificant corrections, the sheet
// weights discount peers off the point's fitted sheet, and the weights of sheet-following fits.
#include <CGAL/Nonlocal_smoothing/internal/improved/normal_height_update.h>

#include "test_support.h"

#include <cmath>
#include <tuple>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

int main()
{
  // Five points; point 0's patch is {0, 1}, its window {0, 1, 2, 3, 4}: the peers are 2, 3, 4.
  std::vector<Eigen::Vector3d> p(5, Eigen::Vector3d::Zero());
  for(std::size_t i = 0; i < 5; ++i) p[i] = Eigen::Vector3d(double(i), 0., 0.3 * double(i));
  std::vector<NL::Oriented_frame> frames(5);
  std::vector<NL::Height_fit> fits(5);
  std::vector<NL::Height_ring_descriptor> desc(5);
  const double c[5] = {0.2, 0.1, -0.3, 0.4, 0.25}, a[5] = {0.05, 0., 0.1, 0.1, 0.05};
  for(std::size_t i = 0; i < 5; ++i)
  {
    fits[i].centre_height = c[i];
    fits[i].coefficients[0] = a[i];
    desc[i].fill(0.);
    desc[i][0] = double(i);
  }
  const std::vector<NL::Index> window = {0, 1, 2, 3, 4}, patch = {0, 1};
  std::vector<NL::Index> scratch;
  NL::Normal_height_parameters par;
  par.bandwidth = 0.5;
  par.shrinkage = 2.;
  par.residual_spread = 0.1;

  // brute force
  const double D = double(NL::Height_ring_layout::dimension);
  double sw = 0., sw2 = 0., swr = 0.;
  for(int j = 2; j < 5; ++j)
  {
    const double w = std::exp(-double(j * j) / (2. * 0.5 * 2. * D));
    sw += w; sw2 += w * w; swr += w * (c[j] - a[j]);
  }
  const double m = swr / sw, var = 0.01 * sw2 / (sw * sw);
  const double target = a[0] + m * m * m / (m * m + 2. * var);
  const Eigen::Vector3d expected = p[0] + (target - c[0]) * frames[0].normal;
  NL::Normal_height_result r = NL::normal_height_update(0, p, window.data(), window.data() + 5, patch.data(),
                                                        patch.data() + 2, frames, fits, desc, par, scratch);
  NL_CHECK((r.position - expected).norm() < 1e-14);
  NL_CHECK_NEAR(r.effective_peers, sw * sw / sw2, 1e-12);

  // Peers so unlike the point that their weights' squares underflow (about 1e-162 and 1e-170):
  // no correction and no effective peer, not 0 / 0 (a NaN count) or an unshrunk mean.
  for(double far : {94.6, 97.})
  {
    std::vector<NL::Height_ring_descriptor> unlike = desc;
    for(std::size_t j = 2; j < 5; ++j)
      unlike[j][0] = far;
    const NL::Normal_height_result t = NL::normal_height_update(0, p, window.data(), window.data() + 5, patch.data(),
                                                                patch.data() + 2, frames, fits, unlike, par, scratch);
    NL_CHECK(t.effective_peers == 0.);
    NL_CHECK((t.position - (p[0] + (a[0] - c[0]) * frames[0].normal)).norm() < 1e-15);
  }

  // Sheet weights on the peers: peer j lies at height 0.3 j over point 0's plane; point 0's fitted
  // quadric is the constant 0.6 (coefficients in the frame's tangent coordinates; its fitted height
  // a_0 is then 0.6), so peer j's height over the fitted sheet is 0.3 j - 0.6 and its weight gets
  // exp(-(0.3 j - 0.6)^2 / (2 tau^2)). Peer 2 lies on the sheet (factor 1), peers 3 and 4 off it.
  {
    std::vector<NL::Height_fit> h = fits;
    h[0].coefficients[0] = 0.6;
    NL::Normal_height_parameters q = par;
    q.sheet_tau = 0.2;
    double tw = 0., tw2 = 0., twr = 0.;
    for(int j = 2; j < 5; ++j)
    {
      const double off = 0.3 * double(j) - 0.6;
      const double w = std::exp(-double(j * j) / (2. * 0.5 * 2. * D)) * std::exp(-off * off / (2. * 0.04));
      tw += w; tw2 += w * w; twr += w * (c[j] - a[j]);
    }
    const double tm = twr / tw, tvar = 0.01 * tw2 / (tw * tw);
    const double ttarget = 0.6 + tm * tm * tm / (tm * tm + 2. * tvar);
    const NL::Normal_height_result s = NL::normal_height_update(0, p, window.data(), window.data() + 5,
                                                                patch.data(), patch.data() + 2, frames, h, desc, q, scratch);
    NL_CHECK((s.position - (p[0] + (ttarget - c[0]) * frames[0].normal)).norm() < 1e-14);
    NL_CHECK_NEAR(s.effective_peers, tw * tw / tw2, 1e-12);
    NL_CHECK(s.effective_peers < r.effective_peers); // the peers off the sheet count less
    // sheet_tau = 0 is the plain update: the same correction as r's, from a_0 = 0.6.
    q.sheet_tau = 0.;
    const NL::Normal_height_result u = NL::normal_height_update(0, p, window.data(), window.data() + 5,
                                                                patch.data(), patch.data() + 2, frames, h, desc, q, scratch);
    NL_CHECK((u.position - (r.position + (0.6 - a[0]) * frames[0].normal)).norm() < 1e-15);
    NL_CHECK(u.effective_peers == r.effective_peers);
  }

  // Flipping every frame flips every height: the new position is the same.
  {
    std::vector<NL::Oriented_frame> g = frames;
    std::vector<NL::Height_fit> h = fits;
    for(std::size_t i = 0; i < 5; ++i)
    {
      NL::flip(g[i]);
      h[i].centre_height = -h[i].centre_height;
      h[i].coefficients[0] = -h[i].coefficients[0];
    }
    const NL::Normal_height_result s = NL::normal_height_update(0, p, window.data(), window.data() + 5,
                                                                patch.data(), patch.data() + 2, g, h, desc, par, scratch);
    NL_CHECK((s.position - r.position).norm() < 1e-14);
  }

  // Zero residuals everywhere (an exact quadric): the point moves to its fit, here onto itself.
  {
    std::vector<NL::Height_fit> h(5);
    for(NL::Height_fit& f : h) { f.centre_height = 0.3; f.coefficients[0] = 0.3; }
    const NL::Normal_height_result s = NL::normal_height_update(0, p, window.data(), window.data() + 5,
                                                                patch.data(), patch.data() + 2, frames, h, desc, par, scratch);
    NL_CHECK((s.position - p[0]).norm() < 1e-15);
  }

  // NEAREST: uniform mean over the own patch {0, 1}; no shrinkage.
  {
    NL::Normal_height_parameters q = par;
    q.peers = NL::Normal_height_peers::NEAREST;
    q.shrinkage = 0.;
    const NL::Normal_height_result s = NL::normal_height_update(0, p, window.data(), window.data() + 5,
                                                                patch.data(), patch.data() + 2, frames, fits, desc, q, scratch);
    const double t = a[0] + 0.5 * ((c[0] - a[0]) + (c[1] - a[1]));
    NL_CHECK((s.position - (p[0] + (t - c[0]) * frames[0].normal)).norm() < 1e-14);
  }

  // A correction far below the noise of its mean is dropped almost entirely by the shrinkage.
  {
    NL::Normal_height_parameters q = par;
    q.residual_spread = 100.;
    const NL::Normal_height_result s = NL::normal_height_update(0, p, window.data(), window.data() + 5,
                                                                patch.data(), patch.data() + 2, frames, fits, desc, q, scratch);
    const Eigen::Vector3d local = p[0] + (a[0] - c[0]) * frames[0].normal;
    NL_CHECK((s.position - local).norm() < 1e-6);
  }

  // The weights with sheet-following fits: up to K = 50, bandwidth 0.25 and shrinkage 0.08 K within
  // [1, 4]; larger patches keep the weights they had (here par's 0.5 and 2). The update's other
  // parameters are left as they were.
  {
    const NL::Sheet_update_rule rule;
    for(const auto& [k, bandwidth, shrinkage] : std::vector<std::tuple<unsigned int, double, double>>{
          {6u, 0.25, 1.}, {12u, 0.25, 1.}, {22u, 0.25, 1.76}, {40u, 0.25, 3.2}, {50u, 0.25, 4.}, {51u, 0.5, 2.},
          {120u, 0.5, 2.}})
    {
      NL::Normal_height_parameters q = par;
      q.sheet_tau = 0.7;
      rule.apply(k, q);
      NL_CHECK(q.bandwidth == bandwidth);
      NL_CHECK_NEAR(q.shrinkage, shrinkage, 1e-15);
      NL_CHECK(q.residual_spread == par.residual_spread && q.damping == par.damping && q.sheet_tau == 0.7);
    }
    // Narrower weights: the peer most like the point (j = 2) counts more against the others.
    NL::Normal_height_parameters narrow = par;
    rule.apply(50u, narrow);
    narrow.shrinkage = 0.;
    NL::Normal_height_parameters wide = narrow;
    wide.bandwidth = 1.;
    const auto moved = [&](const NL::Normal_height_parameters& q)
    {
      return NL::normal_height_update(0, p, window.data(), window.data() + 5, patch.data(), patch.data() + 2,
                                      frames, fits, desc, q, scratch);
    };
    const NL::Normal_height_result n = moved(narrow), w = moved(wide);
    NL_CHECK(n.effective_peers < w.effective_peers);
    // Unshrunk, the point moves to a + the weighted mean residual, and peer 2's residual (-0.4) is the
    // lowest: the narrower weights move it lower.
    NL_CHECK((n.position - p[0]).dot(frames[0].normal) < (w.position - p[0]).dot(frames[0].normal));
  }
  return nonlocal_test_result();
}
