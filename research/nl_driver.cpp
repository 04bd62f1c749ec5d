// Research driver for issue 4: runs the height-ring / normal-height pipeline built from the
// internal headers (with the ablation switches), or the package's public function, on an xyz file.
// Usage: nl_driver IN.xyz OUT.xyz [--K 50] [--iters 1] [--peers similar|nearest|window|all]
//        [--window-factor 5] [--bandwidth 1] [--shrinkage 4] [--damping 1] [--public] [--public-nh]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include <CGAL/Point_set_processing_3/internal/Nonlocal_smoothing/normal_height_update.h>
#include <CGAL/Point_set_processing_3/internal/Nonlocal_smoothing/normal_noise_estimation.h>
#include <CGAL/Real_timer.h>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

namespace NL = CGAL::Point_set_processing_3::internal::Nonlocal_smoothing;
typedef CGAL::Parallel_if_available_tag Tag;

int main(int argc, char** argv)
{
  if(argc < 3) { std::cerr << "usage: nl_driver IN OUT [options]\n"; return 1; }
  unsigned K = 50, iters = 1, wf = 5;
  double bandwidth = 1., shrinkage = 4., damping = 1.;
  NL::Normal_height_peers peers = NL::Normal_height_peers::SIMILAR;
  bool use_public = false, public_nh = false;
  for(int a = 3; a < argc; ++a)
  {
    std::string s = argv[a];
    auto next = [&]() { return std::string(argv[++a]); };
    if(s == "--K") K = std::stoul(next());
    else if(s == "--iters") iters = std::stoul(next());
    else if(s == "--window-factor") wf = std::stoul(next());
    else if(s == "--bandwidth") bandwidth = std::stod(next());
    else if(s == "--shrinkage") shrinkage = std::stod(next());
    else if(s == "--damping") damping = std::stod(next());
    else if(s == "--public") use_public = true;
    else if(s == "--public-nh") { use_public = true; public_nh = true; }
    else if(s == "--peers")
    {
      std::string p = next();
      peers = p == "nearest" ? NL::Normal_height_peers::NEAREST
            : p == "window" ? NL::Normal_height_peers::WINDOW
            : p == "all" ? NL::Normal_height_peers::ALL : NL::Normal_height_peers::SIMILAR;
    }
    else { std::cerr << "unknown option " << s << "\n"; return 1; }
  }
  std::ifstream in(argv[1]);
  std::vector<Eigen::Vector3d> P;
  double x, y, z;
  while(in >> x >> y >> z) P.emplace_back(x, y, z);
  CGAL::Real_timer timer; timer.start();
  if(use_public)
  {
    typedef CGAL::Simple_cartesian<double>::Point_3 Point;
    std::vector<Point> pts;
    for(auto& p : P) pts.emplace_back(p.x(), p.y(), p.z());
    namespace NLP = CGAL::Nonlocal_smoothing::parameters;
    if(public_nh)
      CGAL::nonlocal_position_smooth_point_set<Tag>(pts, NLP::update_rule(CGAL::Nonlocal_smoothing::Update_rule::NORMAL_HEIGHT,
                                                    NLP::number_of_neighbors(K).number_of_iterations(iters)));
    else
      CGAL::nonlocal_position_smooth_point_set<Tag>(pts, NLP::number_of_neighbors(K).number_of_iterations(iters));
    for(std::size_t i = 0; i < P.size(); ++i) P[i] = Eigen::Vector3d(pts[i].x(), pts[i].y(), pts[i].z());
  }
  else
  {
    for(unsigned it = 0; it < iters; ++it)
    {
      const NL::Patches patches = NL::compute_patches<Tag>(P, K, 0.);
      std::vector<NL::Oriented_frame> frames = NL::compute_pca_frames<Tag>(P, patches);
      NL::mst_orient_frames(P, patches, frames, 10);
      const std::vector<NL::Height_fit> fits = NL::compute_height_fits<Tag>(P, patches, frames);
      const double sigma = NL::estimate_normal_noise(fits);
      const double r0 = NL::median_radius(fits);
      std::vector<NL::Height_ring_descriptor> counts;
      std::vector<NL::Height_ring_descriptor> desc = NL::compute_height_ring_descriptors<Tag>(P, patches, frames, r0, counts);
      NL::normalize_descriptors(desc, counts, sigma);
      const NL::Patches window = NL::compute_patches<Tag>(P, wf * K, 0.);
      NL::Normal_height_parameters par;
      par.bandwidth = bandwidth; par.shrinkage = shrinkage; par.damping = damping; par.peers = peers;
      par.residual_spread = NL::residual_spread(fits);
      double g = 0.;
      for(auto& f : fits) g += f.centre_height - f.fitted_height;
      par.global_mean_residual = g / double(fits.size());
      std::vector<Eigen::Vector3d> Q(P.size());
      std::vector<double> eff(P.size());
      std::vector<NL::Index> ids = NL::iota_indices(P.size());
      CGAL::for_each<Tag>(ids, [&](NL::Index i) -> bool {
        static thread_local std::vector<NL::Index> scratch;
        NL::Normal_height_result r = NL::normal_height_update(i, P, window.begin(i), window.end(i),
          patches.begin(i), patches.end(i), frames, fits, desc, par, scratch);
        Q[i] = r.position; eff[i] = r.effective_peers;
        return true; });
      double me = 0.; for(double e : eff) me += e;
      std::cerr << "iter " << it + 1 << " sigma " << sigma << " r0 " << r0 << " residual spread "
                << par.residual_spread << " mean effective peers " << me / double(P.size()) << "\n";
      P.swap(Q);
    }
  }
  timer.stop();
  std::cerr << "time " << timer.time() << " s\n";
  std::ofstream out(argv[2]);
  out.precision(10);
  for(auto& p : P) out << p.x() << " " << p.y() << " " << p.z() << "\n";
}
