// CGAL::nonlocal_position_smooth_point_set_in_tiles() on a noisy wavy sheet cut into 8 tiles:
//  - one tile (tile_points >= n) is bitwise the single run with the same K;
//  - 8 tiles: sequential equals parallel bitwise, and every point is within a stated tolerance of
//    the single run with the same parameters (the noise, radius and residual statistics and the
//    frame orientation are per tile), with the same error against the clean sheet;
//  - a stop request leaves every point unchanged and the callback is not called after its false;
//  - bad requests are rejected with the points unchanged.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/nonlocal_position_smooth_point_set_in_tiles.h>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

namespace {

const int side = 120;              // points per side: 14400 points, spacing 1
const double sigma = 0.3;          // noise along z, in spacings

double height(double x, double y) { return 6. * std::sin(x / 15.) * std::cos(y / 20.); }

std::vector<Point> clean_sheet()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::vector<Point> pts;
  for(int i = 0; i < side; ++i)
    for(int j = 0; j < side; ++j)
    {
      const double x = i + jitter(rng), y = j + jitter(rng);
      pts.emplace_back(x, y, height(x, y));
    }
  return pts;
}

std::vector<Point> noisy(const std::vector<Point>& clean)
{
  std::mt19937 rng(12);
  std::normal_distribution<double> g(0., sigma);
  std::vector<Point> pts;
  for(const Point& p : clean)
    pts.emplace_back(p.x(), p.y(), p.z() + g(rng));
  return pts;
}

// Mean distance to the clean sheet along z (the sheet is a graph over x, y).
double mean_error(const std::vector<Point>& pts)
{
  double sum = 0.;
  for(const Point& p : pts)
    sum += std::abs(p.z() - height(p.x(), p.y()));
  return sum / double(pts.size());
}

const unsigned int k = 12;

void test_one_tile_is_the_single_run(const std::vector<Point>& input)
{
  std::vector<Point> tiled = input, single = input;
  const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
    tiled, input.size(), NLP::number_of_neighbors(k));
  const NL::Statistics ss =
    CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(single, NLP::number_of_neighbors(k));
  NL_CHECK(st.number_of_tiles == 1 && st.points_in_halos == 0);
  // One tile reads the noise balls on the whole cloud, as the single run does, on a sample of balls
  // taken along its own order of the points (0.9967 against 0.9905 here).
  NL_CHECK(st.median_noise_excess > 0.9 && std::abs(st.median_noise_excess - ss.median_noise_excess) < 0.02);
  NL_CHECK(st.move_fraction == ss.move_fraction && st.sheet_following_fits == ss.sheet_following_fits);
  NL_CHECK(st.wide_fit_size == 4 * k); // K = 12: the wide fits of 48 points, as in the single run
  NL_CHECK(tiled == single);
  // The wide fits switched off reach the tiles too.
  std::vector<Point> tiled_off = input, single_off = input;
  const auto off = NLP::combine(NLP::number_of_neighbors(k), NLP::wide_fit_size(0u));
  const NL::Statistics so = CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
    tiled_off, input.size(), off);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(single_off, off);
  NL_CHECK(so.wide_fit_size == 0);
  NL_CHECK(tiled_off == single_off && tiled_off != tiled);
}

void test_eight_tiles(const std::vector<Point>& input)
{
  std::vector<Point> tiled = input, parallel = input, single = input;
  const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
    tiled, 1800, NLP::number_of_neighbors(k));
  CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Parallel_tag>(parallel, 1800, NLP::number_of_neighbors(k));
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(single, NLP::number_of_neighbors(k));
  NL_CHECK(st.number_of_tiles == 8);
  NL_CHECK(st.points_in_halos > input.size());
  NL_CHECK(st.number_of_neighbors == k && st.peer_window_size == 5 * k && st.iterations_done == 2);
  NL_CHECK(tiled == parallel);

  std::vector<double> d;
  std::size_t equal = 0;
  for(std::size_t i = 0; i < input.size(); ++i)
  {
    d.push_back(std::sqrt(CGAL::squared_distance(tiled[i], single[i])) / sigma);
    equal += tiled[i] == single[i];
  }
  std::sort(d.begin(), d.end());
  const double median = d[d.size() / 2], p99 = d[d.size() * 99 / 100], largest = d.back();
  const double e_noisy = mean_error(input), e_tiled = mean_error(tiled), e_single = mean_error(single);
  std::cout << "8 tiles, " << st.points_in_halos << " halo points: distance to the single run / sigma: median "
            << median << ", p99 " << p99 << ", max " << largest << ", " << equal << " points equal; mean error "
            << e_noisy << " noisy, " << e_tiled << " tiled, " << e_single << " single" << std::endl;
  // The tolerance of doc/design_notes.md, section 4c (fandisk 100k in 8 tiles: p99 0.038 sigma,
  // max 2.7; 1M in 8 tiles: p99 0.26). Here (K = 12, sheet fits) the update's weights of sheet
  // fits (bandwidth 0.25, shrinkage 1) let the tiles' own statistics move the points more: median
  // 0.003, p99 0.058, max 0.69 sigma, against 0.0015, 0.019 and 0.47 with bandwidth 1 and
  // shrinkage 4. With K = 12 the wide fits run too (`wide_fits.h`): a point whose wide fit is at
  // the test's tolerance takes it in one run and not in the other when a tile's noise reading
  // differs a little from the whole cloud's, and the two fits are up to the tolerance apart,
  // 3 x 2 sigma sqrt(1/12 - 1/48) = 1.5 sigma: median 0.0015, p99 0.053, max 1.23 sigma.
  NL_CHECK(median < 0.02);
  NL_CHECK(p99 < 0.1);
  NL_CHECK(largest < 2.);
  NL_CHECK(e_tiled < 0.5 * e_noisy);
  NL_CHECK_CLOSE(e_tiled, e_single, 0.02);
}

void test_stop(const std::vector<Point>& input)
{
  for(const double stop_at : {0.05, 0.5, 0.95})
  {
    std::vector<Point> pts = input;
    bool stopped = false;
    std::size_t calls_after = 0;
    double last = 0.;
    bool monotone = true;
    const std::function<bool(double)> callback = [&](double f) {
      if(stopped)
        ++calls_after;
      monotone = monotone && f >= last;
      last = f;
      if(f >= stop_at)
        stopped = true;
      return !stopped;
    };
    const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
      pts, 1800, NLP::combine(CGAL::parameters::callback(callback), NLP::number_of_neighbors(k)));
    NL_CHECK(st.interrupted);
    NL_CHECK(calls_after == 0);
    NL_CHECK(monotone);
    NL_CHECK(pts == input);
  }
}

void test_bad_requests(const std::vector<Point>& input)
{
  std::vector<Point> pts = input;
  NL_CHECK_THROWS(CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
    pts, 1800, NLP::variant(NL::Variant::PAPER)));
  NL_CHECK_THROWS(CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
    pts, 100, NLP::number_of_neighbors(k))); // below twice the window of 60
  NL_CHECK_THROWS(CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(
    pts, 1800, NLP::similarity_threshold(0.1)));
  std::vector<Point> empty;
  NL_CHECK_THROWS(CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(empty, 1800));
  std::vector<Point> with_nan = input;
  with_nan[5] = Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  const std::vector<Point> before = with_nan;
  NL_CHECK_THROWS(CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Sequential_tag>(with_nan, 1800));
  NL_CHECK(pts == input);
  NL_CHECK(with_nan.size() == before.size() && std::isnan(with_nan[5].x()));
}

} // namespace

int main()
{
  const std::vector<Point> input = noisy(clean_sheet());
  test_one_tile_is_the_single_run(input);
  test_eight_tiles(input);
  test_stop(input);
  test_bad_requests(input);
  return nonlocal_test_result();
}
