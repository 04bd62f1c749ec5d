// The value checks of the public function: each bad value gives its own message, and a point count
// beyond what the 32-bit point indices address is refused (checked with a small stand-in limit:
// 2^32 points cannot be allocated in a test).
#include <CGAL/Nonlocal_smoothing/internal/common/variant_parameters.h>
#include "test_support.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace NL = CGAL::Nonlocal_smoothing::internal;
using CGAL::Nonlocal_smoothing::Iteration_scheme;

static std::string refusal(unsigned int k, std::size_t n, std::size_t largest_n, unsigned int iterations, double radius,
                           double theta, unsigned int window, unsigned int wide_k = 0)
{
  try
  {
    NL::check_parameter_values(k, k, n, largest_n, iterations, radius, theta,
                               Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES, window, wide_k);
  }
  catch(const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

static bool says(const std::string& message, const std::string& part)
{
  return message.find(part) != std::string::npos;
}

int main()
{
  const double inf = std::numeric_limits<double>::infinity();
  NL_CHECK(refusal(10, 100, 1000, 2, 0., 0.01, 50).empty());
  NL_CHECK(refusal(10, 1000, 1000, 2, 0., 0.01, 50).empty()); // exactly the largest count
  NL_CHECK(says(refusal(10, 1001, 1000, 2, 0., 0.01, 50), "1001 distinct points: more than the point indices can address (1000)"));
  NL_CHECK(says(refusal(2, 100, 1000, 2, 0., 0.01, 50), "number_of_neighbors must be at least 3"));
  NL_CHECK(says(refusal(10, 10, 1000, 2, 0., 0.01, 50), "need more than number_of_neighbors = 10 distinct points, got 10"));
  NL_CHECK(says(refusal(10, 100, 1000, 0, 0., 0.01, 50), "number_of_iterations must be at least 1"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, -1., 0.01, 50), "neighbor_radius"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, inf, 0.01, 50), "neighbor_radius"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, 0., 0., 50), "similarity_threshold"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, 0., inf, 50), "similarity_threshold"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, 0., 0.01, 9), "peer_window_size must be at least number_of_neighbors"));
  NL_CHECK(refusal(10, 100, 1000, 2, 0., 0.01, 50, 40).empty());
  NL_CHECK(says(refusal(10, 100, 1000, 2, 0., 0.01, 50, 10), "wide_fit_size must be 0 or larger than number_of_neighbors"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, 0., 0.01, 50, 100), "need more than wide_fit_size = 100 distinct points, got 100"));
  NL_CHECK(says(refusal(10, 100, 1000, 2, 0.5, 0.01, 50, 40), "cannot be combined with neighbor_radius"));
  return nonlocal_test_result();
}
