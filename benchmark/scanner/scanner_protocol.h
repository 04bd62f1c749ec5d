// The scanner-like protocol: the sensor setup of scanner_simulation.h used by the scanner-like and
// the stability benchmarks, for a mesh in the unit-sphere frame of its vertices (the PUNet
// protocol's frame, radius 1, so that all lengths below are in radii). Each constant and its reason:
// benchmark/README.md, "Scanner-like benchmark".
#ifndef NONLOCAL_BENCHMARK_SCANNER_PROTOCOL_H
#define NONLOCAL_BENCHMARK_SCANNER_PROTOCOL_H

#include "scanner_simulation.h"

#include <CGAL/Nonlocal_smoothing/support/punet_protocol.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace nonlocal_benchmark {
namespace scanner {

constexpr double pi = 3.14159265358979323846;
constexpr double degree = pi / 180.;

/// Distance of the sensors from the centre: 2.5 radii, a close-range scanner that sees the whole
/// object in a field of view of 2 x 23.6 degrees, with a range that varies by a factor ~2.3 over
/// the object (1.5 to 3.5), so that the density and the noise vary with the range.
constexpr double sensor_distance = 2.5;

/// Three stations around the object (azimuths 120 degrees apart) at elevations 30, 10 and -10
/// degrees, as a tripod scanner is moved around an object: most of the surface is seen, concave
/// parts and the underside are partly occluded.
inline std::vector<Sensor> scanner_sensors()
{
  const double azimuth[3] = {0, 120, 240}, elevation[3] = {30, 10, -10};
  std::vector<Sensor> sensors;
  for(int i = 0; i < 3; ++i)
  {
    const double a = azimuth[i] * degree, e = elevation[i] * degree;
    sensors.push_back(Sensor{Point_3(sensor_distance * std::cos(e) * std::cos(a),
                                     sensor_distance * std::cos(e) * std::sin(a), sensor_distance * std::sin(e)),
                             CGAL::ORIGIN});
  }
  return sensors;
}

/// Angular steps: 0.27 degree along a scan line and 0.8 degree between scan lines (a 3:1 anisotropy,
/// as the few laser lines of a lidar or the line-by-line sweep of a scanner): 3,000 to 23,000 points
/// per shape, 10,500 on average over the benchmark's shapes (the PUNet protocol's 10k), as the
/// shapes fill more or less of the view. `resolution` divides both steps (the quick mode uses 0.5).
constexpr double azimuth_step = 0.27 * degree;
constexpr double elevation_step = 0.8 * degree;

/// Range noise, sigma = a + b * range, with `level` = sigma at the sensor distance (the mean range)
/// in radii: half of it constant (the timing electronics), half proportional to the range (the beam
/// footprint and the falling signal-to-noise ratio): sigma goes from 0.8 level at the nearest
/// point to 1.2 level at the farthest.
inline Range_noise scanner_noise(double level)
{
  return Range_noise{0.5 * level, 0.5 * level / sensor_distance};
}

/// Mixed pixels: a range jump to a neighbouring ray above 0.2 radius is a depth discontinuity: it is
/// above the jump between neighbouring rays on a surface inclined up to 80 degrees (2.5 x 0.8 degree
/// x tan 80 = 0.2), so that grazing surfaces are not taken for silhouettes, and far above the noise;
/// half of the rays there return a mixed point (2-8% of the points of a scan).
constexpr double mixed_jump_threshold = 0.2;
constexpr double mixed_probability = 0.5;

inline Scanner_settings scanner_settings(double level, double resolution, std::uint64_t seed)
{
  Scanner_settings s;
  s.sensors = scanner_sensors();
  // The cone of the unit sphere seen from the sensor, and one step more.
  const double half_angle = std::asin(1. / sensor_distance);
  s.pattern = Scan_pattern::covering(half_angle + azimuth_step / resolution, azimuth_step / resolution,
                                     elevation_step / resolution);
  s.noise = scanner_noise(level);
  s.mixed = Mixed_pixels{mixed_jump_threshold, mixed_probability};
  s.seed = seed;
  return s;
}

/// The scan's seed: FNV-1a of the shape's name, mixed with the level and the base seed, so that a
/// shape gets the same scan at a level whatever else the run holds.
inline std::uint64_t scan_seed(const std::string& shape, double level, unsigned int seed)
{
  std::uint64_t h = 1469598103934665603ull;
  for(char c : shape)
    h = (h ^ std::uint64_t(static_cast<unsigned char>(c))) * 1099511628211ull;
  return internal::splitmix64(h ^ (std::uint64_t(seed) << 32) ^ std::uint64_t(std::llround(level * 1e6)));
}

/// Moves `mesh` into the unit-sphere frame of its vertices (the PUNet protocol's P2M frame).
inline void normalize_to_unit_sphere(Surface_mesh& mesh)
{
  const CGAL::Nonlocal_smoothing::support::Unit_sphere_frame frame =
    CGAL::Nonlocal_smoothing::support::unit_sphere_frame(mesh);
  for(auto v : vertices(mesh))
    mesh.point(v) = frame.to_normalized(mesh.point(v));
}

} // namespace scanner
} // namespace nonlocal_benchmark

#endif
