// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for tests, benchmarks and tools (not part of the installed package):
// ground-truth meshes, area-uniform sampling, normalisation and deterministic Gaussian noise.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_MESH_SAMPLING_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_MESH_SAMPLING_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Point_3>;

/// Reads a polygon mesh (OFF, OBJ, PLY, ...) and triangulates it if needed.
/// Throws `std::runtime_error` if the file cannot be read or holds no face.
Surface_mesh read_mesh(const std::string& path);

/// `n` points uniformly distributed by area on the faces of `mesh` (no extra vertex or edge
/// samples), reproducible: the same mesh, `n` and `seed` give the same points.
///
/// This is what `CGAL::Polygon_mesh_processing::sample_triangle_mesh()` with
/// `use_random_uniform_sampling(true)` does, with one difference: in CGAL 5.5 its
/// `random_seed` only drives the choice of the triangle, the point inside the triangle is drawn
/// from `CGAL::get_default_random()` (Generic_random_point_generator.h), so two calls with the
/// same seed differ. Here one seeded `CGAL::Random` drives both. Kept on every CGAL version, fixed
/// upstream or not (none found; https://github.com/CGAL/cgal/issues/6067 asked for the seed): the
/// samples must stay the same points everywhere, as the committed benchmark results and the tests'
/// thresholds were made on them.
std::vector<Point_3> sample_mesh(const Surface_mesh& mesh, std::size_t n, unsigned int seed);

/// The similarity transform of `normalize()`: `normalized = (original - centre) * scale`.
struct Normalization
{
  Point_3 centre = CGAL::ORIGIN;
  double scale = 1;

  Point_3 to_normalized(const Point_3& p) const
  {
    return CGAL::ORIGIN + (p - centre) * scale;
  }
  Point_3 to_original(const Point_3& p) const
  {
    return centre + (p - CGAL::ORIGIN) / scale;
  }
};

/// Length of the diagonal of the axis-aligned bounding box of `points` (0 if empty).
double bounding_box_diagonal(const std::vector<Point_3>& points);

/// Moves `points` and `mesh` together into the frame where the points' centroid is the origin
/// and the points' bounding box has unit diagonal (the frame all metrics are computed in).
/// Throws `std::invalid_argument` if the points are empty or all equal.
Normalization normalize(std::vector<Point_3>& points, Surface_mesh& mesh);

/// Adds isotropic Gaussian noise of standard deviation `sigma` per coordinate.
/// The generator is std::mt19937_64 (its output is fixed by the C++ standard) and the normal
/// deviates come from a hand-written Box-Muller transform, so the result is the same with every
/// standard library for the same `seed`.
void add_gaussian_noise(std::vector<Point_3>& points, double sigma, std::uint64_t seed);

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_MESH_SAMPLING_H
