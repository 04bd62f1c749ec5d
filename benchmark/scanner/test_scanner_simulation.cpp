// The scanner model (scanner_simulation.h, scanner_protocol.h) on hand-computable scenes: a large
// square seen from above (hit positions in closed form), a small square between the sensor and it
// (occlusion: its shadow gets no point; mixed pixels at its silhouette only), a cube seen along an
// axis, the range noise (along the ray, its sigma), the seeds and the protocol's constants.
#include "test_support.h"

#include "scanner_protocol.h"
#include "scanner_simulation.h"

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace nonlocal_benchmark::scanner;

namespace {

// A horizontal square [-h, h]^2 at height z, as two triangles, added to `mesh`.
void add_square(Surface_mesh& mesh, double h, double z)
{
  const auto a = mesh.add_vertex(Point_3(-h, -h, z)), b = mesh.add_vertex(Point_3(h, -h, z)),
             c = mesh.add_vertex(Point_3(h, h, z)), d = mesh.add_vertex(Point_3(-h, h, z));
  mesh.add_face(a, b, c);
  mesh.add_face(a, c, d);
}

double length(const Vector_3& v) { return std::sqrt(v.squared_length()); }

Scanner_settings top_view(double step)
{
  Scanner_settings s;
  s.sensors = {Sensor{Point_3(0, 0, 5), CGAL::ORIGIN}};
  s.pattern = Scan_pattern::covering(0.6, step, step);
  return s;
}

void test_pattern()
{
  const Scan_pattern p = Scan_pattern::covering(0.1, 0.03, 0.05);
  NL_CHECK(p.columns == 9); // 2 ceil(0.1 / 0.03) + 1
  NL_CHECK(p.rows == 5);    // 2 ceil(0.1 / 0.05) + 1
  NL_CHECK_NEAR(p.azimuth(0), -0.12, 1e-15);
  NL_CHECK_NEAR(p.azimuth(4), 0, 1e-15);
  NL_CHECK_NEAR(p.azimuth(8), 0.12, 1e-15);
  NL_CHECK_NEAR(p.elevation(0), -0.1, 1e-15);
  NL_CHECK_THROWS(Scan_pattern::covering(0.1, 0, 0.05));
}

void test_frame()
{
  // Looking down from (0,0,5): forward -z; z is the view axis so x is "up", left = x cross forward = y.
  const Sensor_frame f(Sensor{Point_3(0, 0, 5), CGAL::ORIGIN});
  NL_CHECK_NEAR(length(f.forward - Vector_3(0, 0, -1)), 0, 1e-15);
  NL_CHECK_NEAR(length(f.left - Vector_3(0, 1, 0)), 0, 1e-15);
  NL_CHECK_NEAR(length(f.up - Vector_3(1, 0, 0)), 0, 1e-15);
  // Looking along -x from (2.5,0,0): up is z, left = z cross (-x) = -y.
  const Sensor_frame g(Sensor{Point_3(2.5, 0, 0), CGAL::ORIGIN});
  NL_CHECK_NEAR(length(g.up - Vector_3(0, 0, 1)), 0, 1e-15);
  NL_CHECK_NEAR(length(g.left - Vector_3(0, -1, 0)), 0, 1e-15);
  NL_CHECK_THROWS(Sensor_frame(Sensor{CGAL::ORIGIN, CGAL::ORIGIN}));
}

// The plane z = 0 from (0,0,5): direction(az, el) = cos el (cos az (0,0,-1) + sin az (0,1,0)) +
// sin el (1,0,0) meets it at t = 5 / (cos el cos az), i.e. x = 5 tan el / cos az, y = 5 tan az.
void test_plane_hits()
{
  Surface_mesh mesh;
  add_square(mesh, 10, 0);
  const Ray_caster caster(mesh);
  NL_CHECK_NEAR(caster.first_hit_range(Point_3(0, 0, 5), Vector_3(0, 0, -1)), 5, 1e-12);
  NL_CHECK(std::isinf(caster.first_hit_range(Point_3(0, 0, 5), Vector_3(0, 0, 1))));
  NL_CHECK(std::isinf(caster.first_hit_range(Point_3(0, 0, 5), Vector_3(1, 0, 0))));
  NL_CHECK_NEAR(caster.squared_distance(Point_3(1, 2, 3)), 9, 1e-12);
  NL_CHECK_NEAR(caster.squared_distance(Point_3(12, 0, 0)), 4, 1e-12);

  const Scanner_settings s = top_view(0.1);
  const std::vector<Scan_point> scan_points = scan(caster, s);
  NL_CHECK(scan_points.size() == s.pattern.rows * s.pattern.columns); // the whole view on the plane
  for(const Scan_point& p : scan_points)
  {
    const double az = s.pattern.azimuth(p.column), el = s.pattern.elevation(p.row);
    NL_CHECK_NEAR(p.clean_hit.x(), 5 * std::tan(el) / std::cos(az), 1e-9);
    NL_CHECK_NEAR(p.clean_hit.y(), 5 * std::tan(az), 1e-9);
    NL_CHECK_NEAR(p.clean_hit.z(), 0, 1e-9);
    NL_CHECK_NEAR(p.clean_range, 5 / (std::cos(el) * std::cos(az)), 1e-9);
    NL_CHECK(!p.mixed);                                   // no depth discontinuity on a plane
    NL_CHECK_NEAR(length(p.point - p.clean_hit), 0, 1e-12); // no noise
  }
}

// A cube [-1,1]^3 from (2.5,0,0): the central ray hits the face x = 1 at range 1.5; the hits are on
// the faces seen from there only (x = 1: the sensor is in front of it and of no other face).
void test_cube()
{
  Surface_mesh mesh;
  CGAL::make_hexahedron(Point_3(-1, -1, -1), Point_3(1, -1, -1), Point_3(1, 1, -1), Point_3(-1, 1, -1),
                        Point_3(-1, 1, 1), Point_3(-1, -1, 1), Point_3(1, -1, 1), Point_3(1, 1, 1), mesh);
  CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
  const Ray_caster caster(mesh);
  NL_CHECK_NEAR(caster.first_hit_range(Point_3(2.5, 0, 0), Vector_3(-1, 0, 0)), 1.5, 1e-12);
  Scanner_settings s;
  s.sensors = {Sensor{Point_3(2.5, 0, 0), CGAL::ORIGIN}};
  s.pattern = Scan_pattern::covering(0.7, 0.05, 0.05);
  const std::vector<Scan_point> hits = scan(caster, s);
  NL_CHECK(!hits.empty());
  std::size_t expected = 0; // the rays that meet the plane x = 1 inside the face
  for(std::size_t r = 0; r < s.pattern.rows; ++r)
    for(std::size_t c = 0; c < s.pattern.columns; ++c)
    {
      const Vector_3 d = Sensor_frame(s.sensors[0]).direction(s.pattern.azimuth(c), s.pattern.elevation(r));
      const double t = 1.5 / -d.x();
      expected += std::abs(t * d.y()) < 1 && std::abs(t * d.z()) < 1;
    }
  NL_CHECK(hits.size() == expected);
  for(const Scan_point& p : hits)
    NL_CHECK_NEAR(p.clean_hit.x(), 1, 1e-9);
}

// A square of half-size 1 at z = 2 over the plane z = 0, seen from (0,0,5): it casts a shadow of
// half-size 5/3 on the plane (central projection from the sensor), where no point may fall; the
// rays at its silhouette see a range jump of about 2 between neighbours, and no other ray does.
void test_occlusion_and_mixed_pixels()
{
  Surface_mesh mesh;
  add_square(mesh, 10, 0);
  add_square(mesh, 1, 2);
  const Ray_caster caster(mesh);
  Scanner_settings s = top_view(0.02);
  std::size_t on_top = 0, on_plane = 0;
  for(const Scan_point& p : scan(caster, s))
  {
    if(std::abs(p.clean_hit.z() - 2) < 1e-9)
    {
      ++on_top;
      NL_CHECK(std::abs(p.clean_hit.x()) <= 1 + 1e-9 && std::abs(p.clean_hit.y()) <= 1 + 1e-9);
    }
    else
    {
      ++on_plane;
      NL_CHECK_NEAR(p.clean_hit.z(), 0, 1e-9);
      NL_CHECK(!(std::abs(p.clean_hit.x()) < 5. / 3 - 1e-9 && std::abs(p.clean_hit.y()) < 5. / 3 - 1e-9));
    }
  }
  NL_CHECK(on_top > 100 && on_plane > 100);

  // The silhouette rays, by brute force on the grid of clean ranges.
  const Sensor_frame frame(s.sensors[0]);
  const std::size_t rows = s.pattern.rows, columns = s.pattern.columns;
  std::vector<double> range(rows * columns);
  for(std::size_t r = 0; r < rows; ++r)
    for(std::size_t c = 0; c < columns; ++c)
      range[r * columns + c] = caster.first_hit_range(s.sensors[0].position,
                                                      frame.direction(s.pattern.azimuth(c), s.pattern.elevation(r)));
  const auto silhouette = [&](std::size_t r, std::size_t c) {
    const double q = range[r * columns + c];
    const int dr[4] = {0, 0, -1, 1}, dc[4] = {-1, 1, 0, 0};
    for(int k = 0; k < 4; ++k)
    {
      const long rr = long(r) + dr[k], cc = long(c) + dc[k];
      if(rr >= 0 && cc >= 0 && rr < long(rows) && cc < long(columns) && std::abs(range[rr * columns + cc] - q) > 1)
        return true;
    }
    return false;
  };
  std::size_t silhouette_rays = 0;
  for(std::size_t r = 0; r < rows; ++r)
    for(std::size_t c = 0; c < columns; ++c)
      silhouette_rays += silhouette(r, c);
  NL_CHECK(silhouette_rays > 40); // both sides of the square's four edges

  s.mixed = Mixed_pixels{1., 1.}; // every silhouette ray mixes
  std::size_t mixed = 0;
  for(const Scan_point& p : scan(caster, s))
  {
    NL_CHECK(p.mixed == silhouette(p.row, p.column));
    if(p.mixed)
    {
      ++mixed;
      // Between the square (range ~3) and the plane behind (~5): within the ranges of the ray and
      // its four neighbours, along the ray's own direction.
      double lo = p.clean_range, hi = p.clean_range;
      for(std::size_t r = p.row - 1; r <= p.row + 1; ++r)
        for(std::size_t c = p.column - 1; c <= p.column + 1; ++c)
          if((r == p.row) != (c == p.column))
          {
            lo = (std::min)(lo, range[r * columns + c]);
            hi = (std::max)(hi, range[r * columns + c]);
          }
      NL_CHECK(lo < 3.4 && hi > 5 && p.range >= lo && p.range <= hi && std::abs(p.range - p.clean_range) > 1e-9);
      const Vector_3 d = (p.clean_hit - s.sensors[0].position) / p.clean_range;
      NL_CHECK_NEAR(length(p.point - (s.sensors[0].position + p.range * d)), 0, 1e-9);
    }
    else
      NL_CHECK_NEAR(p.range, p.clean_range, 1e-12);
  }
  NL_CHECK(mixed == silhouette_rays);

  s.mixed = Mixed_pixels{1., 0.5};
  std::size_t half = 0;
  for(const Scan_point& p : scan(caster, s))
    half += p.mixed;
  // Binomial(silhouette_rays, 1/2): within 5 standard deviations.
  NL_CHECK(std::abs(double(half) - 0.5 * double(silhouette_rays)) < 5 * 0.5 * std::sqrt(double(silhouette_rays)));
  s.mixed = Mixed_pixels{1., 0.};
  for(const Scan_point& p : scan(caster, s))
    NL_CHECK(!p.mixed);
  s.mixed = Mixed_pixels{1., 2.};
  NL_CHECK_THROWS(scan(caster, s));
}

// The noise is along the ray, of standard deviation a + b range, and reproducible from the seed.
void test_range_noise()
{
  Surface_mesh mesh;
  add_square(mesh, 10, 0);
  const Ray_caster caster(mesh);
  Scanner_settings s = top_view(0.01);
  s.noise = Range_noise{0.01, 0.004};
  NL_CHECK_NEAR(s.noise.sigma(5), 0.03, 1e-15);
  const std::vector<Scan_point> a = scan(caster, s);
  double sum = 0, sum2 = 0;
  for(const Scan_point& p : a)
  {
    const Vector_3 ray = p.clean_hit - s.sensors[0].position;
    NL_CHECK_NEAR(length(CGAL::cross_product(p.point - s.sensors[0].position, ray)) / length(ray), 0, 1e-9);
    const double z = (p.range - p.clean_range) / s.noise.sigma(p.clean_range);
    sum += z;
    sum2 += z * z;
  }
  const double n = double(a.size());
  NL_CHECK(n > 10000);
  NL_CHECK_NEAR(sum / n, 0, 5 / std::sqrt(n));
  NL_CHECK_NEAR(std::sqrt(sum2 / n), 1, 0.03);

  const std::vector<Scan_point> b = scan(caster, s);
  bool same = a.size() == b.size();
  for(std::size_t i = 0; same && i < a.size(); ++i)
    same = a[i].point == b[i].point;
  NL_CHECK(same);
  s.seed = 2;
  const std::vector<Scan_point> c = scan(caster, s);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    differ += !(a[i].point == c[i].point);
  NL_CHECK(differ == a.size());
}

void test_protocol_constants()
{
  const std::vector<Sensor> sensors = scanner_sensors();
  NL_CHECK(sensors.size() == 3);
  for(const Sensor& s : sensors)
    NL_CHECK_NEAR(std::sqrt(CGAL::squared_distance(s.position, Point_3(CGAL::ORIGIN))), sensor_distance, 1e-12);
  NL_CHECK_NEAR(scanner_noise(0.01).sigma(sensor_distance), 0.01, 1e-15);
  NL_CHECK_NEAR(scanner_noise(0.01).sigma(0), 0.005, 1e-15);
  const Scanner_settings s = scanner_settings(0.01, 1, 7);
  // The grid covers the unit sphere's cone: its corner rays are outside the cone of half-angle asin(0.4).
  NL_CHECK(s.pattern.azimuth(s.pattern.columns - 1) >= std::asin(1 / sensor_distance));
  NL_CHECK(s.pattern.elevation(s.pattern.rows - 1) >= std::asin(1 / sensor_distance));
  NL_CHECK_NEAR(s.pattern.azimuth(1) - s.pattern.azimuth(0), azimuth_step, 1e-15);
  NL_CHECK(scan_seed("bunny", 0.01, 1) == scan_seed("bunny", 0.01, 1));
  NL_CHECK(scan_seed("bunny", 0.01, 1) != scan_seed("bunny", 0.02, 1));
  NL_CHECK(scan_seed("bunny", 0.01, 1) != scan_seed("cad", 0.01, 1));

  // The octahedron inscribed in the unit sphere, scanned with the protocol: every clean hit is on it.
  Surface_mesh octahedron;
  const auto px = octahedron.add_vertex(Point_3(1, 0, 0)), nx = octahedron.add_vertex(Point_3(-1, 0, 0)),
             py = octahedron.add_vertex(Point_3(0, 1, 0)), ny = octahedron.add_vertex(Point_3(0, -1, 0)),
             pz = octahedron.add_vertex(Point_3(0, 0, 1)), nz = octahedron.add_vertex(Point_3(0, 0, -1));
  octahedron.add_face(px, py, pz); octahedron.add_face(py, nx, pz); octahedron.add_face(nx, ny, pz);
  octahedron.add_face(ny, px, pz); octahedron.add_face(py, px, nz); octahedron.add_face(nx, py, nz);
  octahedron.add_face(ny, nx, nz); octahedron.add_face(px, ny, nz);
  const Ray_caster caster(octahedron);
  const std::vector<Scan_point> hits = scan(caster, scanner_settings(0., 1, 1));
  NL_CHECK(hits.size() > 3000);
  for(const Scan_point& p : hits)
    NL_CHECK(caster.squared_distance(p.clean_hit) < 1e-18);
}

void test_bad_mesh()
{
  Surface_mesh empty;
  NL_CHECK_THROWS(Ray_caster{empty});
}

} // namespace

int main()
{
  test_pattern();
  test_frame();
  test_plane_hits();
  test_cube();
  test_occlusion_and_mixed_pixels();
  test_range_noise();
  test_protocol_constants();
  test_bad_mesh();
  return nonlocal_test_result();
}
