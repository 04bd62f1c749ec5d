// The tiling of a run in tiles: the split on hand-computable clouds, the halo rule against brute
// force (a point within the halo width of a core is read with that core), and the sample stride.

#include <CGAL/Nonlocal_smoothing/tiling.h>

#include "test_support.h"

#include <limits>
#include <random>
#include <set>
#include <vector>

using CGAL::Nonlocal_smoothing::Tiling;

namespace {

Tiling::Point pt(double x, double y = 0., double z = 0.) { return Tiling::Point{{x, y, z}}; }

std::vector<std::size_t> reaching(const Tiling& tiling, const Tiling::Point& p)
{
  std::vector<std::size_t> tiles;
  tiling.for_each_tile_reaching(p, [&tiles](std::size_t t) { tiles.push_back(t); });
  return tiles;
}

// x = 0..7: split at 4 (the median, to the upper side), then at 2 and 6.
void test_line()
{
  std::vector<Tiling::Point> line;
  for(int i = 0; i < 8; ++i)
    line.push_back(pt(i));
  const Tiling tiling(line, 1, 2, 0.5);
  NL_CHECK(tiling.size() == 4);
  NL_CHECK(tiling.tile_of(pt(0)) == 0 && tiling.tile_of(pt(1.99)) == 0);
  NL_CHECK(tiling.tile_of(pt(2)) == 1 && tiling.tile_of(pt(3.99)) == 1);
  NL_CHECK(tiling.tile_of(pt(4)) == 2 && tiling.tile_of(pt(6)) == 3);
  // Outside the sample's box: the outer cells are unbounded.
  NL_CHECK(tiling.tile_of(pt(-100)) == 0 && tiling.tile_of(pt(100)) == 3);
  // Halo 0.5: x = 3.6 is read with tiles 1 (its core) and 2 (within 0.5 of x >= 4).
  NL_CHECK(reaching(tiling, pt(3.6)) == (std::vector<std::size_t>{1, 2}));
  NL_CHECK(reaching(tiling, pt(3.4)) == (std::vector<std::size_t>{1}));
  NL_CHECK(reaching(tiling, pt(4.49)) == (std::vector<std::size_t>{1, 2}));
  NL_CHECK(reaching(tiling, pt(4.6)) == (std::vector<std::size_t>{2}));
  NL_CHECK(tiling.reaches(2, pt(3.6)) && !tiling.reaches(3, pt(3.6)));
  // The other axes do not matter: the cloud lies on the x axis.
  NL_CHECK(tiling.tile_of(pt(5, 1e9, -1e9)) == 2);
}

// The widest axis is split: a cloud along y.
void test_widest_axis()
{
  std::vector<Tiling::Point> cloud;
  for(int i = 0; i < 4; ++i)
    cloud.push_back(pt(0.1 * i, 10. * i));
  const Tiling tiling(cloud, 1, 2, 0.);
  NL_CHECK(tiling.size() == 2);
  NL_CHECK(tiling.tile_of(pt(0.3, 0.)) == 0);
  NL_CHECK(tiling.tile_of(pt(0., 20.)) == 1);
}

// A sample point stands for `stride` points: tiles of at most 250 points hold 25 sample points.
void test_stride_and_sizes()
{
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Tiling::Point> sample;
  for(int i = 0; i < 100; ++i)
    sample.push_back(pt(u(engine), u(engine), u(engine)));
  const Tiling tiling(sample, 10, 250, 0.);
  std::vector<std::size_t> count(tiling.size(), 0);
  for(const Tiling::Point& p : sample)
    ++count[tiling.tile_of(p)];
  NL_CHECK(tiling.size() == 4 || tiling.size() == 8);
  for(std::size_t c : count)
    NL_CHECK(c <= 25 && c >= 12);

  NL_CHECK(Tiling::sample_stride(0) == 1);
  NL_CHECK(Tiling::sample_stride(std::size_t(1) << 20) == 1);
  NL_CHECK(Tiling::sample_stride((std::size_t(1) << 20) + 1) == 2);
  NL_CHECK(Tiling::sample_stride(10000000) == 10);
}

// Equal coordinates cannot be split: one tile, whatever its size.
void test_equal_points()
{
  const std::vector<Tiling::Point> same(50, pt(1., 2., 3.));
  const Tiling tiling(same, 1, 4, 1.);
  NL_CHECK(tiling.size() == 1);
  NL_CHECK(Tiling().size() == 1 && Tiling().tile_of(pt(5.)) == 0);
}

// The halo rule, by brute force: every point q within `halo` of p along every axis has its core
// among the tiles that read p, so p is in the halo of every tile holding a point near it; and each
// point's own tile reads it.
void test_halo_against_brute_force()
{
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<Tiling::Point> sample;
  for(int i = 0; i < 2000; ++i)
    sample.push_back(pt(u(engine), u(engine), 0.2 * u(engine)));
  const double halo = 0.05;
  const Tiling tiling(sample, 1, 100, halo);
  NL_CHECK(tiling.size() >= 16);
  std::uniform_real_distribution<double> offset(-halo, halo);
  std::size_t missing = 0, own = 0, far_reads = 0;
  for(int i = 0; i < 20000; ++i)
  {
    const Tiling::Point p = pt(u(engine), u(engine), 0.2 * u(engine));
    const Tiling::Point q = pt(p[0] + offset(engine), p[1] + offset(engine), p[2] + offset(engine));
    const std::vector<std::size_t> r = reaching(tiling, p);
    const std::set<std::size_t> rs(r.begin(), r.end());
    missing += rs.count(tiling.tile_of(q)) == 0;
    own += rs.count(tiling.tile_of(p)) == 1;
    // No tile reads p unless some point within the halo width lies in its core: probe the box
    // corners and face centres of the halo cube around p (the cells are boxes).
    std::set<std::size_t> near;
    for(int dx = -1; dx <= 1; ++dx)
      for(int dy = -1; dy <= 1; ++dy)
        for(int dz = -1; dz <= 1; ++dz)
          near.insert(tiling.tile_of(pt(p[0] + dx * halo, p[1] + dy * halo, p[2] + dz * halo)));
    for(std::size_t t : rs)
      far_reads += near.count(t) == 0;
  }
  NL_CHECK(missing == 0);
  NL_CHECK(own == 20000);
  NL_CHECK(far_reads == 0);
}

void test_bad_arguments()
{
  const std::vector<Tiling::Point> line{pt(0), pt(1)};
  NL_CHECK_THROWS(Tiling(line, 1, 0, 0.));
  NL_CHECK_THROWS(Tiling(line, 0, 1, 0.));
  NL_CHECK_THROWS(Tiling(line, 1, 1, -1.));
  NL_CHECK_THROWS(Tiling(line, 1, 1, std::numeric_limits<double>::infinity()));
}

} // namespace

int main()
{
  test_line();
  test_widest_axis();
  test_stride_and_sizes();
  test_equal_points();
  test_halo_against_brute_force();
  test_bad_arguments();
  return nonlocal_test_result();
}
