// Quality on real data: points sampled on CGAL's meshes (Debian libcgal-demo), Gaussian noise of
// 0.5% and 1% of the bounding-box diagonal with fixed seeds; the paper's filter must bring the
// cloud clearly closer to the clean surface, and the default (improved) filter closer still. Margins are far from the measured values (printed),
// so the test cannot flake, yet a broken stage (random flips, lost patch mean, wrong sets) fails it.
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/metrics.h>
#include "test_support.h"

#include <cstdlib>
#include <string>

namespace S = CGAL::Nonlocal_smoothing::support;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

struct Case
{
  const char* mesh;
  double noise;
  double max_ratio; // filtered / noisy Chamfer distance must stay below this
};

int main()
{
  const char* env = std::getenv("NONLOCAL_MESH_DIR");
  const std::string dir = env ? env : "";
  const Case cases[] = { { "fandisk_large.off", 0.01, 0.75 }, { "armadillo.off", 0.01, 0.75 },
                         { "fandisk_large.off", 0.005, 0.9 } };
  for(const Case& c : cases)
  {
    S::Surface_mesh mesh = S::read_mesh(dir + "/" + c.mesh);
    std::vector<S::Point_3> clean = S::sample_mesh(mesh, 10000, 1);
    S::normalize(clean, mesh);
    std::vector<S::Point_3> noisy = clean;
    S::add_gaussian_noise(noisy, c.noise, 2);

    std::vector<S::Point_3> filtered = noisy;
    const auto stats = CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(filtered,
      NLP::combine(NLP::number_of_neighbors(50u), NLP::similarity_threshold(0.01),
                   NLP::variant(CGAL::Nonlocal_smoothing::Variant::PAPER)));
    std::vector<S::Point_3> improved = noisy;
    CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(improved);
    const S::Scores before = S::evaluate(clean, mesh, noisy);
    const S::Scores after = S::evaluate(clean, mesh, filtered);
    const S::Scores best = S::evaluate(clean, mesh, improved);
    std::vector<S::Point_3> jet = noisy;
    CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(jet, 50);
    const S::Scores peer = S::evaluate(clean, mesh, jet);
    std::cout << c.mesh << " noise " << c.noise << ": CD x1e5 " << before.chamfer * 1e5 << " -> "
              << after.chamfer * 1e5 << ", MSE10 x1e3 " << before.mse10 * 1e3 << " -> " << after.mse10 * 1e3
              << ", P2S mean x1e3 " << before.to_surface.mean * 1e3 << " -> " << after.to_surface.mean * 1e3
              << ", |T| mean " << stats.mean_similar_patches() << std::endl
              << "  default (improved) variant: CD x1e5 " << best.chamfer * 1e5 << ", MSE10 x1e3 "
              << best.mse10 * 1e3 << ", P2S mean x1e3 " << best.to_surface.mean * 1e3 << std::endl
              << "  jet_smooth_point_set K=50: CD x1e5 " << peer.chamfer * 1e5 << ", MSE10 x1e3 "
              << peer.mse10 * 1e3 << ", P2S mean x1e3 " << peer.to_surface.mean * 1e3 << std::endl;
    NL_CHECK(after.chamfer < c.max_ratio * before.chamfer);
    NL_CHECK(after.mse10 < before.mse10);
    NL_CHECK(after.to_surface.mean < c.max_ratio * before.to_surface.mean);
    NL_CHECK(stats.mean_similar_patches() > 20.);
    NL_CHECK(best.chamfer < after.chamfer && best.mse10 < after.mse10 && best.to_surface.mean < after.to_surface.mean);
    NL_CHECK(best.chamfer < peer.chamfer && best.to_surface.mean < peer.to_surface.mean);
  }
  return nonlocal_test_result();
}
