// The whole filter, both variants: point types and property maps, kernels, equivariance, iteration
// schemes, the cap, the callback, repeated points, the per-variant parameters, bad input and (improved
// variant) the order of the input.
// Sequential == parallel to the bit is test_sequential_equals_parallel.cpp.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>
#include "test_support.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef Epick::Point_3 Point;
namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

// A noisy sphere of radius 1 around (3, -2, 5): its error is measurable without a mesh.
static std::vector<Point> noisy_sphere(std::size_t n, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    d += sigma * Eigen::Vector3d(g(rng), g(rng), g(rng));
    pts.emplace_back(3. + d.x(), -2. + d.y(), 5. + d.z());
  }
  return pts;
}

static double sphere_error(const std::vector<Point>& pts)
{
  double s = 0.;
  for(const Point& p : pts)
    s += std::abs(std::sqrt(CGAL::squared_distance(p, Point(3., -2., 5.))) - 1.);
  return s / double(pts.size());
}

static double max_distance(const std::vector<Point>& a, const std::vector<Point>& b)
{
  double m = 0.;
  for(std::size_t i = 0; i < a.size(); ++i)
    m = (std::max)(m, std::sqrt(CGAL::squared_distance(a[i], b[i])));
  return m;
}

// A point map that counts its reads.
struct Counting_map
{
  typedef Point key_type;
  typedef Point value_type;
  typedef const Point& reference;
  typedef boost::read_write_property_map_tag category;
  std::size_t* reads;
  friend reference get(const Counting_map& m, const Point& p) { ++*m.reads; return p; }
  friend void put(const Counting_map&, Point& p, const Point& v) { p = v; }
};

template <typename Params>
static std::vector<Point> smoothed(std::vector<Point> pts, const Params& np)
{
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(pts, np);
  return pts;
}

// The paper's variant and the improved one (the default).
static const auto paper = NLP::combine(NLP::number_of_neighbors(20u), NLP::similarity_threshold(0.02),
                                       NLP::variant(NL::Variant::PAPER));
static const auto improved = NLP::number_of_neighbors(20u);

static void quality_and_statistics()
{
  const auto& base = paper;
  std::vector<Point> pts = noisy_sphere(3000, 0.02, 1);
  const double before = sphere_error(pts);
  const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(pts, base);
  const double after = sphere_error(pts);
  std::cout << "sphere error " << before << " -> " << after << ", |T| mean "
            << st.iterations[0].mean_similar_patches << std::endl;
  NL_CHECK(after < 0.75 * before);
  NL_CHECK(st.iterations_done == 1 && !st.interrupted && st.iterations.size() == 1);
  NL_CHECK(st.number_of_points == 3000 && st.number_of_neighbors == 20);
  NL_CHECK(st.similarity_threshold == 0.02);
  NL_CHECK(st.bounding_box_diagonal > 3.3 && st.bounding_box_diagonal < 3.6);
  const auto& it = st.iterations[0];
  NL_CHECK(it.min_similar_patches >= 1 && it.min_similar_patches <= it.max_similar_patches);
  NL_CHECK(it.mean_similar_patches >= double(it.min_similar_patches) &&
           it.mean_similar_patches <= double(it.max_similar_patches));
  NL_CHECK(it.mean_displacement > 0. && it.mean_displacement <= it.max_displacement);
  NL_CHECK(std::abs(st.mean_displacement - it.mean_displacement) < 1e-9);
}

// `rescaled(ratio)`: the parameters for the same cloud with a bounding-box diagonal `1 / ratio` times
// as long (only the paper's theta is measured in that unit).
template <typename NP, typename Rescaled>
static void equivariance(const NP& base, const Rescaled& rescaled)
{
  const std::vector<Point> pts = noisy_sphere(2000, 0.02, 3);
  const std::vector<Point> ref = smoothed(pts, base);
  const double diag = 3.5;

  // Translation and uniform scaling: the normalised frame is the same, so results agree to rounding
  // (a similar pair exactly at the threshold could differ, hence the median check beside the max).
  auto check_map = [&](const std::function<Point(const Point&)>& map, double scale, double max_tol, const char* what)
  {
    std::vector<Point> moved;
    for(const Point& p : pts)
      moved.push_back(map(p));
    const std::vector<Point> out = smoothed(moved, base);
    std::vector<double> err;
    for(std::size_t i = 0; i < pts.size(); ++i)
      err.push_back(std::sqrt(CGAL::squared_distance(out[i], map(ref[i]))) / (scale * diag));
    std::sort(err.begin(), err.end());
    std::cout << what << ": median " << err[err.size() / 2] << " max " << err.back() << std::endl;
    NL_CHECK(err[err.size() / 2] < 1e-9);
    NL_CHECK(err.back() < max_tol);
  };
  check_map([](const Point& p) { return Point(p.x() + 1e3, p.y() - 250., p.z() + 17.5); }, 1., 1e-6, "translation");
  check_map([](const Point& p) { return Point(p.x() * 1e-3, p.y() * 1e-3, p.z() * 1e-3); }, 1e-3, 1e-6, "scale");
  check_map([](const Point& p) { return Point(p.x() * 4e4 - 3., p.y() * 4e4 + 2., p.z() * 4e4); }, 4e4, 1e-6, "both");

  // Rotation: the bounding box changes, hence the unit of the paper's theta; with theta rescaled so
  // that the absolute threshold is the same, descriptors (RPCA in principal axes), similar sets and
  // flips (intrinsically signed frames) are the same, so results agree to rounding. The improved
  // variant has no threshold: its scales follow the estimated noise.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., -2., 0.5).normalized()).toRotationMatrix();
  auto rotate = [&](const Point& p) { const Eigen::Vector3d q = r * Eigen::Vector3d(p.x(), p.y(), p.z());
                                      return Point(q.x(), q.y(), q.z()); };
  std::vector<Point> rotated;
  for(const Point& p : pts)
    rotated.push_back(rotate(p));
  auto diagonal = [](const std::vector<Point>& v) {
    const CGAL::Bbox_3 b = CGAL::bbox_3(v.begin(), v.end());
    return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
  };
  const double ratio = diagonal(pts) / diagonal(rotated);
  const std::vector<Point> rot_out = smoothed(rotated, rescaled(ratio));
  std::vector<double> err;
  for(std::size_t i = 0; i < pts.size(); ++i)
    err.push_back(std::sqrt(CGAL::squared_distance(rot_out[i], rotate(ref[i]))) / diag);
  std::sort(err.begin(), err.end());
  std::cout << "rotation: median " << err[err.size() / 2] << " p99 " << err[err.size() * 99 / 100] << std::endl;
  NL_CHECK(err[err.size() / 2] < 1e-12);
  NL_CHECK(err[err.size() * 99 / 100] < 1e-9);
}

static void schemes_and_cap()
{
  const auto& base = paper;
  const std::vector<Point> pts = noisy_sphere(2000, 0.02, 4);
  std::vector<Point> a = pts;
  const NL::Statistics s2 = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(a,
    NLP::combine(base, NLP::iteration_scheme(NL::Iteration_scheme::REUSE_FIRST_SEARCH).number_of_iterations(3u)));
  NL_CHECK(s2.iterations_done == 3);
  // Scheme 2 reuses the first similar sets: same sizes in every iteration, no descriptor time.
  for(const auto& it : s2.iterations)
  {
    NL_CHECK(it.mean_similar_patches == s2.iterations[0].mean_similar_patches);
    NL_CHECK(it.max_similar_patches == s2.iterations[0].max_similar_patches);
  }
  NL_CHECK(s2.iterations[1].times.descriptors == 0. && s2.iterations[2].times.search_index == 0.);

  std::vector<Point> b = pts;
  const NL::Statistics s1 = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(b,
    NLP::combine(base, CGAL::parameters::number_of_iterations(2u)));
  NL_CHECK(s1.iterations[1].mean_similar_patches != s1.iterations[0].mean_similar_patches);

  // The first iteration is the same in both schemes.
  std::vector<Point> c = pts, d = pts;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(c, base);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(d,
    NLP::combine(base, NLP::iteration_scheme(NL::Iteration_scheme::REUSE_FIRST_SEARCH)));
  NL_CHECK(max_distance(c, d) == 0.);

  std::vector<Point> e = pts;
  const NL::Statistics sc = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(e,
    NLP::combine(base, NLP::maximum_similar_patches(std::size_t(10))));
  NL_CHECK(sc.iterations[0].max_similar_patches <= 10 && sc.iterations[0].min_similar_patches >= 1);
  NL_CHECK(s1.iterations[0].max_similar_patches > 10);
  // A cap of at least the number of points (here the largest size_t) is no cap: the same similar
  // sets, and the same points up to the order of the sums.
  std::vector<Point> g = pts;
  const NL::Statistics sg = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(g,
    NLP::combine(base, CGAL::parameters::number_of_iterations(2u),
                 NLP::maximum_similar_patches((std::numeric_limits<std::size_t>::max)())));
  NL_CHECK(sg.iterations[1].max_similar_patches == s1.iterations[1].max_similar_patches);
  NL_CHECK(max_distance(g, b) < 1e-12);

  // A neighbourhood radius (input units) limits patches like jet smoothing does.
  std::vector<Point> f = pts;
  const NL::Statistics sr = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(f,
    NLP::combine(base, CGAL::parameters::neighbor_radius(0.15)));
  NL_CHECK(sr.iterations_done == 1 && sphere_error(f) < sphere_error(pts));
}

template <typename NP>
static void point_types_and_kernels(const NP& base)
{
  const std::vector<Point> pts = noisy_sphere(800, 0.02, 5);
  const std::vector<Point> ref = smoothed(pts, base);

  CGAL::Point_set_3<Point> ps;
  for(const Point& p : pts)
    ps.insert(p);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(ps, base);
  std::size_t i = 0;
  double m = 0.;
  for(auto idx : ps)
    m = (std::max)(m, std::sqrt(CGAL::squared_distance(ps.point(idx), ref[i++])));
  NL_CHECK(m == 0.);

  std::vector<std::pair<Point, int> > pairs;
  std::vector<std::tuple<int, Point, double> > tuples;
  for(std::size_t j = 0; j < pts.size(); ++j)
  {
    pairs.emplace_back(pts[j], int(j));
    tuples.emplace_back(int(j), pts[j], 0.5);
  }
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(pairs,
    NLP::combine(base, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, int> >())));
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(tuples,
    NLP::combine(base, CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<1, std::tuple<int, Point, double> >())));
  bool same = true;
  for(std::size_t j = 0; j < pts.size(); ++j)
    same = same && pairs[j].first == ref[j] && pairs[j].second == int(j) &&
           std::get<1>(tuples[j]) == ref[j] && std::get<2>(tuples[j]) == 0.5;
  NL_CHECK(same);

  typedef CGAL::Simple_cartesian<double>::Point_3 SC_point;
  std::vector<SC_point> sc;
  for(const Point& p : pts)
    sc.emplace_back(p.x(), p.y(), p.z());
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(sc,
    NLP::combine(base, CGAL::parameters::geom_traits(CGAL::Simple_cartesian<double>())));
  double d = 0.;
  for(std::size_t j = 0; j < pts.size(); ++j)
    d = (std::max)(d, std::abs(sc[j].x() - ref[j].x()) + std::abs(sc[j].y() - ref[j].y()) + std::abs(sc[j].z() - ref[j].z()));
  NL_CHECK(d == 0.);
}

template <typename NP>
static void callback_and_interruption(const NP& base)
{
  const std::vector<Point> pts = noisy_sphere(1500, 0.02, 6);
  std::vector<double> seen;
  std::vector<Point> a = pts;
  const std::function<bool(double)> record = [&](double x) { seen.push_back(x); return true; };
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(a,
    NLP::combine(base, CGAL::parameters::callback(record).number_of_iterations(2u)));
  NL_CHECK(!seen.empty() && std::is_sorted(seen.begin(), seen.end()));
  NL_CHECK(seen.front() >= 0. && seen.back() <= 1. && seen.back() > 0.9);

  for(int parallel = 0; parallel < 2; ++parallel)
  {
    std::vector<Point> b = pts;
    std::size_t calls = 0;
    const std::function<bool(double)> stop = [&](double x) { ++calls; return x < 0.4; };
    const auto np = NLP::combine(base, CGAL::parameters::callback(stop).number_of_iterations(2u));
    const NL::Statistics st = parallel
      ? CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(b, np)
      : CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(b, np);
    NL_CHECK(st.interrupted && st.iterations_done == 0);
    NL_CHECK(max_distance(b, pts) == 0.);
  }

  // A stop requested anywhere (inside every stage of both iterations): the callback is not called
  // again after its false, the values it saw never decrease, and every point stays where it was.
  for(double stop_at : {0.01, 0.07, 0.13, 0.22, 0.31, 0.38, 0.47, 0.55, 0.66, 0.74, 0.83, 0.91, 0.99})
    for(int parallel = 0; parallel < 2; ++parallel)
    {
      std::vector<Point> b = pts;
      std::vector<double> values;
      std::size_t after_false = 0;
      bool refused = false;
      const std::function<bool(double)> stop = [&](double x)
      {
        if(refused)
          ++after_false;
        values.push_back(x);
        refused = refused || x >= stop_at;
        return !refused;
      };
      const auto np = NLP::combine(base, CGAL::parameters::callback(stop).number_of_iterations(2u));
      const NL::Statistics st = parallel
        ? CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(b, np)
        : CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(b, np);
      NL_CHECK(after_false == 0 && std::is_sorted(values.begin(), values.end()));
      // The progress thread of Parallel_tag calls back every few milliseconds: a late stop may
      // only be seen as the run reports 1 at its end, too late to stop it.
      if(!parallel || stop_at < 0.5)
        NL_CHECK(st.interrupted && refused && values.back() < 1.);
      if(st.interrupted)
        NL_CHECK(max_distance(b, pts) == 0.);
    }

  // A callback that throws: the exception reaches the caller (on either tag) and the points stay.
  for(int parallel = 0; parallel < 2; ++parallel)
  {
    std::vector<Point> t = pts;
    const std::function<bool(double)> fail = [](double x) -> bool {
      if(x > 0.2) throw std::runtime_error("callback failure");
      return true; };
    const auto np = NLP::combine(base, CGAL::parameters::callback(fail));
    bool caught = false;
    try
    {
      if(parallel)
        CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(t, np);
      else
        CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(t, np);
    }
    catch(const std::runtime_error& e) { caught = std::string(e.what()) == "callback failure"; }
    NL_CHECK(caught && max_distance(t, pts) == 0.);
  }

  // A callback given as a temporary inside a pack built by combine(), capturing more than the small
  // buffer of std::function (so that its state is on the heap): the function must keep its own copy
  // for the whole run (a reference into the pack would dangle and crash here).
  for(int parallel = 0; parallel < 2; ++parallel)
  {
    std::vector<Point> c = pts;
    std::array<double, 8> payload{{1, 2, 3, 4, 5, 6, 7, 8}};
    std::size_t calls = 0;
    std::size_t* counter = &calls;
    const auto np = NLP::combine(base, CGAL::parameters::callback(std::function<bool(double)>(
      [payload, counter](double x) { ++*counter; return payload[7] == 8. && x >= 0.; })));
    const NL::Statistics st = parallel
      ? CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(c, np)
      : CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(c, np);
    NL_CHECK(!st.interrupted && st.iterations_done >= 1 && calls > 0);
    NL_CHECK(max_distance(c, pts) > 0.);
  }
}

template <typename NP>
static void bad_input(const NP& base)
{
  const std::vector<Point> pts = noisy_sphere(100, 0.02, 7);
  auto run = [](std::vector<Point> v, auto np) { CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(v, np); };
  std::vector<Point> empty;
  NL_CHECK_THROWS(run(empty, base));
  NL_CHECK_THROWS(run(std::vector<Point>(pts.begin(), pts.begin() + 20), base)); // n <= K
  NL_CHECK_THROWS(run(pts, NLP::number_of_neighbors(2u)));
  NL_CHECK_THROWS(run(pts, NLP::combine(base, CGAL::parameters::number_of_iterations(0u))));
  NL_CHECK_THROWS(run(pts, NLP::combine(base, CGAL::parameters::neighbor_radius(-1.))));
  std::vector<Point> nan_pts = pts, inf_pts = pts;
  nan_pts[17] = Point(std::nan(""), 0., 0.);
  inf_pts[3] = Point(0., std::numeric_limits<double>::infinity(), 0.);
  NL_CHECK_THROWS(run(nan_pts, base));
  NL_CHECK_THROWS(run(inf_pts, base));
  NL_CHECK_THROWS(run(std::vector<Point>(50, Point(1., 2., 3.)), base));
  // The user's points are untouched after an error.
  std::vector<Point> kept = nan_pts;
  try { CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(kept, base); } catch(const std::invalid_argument&) {}
  NL_CHECK(kept[0] == nan_pts[0] && kept[99] == nan_pts[99]);

  // Fewer distinct points than K + 1, however many copies: an error naming distinct points.
  std::vector<Point> few;
  for(int c = 0; c < 10; ++c)
    few.insert(few.end(), pts.begin(), pts.begin() + 20);
  try { run(few, base); NL_CHECK(false); }
  catch(const std::invalid_argument& e) { NL_CHECK(std::string(e.what()).find("distinct") != std::string::npos); }

  // A value given wrong is reported before any pass over the points: the point map is not read.
  {
    std::size_t reads = 0;
    std::vector<Point> many = noisy_sphere(5000, 0.02, 9);
    const Counting_map map{&reads};
    auto run_mapped = [&](auto np) {
      CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(many, NLP::combine(CGAL::parameters::point_map(map), np));
    };
    NL_CHECK_THROWS(run_mapped(NLP::number_of_neighbors(2u)));
    NL_CHECK_THROWS(run_mapped(CGAL::parameters::number_of_iterations(0u)));
    NL_CHECK_THROWS(run_mapped(CGAL::parameters::neighbor_radius(std::nan(""))));
    NL_CHECK_THROWS(run_mapped(NLP::combine(NLP::number_of_neighbors(20u), NLP::peer_window_size(10u))));
    NL_CHECK_THROWS(run_mapped(NLP::combine(NLP::number_of_neighbors(20u), NLP::wide_fit_size(20u))));
    NL_CHECK_THROWS(run_mapped(NLP::move_fraction(1.5)));
    NL_CHECK(reads == 0);
    // A default K with a window smaller than it can only be found once K is measured: still an error.
    NL_CHECK_THROWS(run_mapped(NLP::peer_window_size(3u)));
  }

  // A flat cloud (all points in a plane) is a legal, degenerate input: output stays finite and flat.
  std::vector<Point> flat;
  for(int x = 0; x < 20; ++x)
    for(int y = 0; y < 20; ++y)
      flat.emplace_back(x, y, 0.);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(flat, base);
  double zmax = 0.;
  for(const Point& p : flat)
    zmax = (std::max)(zmax, std::abs(p.z()));
  NL_CHECK(zmax < 1e-9);
}

// Repeated positions are smoothed once: every copy gets the result of its position, which is the
// result of the cloud without the copies (the bounding box and the distinct points are the same).
template <typename NP>
static void repeated_points(const NP& base)
{
  const std::vector<Point> pts = noisy_sphere(600, 0.02, 9);
  std::vector<Point> dup;
  std::vector<std::size_t> source;
  for(std::size_t i = 0; i < pts.size(); ++i)
    for(std::size_t c = 0; c < 1 + i % 4; ++c)
    {
      dup.push_back(pts[i]);
      source.push_back(i);
    }
  for(int c = 0; c < 300; ++c)
  {
    dup.push_back(pts[5]);
    source.push_back(5);
  }
  const std::vector<Point> ref = smoothed(pts, base);
  std::vector<Point> out = dup;
  const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(out, base);
  NL_CHECK(st.number_of_points == dup.size() && st.number_of_distinct_points == pts.size());
  bool same = true;
  for(std::size_t j = 0; j < dup.size(); ++j)
    same = same && out[j] == ref[source[j]];
  NL_CHECK(same);
}

// The default call runs the improved variant and denoises; parameters of the other variant are
// rejected by name; the improved variant's peer window is a parameter.
static void variants_and_their_parameters()
{
  std::vector<Point> pts = noisy_sphere(3000, 0.02, 8);
  const double before = sphere_error(pts);
  std::vector<Point> a = pts;
  const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(a);
  std::cout << "default call: sphere error " << before << " -> " << sphere_error(a) << ", iterations "
            << st.iterations_done << std::endl;
  NL_CHECK(sphere_error(a) < 0.75 * before);
  // K follows the cloud's noise-to-spacing ratio (data_scale.h): the pilot measurement, the rule,
  // and the paper's table as the ceiling.
  std::vector<Eigen::Vector3d> normalized;
  {
    const NL::internal::Normalized_frame frame(pts.begin(), pts.end(), CGAL::Identity_property_map<Point>());
    normalized = frame.points();
  }
  const NL::internal::Data_scale scale = NL::internal::estimate_data_scale<CGAL::Sequential_tag>(normalized);
  const unsigned int k = (std::min)(NL::internal::Scale_rule().patch_size(scale.noise_to_spacing()),
                                    NL::default_number_of_neighbors(pts.size()));
  std::cout << "  noise / spacing " << scale.noise_to_spacing() << ", K " << st.number_of_neighbors << std::endl;
  NL_CHECK(st.variant == NL::Variant::IMPROVED && st.iterations_done == 2 && st.number_of_neighbors == k);
  NL_CHECK(st.peer_window_size == 5 * k && st.similarity_threshold == 0.);
  NL_CHECK(st.sheet_following_fits); // noise below the spacing
  NL_CHECK(st.wide_fit_size == NL::internal::Wide_fit_rule().wide_size(k, pts.size()));
  // A smooth sphere: the median noise ball holds about the noise, and the moves keep their length.
  std::cout << "  median noise excess " << st.median_noise_excess << ", move fraction " << st.move_fraction << std::endl;
  NL_CHECK(st.median_noise_excess > 0.9 && st.median_noise_excess < 1.05);
  NL_CHECK(st.move_fraction == 1.);

  // A given move fraction moves each point by that fraction of its full move (to rounding), and an
  // empty one is the choice from the data.
  {
    std::vector<Point> half = pts, empty = pts;
    const NL::Statistics sh = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(half, NLP::move_fraction(0.5));
    CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(empty, NLP::move_fraction(std::optional<double>()));
    NL_CHECK(sh.move_fraction == 0.5 && max_distance(empty, a) == 0.);
    double worst = 0.;
    for(std::size_t i = 0; i < pts.size(); ++i)
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(half[i], CGAL::midpoint(pts[i], a[i]))));
    NL_CHECK(worst < 1e-12);
    NL_CHECK_CLOSE(sh.mean_displacement, 0.5 * st.mean_displacement, 1e-9);
  }

  // The same neighbourhood given explicitly gives the same result.
  std::vector<Point> b = pts;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(b, NLP::combine(
    NLP::variant(NL::Variant::IMPROVED), NLP::number_of_neighbors(k), NLP::peer_window_size(5 * k),
    CGAL::parameters::number_of_iterations(2u)));
  NL_CHECK(max_distance(a, b) == 0.);
  std::vector<Point> c = pts;
  const NL::Statistics sp = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(c, NLP::variant(NL::Variant::PAPER));
  NL_CHECK(sp.variant == NL::Variant::PAPER && sp.iterations_done == 1 && max_distance(c, a) > 0.);
  NL_CHECK(sp.similarity_threshold == NL::default_similarity_threshold && sp.peer_window_size == 0);
  // Without the wide fits (where there are some) the result differs, and is reported so.
  if(st.wide_fit_size != 0)
  {
    std::vector<Point> w = pts;
    const NL::Statistics sw = CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(w, NLP::wide_fit_size(0u));
    NL_CHECK(sw.wide_fit_size == 0 && max_distance(w, a) > 0. && sphere_error(w) < 0.75 * before);
    for(const NL::Iteration_statistics& it : sw.iterations)
      NL_CHECK(it.wide_fits_adopted == 0);
    // On the smooth sphere most points take their wide fit, and none is counted twice.
    for(const NL::Iteration_statistics& it : st.iterations)
      NL_CHECK(it.wide_fits_adopted > pts.size() / 2 && it.wide_fits_adopted <= pts.size());
  }
  else
    for(const NL::Iteration_statistics& it : st.iterations)
      NL_CHECK(it.wide_fits_adopted == 0);
  std::vector<Point> d = pts;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(d, NLP::peer_window_size(100u));
  NL_CHECK(max_distance(d, a) > 0. && sphere_error(d) < 0.75 * before);
  // Radius patches, whose members the update looks up (they are not the nearest points): they
  // smooth too, and the tags agree to the bit.
  std::vector<Point> e = pts, e_parallel = pts;
  const auto radius = NLP::combine(NLP::variant(NL::Variant::IMPROVED), CGAL::parameters::neighbor_radius(0.2));
  CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(e, radius);
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(e_parallel, radius);
  std::cout << "  neighbor_radius 0.2: sphere error " << before << " -> " << sphere_error(e) << std::endl;
  NL_CHECK(max_distance(e, a) > 0. && sphere_error(e) < 0.9 * before);
  NL_CHECK(max_distance(e, e_parallel) == 0.);

  // Each parameter of the other variant is rejected with a message naming it; the points stay.
  auto rejected = [&](auto np, const std::string& name)
  {
    std::vector<Point> e = pts;
    try
    {
      CGAL::nonlocal_position_smooth_point_set<CGAL::Sequential_tag>(e, np);
      NL_CHECK(false);
    }
    catch(const std::invalid_argument& error)
    {
      const std::string what = error.what();
      std::cout << "rejected: " << what << std::endl;
      NL_CHECK(what.find(name) != std::string::npos);
    }
    NL_CHECK(max_distance(e, pts) == 0.);
  };
  rejected(NLP::similarity_threshold(0.01), "similarity_threshold");
  rejected(NLP::iteration_scheme(NL::Iteration_scheme::REUSE_FIRST_SEARCH), "iteration_scheme");
  rejected(NLP::maximum_similar_patches(std::size_t(10)), "maximum_similar_patches");
  rejected(NLP::rpca_traits(CGAL::Eigen_rpca_traits()), "rpca_traits");
  rejected(NLP::descriptor_frame(NL::Descriptor_frame::INPUT_AXES), "descriptor_frame");
  rejected(NLP::combine(NLP::variant(NL::Variant::IMPROVED), NLP::similarity_threshold(0.01)), "similarity_threshold");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::peer_window_size(200u)), "peer_window_size");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::sheet_following(NL::Sheet_following::ALWAYS)),
           "sheet_following");
  rejected(NLP::combine(NLP::number_of_neighbors(30u), NLP::peer_window_size(29u)), "peer_window_size");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::wide_fit_size(48u)), "wide_fit_size");
  rejected(NLP::combine(NLP::number_of_neighbors(12u), NLP::wide_fit_size(12u)), "wide_fit_size");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::move_fraction(0.5)), "move_fraction");
  rejected(NLP::move_fraction(0.), "move_fraction");
  rejected(NLP::move_fraction(1.5), "move_fraction");
  rejected(NLP::move_fraction(-0.5), "move_fraction");
  rejected(NLP::move_fraction(std::nan("")), "move_fraction");
  rejected(NLP::variant(NL::Variant(7)), "variant");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::similarity_threshold(0.)), "similarity_threshold");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::similarity_threshold(-1.)), "similarity_threshold");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER), NLP::similarity_threshold(std::nan(""))), "similarity_threshold");
  rejected(NLP::combine(NLP::variant(NL::Variant::PAPER),
                        NLP::iteration_scheme(NL::Iteration_scheme(5))), "iteration_scheme");
}

// The sheet-following fits, chosen from the data: kept where the noise is below the spacing,
// dropped (with the paper's table for K) where it is well above it; forced either way on demand, a
// forced choice being what the data would give for the same cloud.
static void sheet_following_from_the_data()
{
  std::cout << "-- sheet-following fits" << std::endl;
  for(double ratio : {0.5, 3.})
  {
    std::mt19937 rng(21);
    std::normal_distribution<double> g;
    std::vector<Point> pts;
    for(int i = 0; i < 100; ++i)
      for(int j = 0; j < 100; ++j)
        pts.push_back(Point(0.01 * i, 0.01 * j, 0.01 * ratio * g(rng)));
    std::vector<Point> a = pts;
    const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(a);
    std::cout << "  noise / spacing " << ratio << ": sheet fits " << st.sheet_following_fits << ", K "
              << st.number_of_neighbors << std::endl;
    const bool low = ratio < 1.;
    NL_CHECK(st.sheet_following_fits == low);
    if(!low)
      NL_CHECK(st.number_of_neighbors == NL::default_number_of_neighbors(pts.size()));
    std::vector<Point> b = pts;
    CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(
      b, NLP::sheet_following(low ? NL::Sheet_following::ALWAYS : NL::Sheet_following::NEVER));
    NL_CHECK(max_distance(a, b) == 0.);
    std::vector<Point> c = pts;
    const NL::Statistics sc = CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(
      c, NLP::combine(NLP::number_of_neighbors(unsigned(st.number_of_neighbors)),
                      NLP::sheet_following(low ? NL::Sheet_following::NEVER : NL::Sheet_following::ALWAYS)));
    NL_CHECK(sc.sheet_following_fits == !low && max_distance(a, c) > 0.);
  }
}

// The improved variant sorts the points along a Hilbert curve before it starts: the same cloud in
// another order gives the same result to the bit, point for point (no two points of this cloud
// share a coordinate, which the sort could order either way).
static void input_order()
{
  std::cout << "-- the improved variant and the order of the input" << std::endl;
  const std::vector<Point> pts = noisy_sphere(3000, 0.02, 31);
  std::vector<std::size_t> perm(pts.size());
  for(std::size_t i = 0; i < perm.size(); ++i)
    perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), std::mt19937(8));
  std::vector<Point> shuffled;
  for(std::size_t i : perm)
    shuffled.push_back(pts[i]);
  const std::vector<Point> a = smoothed(pts, CGAL::parameters::default_values());
  const std::vector<Point> b = smoothed(shuffled, CGAL::parameters::default_values());
  bool same = true;
  for(std::size_t i = 0; i < perm.size(); ++i)
    same = same && b[i] == a[perm[i]];
  NL_CHECK(same);
  NL_CHECK(max_distance(a, pts) > 0.);
}

int main()
{
  input_order();
  sheet_following_from_the_data();
  quality_and_statistics();
  schemes_and_cap();
  variants_and_their_parameters();
  std::cout << "-- the paper's variant" << std::endl;
  equivariance(paper, [](double ratio) { return NLP::combine(paper, NLP::similarity_threshold(0.02 * ratio)); });
  point_types_and_kernels(paper);
  callback_and_interruption(paper);
  bad_input(paper);
  repeated_points(paper);
  std::cout << "-- the improved variant" << std::endl;
  equivariance(improved, [](double) { return improved; });
  point_types_and_kernels(improved);
  callback_and_interruption(improved);
  bad_input(improved);
  repeated_points(improved);
  return nonlocal_test_result();
}
