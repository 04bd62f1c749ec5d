// The whole filter on inputs that broke it: 10^5 copies of one position inside a noisy sphere
// (CGAL's KD-tree recursed once per copy and overflowed the stack), coordinates around 1e300 (the
// bounding-box diagonal overflowed and every output was NaN) and spreads of 1e-300 (reported as "all
// points are identical"), an exact planar grid (identical patches, hence identical descriptors), 200k
// points at two positions. Both variants, both concurrency tags: a correct result or a clear error.
//
// With NONLOCAL_SANITIZER_RUN set (scripts/run_sanitizer_tests.sh), the noisy clouds are smaller;
// the copies, the scales and the two-position cloud are the same.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include "test_support.h"

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

static const bool sanitizer_run = std::getenv("NONLOCAL_SANITIZER_RUN") != nullptr;
static const std::size_t cloud_size = sanitizer_run ? 1500 : 5000;

// The paper's variant with a small K and theta, and a cap, so that it runs in seconds; the improved one.
static const auto paper = NLP::combine(NLP::number_of_neighbors(16u), NLP::similarity_threshold(0.02),
                                       NLP::variant(NL::Variant::PAPER));
static const auto paper_capped = NLP::combine(NLP::number_of_neighbors(16u), NLP::similarity_threshold(0.02),
                                              NLP::maximum_similar_patches(std::size_t(60)),
                                              NLP::variant(NL::Variant::PAPER));
static const auto improved = NLP::number_of_neighbors(16u);

// A noisy unit sphere around `centre`, scaled by `scale`.
static std::vector<Point> noisy_sphere(std::size_t n, unsigned seed, const Eigen::Vector3d& centre = Eigen::Vector3d(3., -2., 5.),
                                       double scale = 1.)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    d += 0.02 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    const Eigen::Vector3d p = scale * (centre + d);
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  return pts;
}

static bool all_finite(const std::vector<Point>& pts)
{
  return std::all_of(pts.begin(), pts.end(), [](const Point& p)
                     { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); });
}

static bool statistics_finite(const NL::Statistics& st)
{
  bool ok = std::isfinite(st.bounding_box_diagonal) && std::isfinite(st.mean_displacement);
  for(const auto& it : st.iterations)
    ok = ok && std::isfinite(it.mean_displacement) && std::isfinite(it.max_displacement);
  return ok;
}

template <typename Tag, typename NP>
static NL::Statistics smooth(std::vector<Point>& pts, const NP& np)
{
  return CGAL::nonlocal_position_smooth_point_set<Tag>(pts, np);
}

// 10^5 copies of one position, spread through the input: every point keeps its place in the range,
// every copy ends where its position does without the copies, sequential and parallel agree. The
// copies come after the position's first occurrence, so that the distinct positions are those of
// the cloud in the same order and the results are the same to the bit.
template <typename NP>
static void many_copies(const NP& np, const char* name, const Point& repeated, bool in_cloud)
{
  const std::size_t copies = 100000;
  std::vector<Point> cloud = noisy_sphere(cloud_size, 1);
  if(!in_cloud)
    cloud.insert(cloud.begin() + 100, repeated); // the position once, as the reference
  std::vector<Point> reference = cloud;
  smooth<CGAL::Sequential_tag>(reference, np);

  // Input j is a copy of cloud[source[j]].
  const std::size_t repeated_index = std::size_t(std::find(cloud.begin(), cloud.end(), repeated) - cloud.begin());
  NL_CHECK(repeated_index < cloud.size());
  const std::size_t per_point = copies / (cloud.size() - repeated_index) + 1;
  std::vector<Point> input;
  std::vector<std::size_t> source;
  std::size_t emitted = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    input.push_back(cloud[i]);
    source.push_back(i);
    for(std::size_t c = 0; i >= repeated_index && c < per_point && emitted < copies; ++c, ++emitted)
    {
      input.push_back(repeated);
      source.push_back(repeated_index);
    }
  }
  NL_CHECK(emitted == copies);

  std::vector<Point> sequential = input, parallel = input;
  const NL::Statistics st = smooth<CGAL::Sequential_tag>(sequential, np);
  smooth<CGAL::Parallel_tag>(parallel, np);
  NL_CHECK(sequential.size() == input.size() && parallel.size() == input.size());
  NL_CHECK(st.number_of_points == input.size() && st.number_of_distinct_points == cloud.size());
  NL_CHECK(all_finite(sequential) && statistics_finite(st));
  NL_CHECK(sequential == parallel);
  std::size_t wrong = 0;
  for(std::size_t j = 0; j < input.size(); ++j)
    wrong += sequential[j] == reference[source[j]] ? 0 : 1;
  std::cout << name << ", " << copies << " copies " << (in_cloud ? "of a cloud point" : "of the centre")
            << ": " << wrong << " points not at their position's result" << std::endl;
  NL_CHECK(wrong == 0);
}

// The result on the cloud scaled by `s` is `s` times the result at unit scale: the filter works in
// the normalised frame. The inputs differ by the rounding of the products, so a similar pair
// exactly at the threshold may differ (the paper's variant): the median is checked to 1e-9 and the
// maximum to 1e-6 of the diagonal, as for the equivariance test at ordinary scales.
template <typename NP>
static void scaled(const NP& np, const char* name, double s, const Eigen::Vector3d& centre)
{
  const std::vector<Point> unit = noisy_sphere(cloud_size, 2, centre);
  std::vector<Point> unit_out = unit;
  smooth<CGAL::Sequential_tag>(unit_out, np);
  std::vector<Point> big;
  for(const Point& p : unit)
    big.emplace_back(p.x() * s, p.y() * s, p.z() * s);
  std::vector<Point> big_out = big;
  NL::Statistics st;
  try
  {
    st = smooth<CGAL::Parallel_tag>(big_out, np);
  }
  catch(const std::exception& e)
  {
    std::cerr << name << " at scale " << s << ": unexpected error: " << e.what() << std::endl;
    NL_CHECK(false);
    return;
  }
  NL_CHECK(all_finite(big_out));
  NL_CHECK(std::isfinite(st.bounding_box_diagonal) == (s < 1e307));
  // Displacements are measured in the normalised frame and converted back: finite at every scale.
  NL_CHECK(std::isfinite(st.mean_displacement) && st.mean_displacement > 0.);
  for(const NL::Iteration_statistics& it : st.iterations)
    NL_CHECK(std::isfinite(it.mean_displacement) && std::isfinite(it.max_displacement));
  const double diagonal = 2. * std::sqrt(3.); // about, at unit scale
  std::vector<double> err;
  for(std::size_t i = 0; i < unit.size(); ++i)
  {
    const Eigen::Vector3d a(big_out[i].x() / s, big_out[i].y() / s, big_out[i].z() / s);
    const Eigen::Vector3d b(unit_out[i].x(), unit_out[i].y(), unit_out[i].z());
    err.push_back((a - b).norm() / diagonal);
  }
  std::sort(err.begin(), err.end());
  std::cout << name << " at scale " << s << ": median " << err[err.size() / 2] << " max " << err.back()
            << " (diagonal " << st.bounding_box_diagonal << ")" << std::endl;
  NL_CHECK(err[err.size() / 2] < 1e-9);
  NL_CHECK(err.back() < 1e-6);
}

// 200k points at two positions: two distinct points cannot make a patch; a clear error that says
// so, and the points untouched.
template <typename NP>
static void two_positions(const NP& np, const char* name)
{
  std::vector<Point> pts;
  for(std::size_t i = 0; i < 200000; ++i)
    pts.push_back(i % 3 == 0 ? Point(1., 2., 3.) : Point(-1., 0.5, 3.));
  const std::vector<Point> before = pts;
  bool thrown = false;
  try
  {
    smooth<CGAL::Parallel_tag>(pts, np);
  }
  catch(const std::invalid_argument& e)
  {
    thrown = true;
    std::cout << name << ", 200k points at 2 positions: " << e.what() << std::endl;
    NL_CHECK(std::string(e.what()).find("distinct") != std::string::npos);
  }
  NL_CHECK(thrown);
  NL_CHECK(pts == before);
}

// An exact planar grid: its patches are translates of each other, so descriptors are identical by
// the thousand. Finite results, sequential equal to parallel, and the grid stays in its plane: every
// patch is flat, so neither variant has anything to move along the normal.
template <typename NP>
static void planar_grid(const NP& np, const char* name, int side)
{
  std::vector<Point> pts;
  for(int i = 0; i < side; ++i)
    for(int j = 0; j < side; ++j)
      pts.emplace_back(0.25 * i, 0.25 * j, 1.);
  std::vector<Point> sequential = pts, parallel = pts;
  const NL::Statistics st = smooth<CGAL::Sequential_tag>(sequential, np);
  smooth<CGAL::Parallel_tag>(parallel, np);
  NL_CHECK(all_finite(sequential) && std::isfinite(st.mean_displacement));
  NL_CHECK(sequential == parallel);
  double off_plane = 0.;
  for(const Point& p : sequential)
    off_plane = (std::max)(off_plane, std::abs(p.z() - 1.));
  std::cout << name << ", " << pts.size() << "-point planar grid: mean displacement " << st.mean_displacement
            << ", largest distance to the plane " << off_plane << std::endl;
  NL_CHECK(off_plane < 1e-12);
}

// An RpcaTraits model whose decompositions fail with std::bad_alloc after a number of calls: an
// allocation failure inside a parallel stage while the progress thread of Parallel_tag runs must
// reach the caller as the same exception (not std::terminate), with the points unchanged.
class Failing_rpca_traits : public CGAL::Eigen_rpca_traits
{
public:
  explicit Failing_rpca_traits(std::size_t calls_before_failure = 0) : m_left(new std::atomic<long>(long(calls_before_failure))) {}
  Result decompose(const Matrix& m) const
  {
    if(--*m_left < 0)
      throw std::bad_alloc();
    return CGAL::Eigen_rpca_traits::decompose(m);
  }

private:
  std::shared_ptr<std::atomic<long> > m_left; // shared by the copies the function makes
};

static void allocation_failure_while_progress_runs()
{
  const std::vector<Point> pts = noisy_sphere(cloud_size, 5);
  for(int parallel = 0; parallel < 2; ++parallel)
  {
    std::vector<Point> p = pts;
    std::size_t calls = 0;
    const std::function<bool(double)> count = [&calls](double) { ++calls; return true; };
    const auto np = NLP::combine(paper, NLP::rpca_traits(Failing_rpca_traits(cloud_size / 2)),
                                 CGAL::parameters::callback(count));
    bool caught = false;
    try
    {
      if(parallel)
        smooth<CGAL::Parallel_tag>(p, np);
      else
        smooth<CGAL::Sequential_tag>(p, np);
    }
    catch(const std::bad_alloc&) { caught = true; }
    NL_CHECK(caught && p == pts && calls > 0);
  }
}

int main()
{
  allocation_failure_while_progress_runs();
  const Point on_sphere = noisy_sphere(cloud_size, 1)[17];
  many_copies(improved, "improved", on_sphere, true);
  many_copies(paper, "paper", on_sphere, true);
  many_copies(paper_capped, "paper, capped", on_sphere, true);
  many_copies(improved, "improved", Point(3., -2., 5.), false);
  many_copies(paper, "paper", Point(3., -2., 5.), false);

  for(double s : { 1e300, 1e-300, 1e150, 1e-150 })
  {
    scaled(improved, "improved", s, Eigen::Vector3d(3., -2., 5.));
    scaled(paper, "paper", s, Eigen::Vector3d(3., -2., 5.));
  }
  // Up to the largest double: a sphere around the origin with coordinates up to 1.02e308, whose
  // bounding-box extents exceed the largest double.
  scaled(improved, "improved", 1e308, Eigen::Vector3d::Zero());
  scaled(paper, "paper", 1e308, Eigen::Vector3d::Zero());

  two_positions(improved, "improved");
  two_positions(paper, "paper");

  planar_grid(improved, "improved", sanitizer_run ? 40 : 100);
  planar_grid(paper, "paper", 40);
  planar_grid(paper_capped, "paper, capped", sanitizer_run ? 40 : 100);
  return nonlocal_test_result();
}
