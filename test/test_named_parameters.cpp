// The package's named parameters: they are found wherever they sit in a pack built from CGAL's and
// the package's functions, whichever way the pack is put together.
#include <CGAL/Nonlocal_smoothing/parameters.h>
#include "test_support.h"

namespace NLP = CGAL::Nonlocal_smoothing::parameters;
namespace NLnp = CGAL::Nonlocal_smoothing::internal_np;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;

template <typename NP>
void check_pack(const NP& np)
{
  NL_CHECK(choose_parameter(get_parameter(np, NLnp::similarity_threshold), 1.) == 0.125);
  NL_CHECK(choose_parameter(get_parameter(np, NLnp::number_of_neighbors), 0u) == 33u);
  NL_CHECK(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 0u) == 3u);
  NL_CHECK(choose_parameter(get_parameter(np, NLnp::iteration_scheme),
                            CGAL::Nonlocal_smoothing::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)
           == CGAL::Nonlocal_smoothing::Iteration_scheme::REUSE_FIRST_SEARCH);
  // Absent parameters fall back to the default.
  NL_CHECK(choose_parameter(get_parameter(np, NLnp::maximum_similar_patches), std::size_t(7)) == 7);
}

int main()
{
  const auto scheme = CGAL::Nonlocal_smoothing::Iteration_scheme::REUSE_FIRST_SEARCH;
  check_pack(NLP::combine(CGAL::parameters::number_of_iterations(3u), NLP::similarity_threshold(0.125),
                          NLP::number_of_neighbors(33u), NLP::iteration_scheme(scheme)));
  check_pack(NLP::combine(NLP::similarity_threshold(0.125).number_of_iterations(3u),
                          NLP::number_of_neighbors(33u, NLP::iteration_scheme(scheme))));
  check_pack(NLP::similarity_threshold(0.125, NLP::number_of_neighbors(33u,
             NLP::iteration_scheme(scheme, CGAL::parameters::number_of_iterations(3u)))));
  check_pack(NLP::combine(NLP::number_of_neighbors(33u), CGAL::parameters::default_values(),
                          NLP::iteration_scheme(scheme).number_of_iterations(3u), NLP::similarity_threshold(0.125)));
  return nonlocal_test_result();
}
