// Cross-check against the independent Python reference of the paper (shared/reference/ref_nonlocal.py)
// on 400 noisy points of fandisk: same descriptors, same similar sets, same flip choices (compared as
// the aligned central point in world axes, which does not depend on eigenvector sign conventions
// unless two flips tie), same positions after one iteration. The fixture is written by
// reference_crosscheck/make_fixture.py (see there for the settings).
#include <CGAL/Simple_cartesian.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include "test_support.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace NL = CGAL::Nonlocal_smoothing::internal;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

static std::vector<std::vector<double> > read_rows(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
  {
    std::cerr << "cannot read " << path << std::endl;
    std::exit(EXIT_FAILURE);
  }
  std::vector<std::vector<double> > rows;
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream ss(line);
    std::vector<double> row;
    double x;
    while(ss >> x)
      row.push_back(x);
    if(!row.empty())
      rows.push_back(row);
  }
  return rows;
}

int main()
{
  const char* env = std::getenv("NONLOCAL_TEST_DATA");
  const std::string dir = std::string(env ? env : "data") + "/crosscheck/";
  const auto meta = read_rows(dir + "meta.txt");
  const unsigned k = unsigned(meta[0][0]);
  const double theta = meta[0][1];
  std::vector<Eigen::Vector3d> points;
  for(const auto& r : read_rows(dir + "input.xyz"))
    points.emplace_back(r[0], r[1], r[2]);
  const std::size_t n = points.size();
  const auto ref_descriptors = read_rows(dir + "descriptors.txt");
  const auto ref_pairs = read_rows(dir + "pairs.txt");
  const auto ref_output = read_rows(dir + "output.xyz");
  NL_CHECK(ref_descriptors.size() == n && ref_output.size() == n);

  // Descriptors: RPCA on the input axes, lambda = 1/sqrt(3). Both sides stop at a 1e-7 residual.
  const NL::Patches patches = NL::compute_patches<CGAL::Sequential_tag>(points, k, 0.);
  const auto descriptors = NL::compute_rpca_descriptors<CGAL::Sequential_tag>(
    points, patches, CGAL::Eigen_rpca_traits(), false, [] { return true; });
  double worst = 0.;
  for(std::size_t i = 0; i < n; ++i)
    for(int d = 0; d < 3; ++d)
      worst = (std::max)(worst, std::abs(descriptors[i][d] - ref_descriptors[i][d]));
  std::cout << "descriptors: max difference " << worst << std::endl;
  NL_CHECK(worst < 1e-6);

  // Similar sets: equal, but for pairs within the descriptor tolerance of the threshold.
  std::map<std::pair<std::size_t, std::size_t>, const std::vector<double>*> ref_set;
  for(const auto& r : ref_pairs)
    ref_set[{ std::size_t(r[0]), std::size_t(r[1]) }] = &r;
  const NL::Similar_patch_search<3> search(descriptors, theta);
  std::vector<NL::Index> order(n);
  for(std::size_t i = 0; i < n; ++i)
    order[i] = NL::Index(i);
  const auto canonical = NL::compute_canonical_patches<CGAL::Sequential_tag>(points, patches, order, [] { return true; });
  std::size_t ours = 0, set_mismatch = 0, flips_compared = 0, flip_mismatch = 0;
  std::set<std::size_t> points_with_ties;
  for(const auto& r : ref_pairs)
    if(r[2] != 0.)
      points_with_ties.insert(std::size_t(r[0]));
  std::vector<NL::Index> found;
  NL::Similar_patch_search<3>::Scratch scratch;
  for(std::size_t i = 0; i < n; ++i)
  {
    search.find(i, 0, found, scratch);
    std::set<std::size_t> mine;
    for(NL::Index p : found)
      mine.insert(search.index_of(p));
    ours += mine.size();
    for(std::size_t j = 0; j < n; ++j)
    {
      const bool in_ref = ref_set.count({ i, j }) > 0;
      if(in_ref != (mine.count(j) > 0))
      {
        const double d = std::sqrt(NL::squared_descriptor_distance(descriptors[i], descriptors[j]));
        if(std::abs(d - theta) > 1e-6)
          ++set_mismatch;
      }
      if(!in_ref || mine.count(j) == 0)
        continue;
      const std::vector<double>& row = *ref_set[{ i, j }];
      if(row[2] != 0.)
        continue; // a tie: the reference's and our eigenvector signs may pick different, equally good flips
      ++flips_compared;
      const Eigen::Vector3d aligned = canonical[i].frame.transpose() *
        NL::apply_flip(NL::best_flip(canonical[i], canonical[j]), canonical[j].centre);
      if((aligned - Eigen::Vector3d(row[3], row[4], row[5])).norm() > 1e-9)
        ++flip_mismatch;
    }
  }
  std::cout << "similar pairs: reference " << ref_pairs.size() << ", ours " << ours << ", mismatches "
            << set_mismatch << "; flips compared " << flips_compared << ", mismatches " << flip_mismatch
            << "; points with ties " << points_with_ties.size() << std::endl;
  NL_CHECK(ours > 10 * n);
  NL_CHECK(set_mismatch == 0);
  NL_CHECK(flips_compared > ref_pairs.size() * 9 / 10);
  NL_CHECK(flip_mismatch == 0);

  // The whole first iteration through the public function, paper settings.
  std::vector<CGAL::Simple_cartesian<double>::Point_3> cloud;
  for(const auto& p : points)
    cloud.emplace_back(p.x(), p.y(), p.z());
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(cloud, NLP::combine(
    NLP::number_of_neighbors(k), NLP::similarity_threshold(theta),
    NLP::variant(CGAL::Nonlocal_smoothing::Variant::PAPER),
    NLP::descriptor_frame(CGAL::Nonlocal_smoothing::Descriptor_frame::INPUT_AXES)));
  double worst_clean = 0., worst_tied = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double e = std::sqrt(CGAL::square(cloud[i].x() - ref_output[i][0]) + CGAL::square(cloud[i].y() - ref_output[i][1]) +
                               CGAL::square(cloud[i].z() - ref_output[i][2]));
    (points_with_ties.count(i) ? worst_tied : worst_clean) = (std::max)(points_with_ties.count(i) ? worst_tied : worst_clean, e);
  }
  std::cout << "positions: max difference " << worst_clean << " (points with a tie in their set: " << worst_tied
            << ", in units of the bounding-box diagonal)" << std::endl;
  NL_CHECK(worst_clean < 1e-9);
  NL_CHECK(worst_tied < 0.05);
  return nonlocal_test_result();
}
