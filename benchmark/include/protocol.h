// The benchmark protocol shared by the quality and the speed benchmarks: where a model's mesh is,
// and how a noisy input is made from it (sampling, normalisation, seeded noise). One definition, so
// both programs smooth the same clouds.
#ifndef NONLOCAL_BENCHMARK_PROTOCOL_H
#define NONLOCAL_BENCHMARK_PROTOCOL_H

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace nonlocal_benchmark {

// A path as given, or a name of CGAL's data set ("fandisk_large" -> MESH_DIR/fandisk_large.off).
inline std::string model_path(const std::string& mesh_dir, const std::string& model)
{
  if(std::filesystem::exists(model))
    return model;
  return mesh_dir + "/" + model + ".off";
}

inline std::string model_name(const std::string& model)
{
  return std::filesystem::path(model).stem().string();
}

// The noise seed depends on the base seed and the level only, so a level gets the same noise in
// every run, whatever other levels or methods the run has.
inline std::uint64_t noise_seed(unsigned int seed, double level)
{
  return std::uint64_t(seed) * 1000003u + std::uint64_t(std::llround(level * 1e5));
}

// Samples n points on `mesh` (moved with them into the frame of unit bounding-box diagonal centred
// at their centroid): the ground truth.
inline std::vector<CGAL::Nonlocal_smoothing::support::Point_3>
ground_truth(CGAL::Nonlocal_smoothing::support::Surface_mesh& mesh, std::size_t n, unsigned int seed)
{
  namespace NS = CGAL::Nonlocal_smoothing::support;
  std::vector<NS::Point_3> gt = NS::sample_mesh(mesh, n, seed);
  NS::normalize(gt, mesh);
  return gt;
}

// The ground truth plus isotropic Gaussian noise of sigma = level (per coordinate).
inline std::vector<CGAL::Nonlocal_smoothing::support::Point_3>
noisy_copy(const std::vector<CGAL::Nonlocal_smoothing::support::Point_3>& gt, double level, unsigned int seed)
{
  std::vector<CGAL::Nonlocal_smoothing::support::Point_3> noisy = gt;
  CGAL::Nonlocal_smoothing::support::add_gaussian_noise(noisy, level, noise_seed(seed, level));
  return noisy;
}

} // namespace nonlocal_benchmark

#endif
