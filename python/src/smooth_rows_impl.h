// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_PYTHON_SMOOTH_ROWS_IMPL_H
#define CGAL_NONLOCAL_SMOOTHING_PYTHON_SMOOTH_ROWS_IMPL_H

#include "smooth_rows.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>
#include <CGAL/Nonlocal_smoothing/support/optional_parameter.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

// The kernel of the nonlocal_smooth tool, so that both compute the same doubles.
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;

// Row i of a row-major (N, 3) buffer as a Point_3; float rows are widened on reading and rounded
// on writing, the computation itself is in double.
template <typename Scalar>
struct Row_point_map
{
  typedef std::size_t key_type;
  typedef Kernel::Point_3 value_type;
  typedef value_type reference;
  typedef boost::read_write_property_map_tag category;

  Scalar* rows;

  friend value_type get(const Row_point_map& map, std::size_t i)
  {
    const Scalar* r = map.rows + 3 * i;
    return value_type(double(r[0]), double(r[1]), double(r[2]));
  }
  friend void put(const Row_point_map& map, std::size_t i, const value_type& p)
  {
    Scalar* r = map.rows + 3 * i;
    r[0] = Scalar(p.x());
    r[1] = Scalar(p.y());
    r[2] = Scalar(p.z());
  }
};

template <typename ConcurrencyTag, typename Scalar>
Statistics smooth_rows(Scalar* rows, std::size_t n, const Request& r, const std::function<bool(double)>& callback)
{
  namespace NLP = CGAL::Nonlocal_smoothing::parameters;
  using CGAL::Nonlocal_smoothing::support::with_optional;
  auto points = boost::irange(std::size_t(0), n);
  const Row_point_map<Scalar> map{rows};
  auto run = [&](const auto& np) { return CGAL::nonlocal_position_smooth_point_set<ConcurrencyTag>(points, np); };

  // The library's defaults of these two are plain values, passed as such.
  const auto common =
    NLP::combine(CGAL::parameters::point_map(map)
                   .number_of_iterations(r.number_of_iterations.value_or(default_number_of_iterations(r.variant)))
                   .neighbor_radius(r.neighbor_radius.value_or(0.))
                   .callback(callback),
                 NLP::variant(r.variant));
  auto k = [](unsigned int v) { return NLP::number_of_neighbors(v); };

  if(r.variant == Variant::IMPROVED)
  {
    // A parameter of the other variant is passed on, so that the library rejects it with its own
    // message (before it reads a point); the first one in the library's order of checks suffices.
    if(r.similarity_threshold)
      return run(NLP::combine(common, NLP::similarity_threshold(*r.similarity_threshold)));
    if(r.iteration_scheme)
      return run(NLP::combine(common, NLP::iteration_scheme(Iteration_scheme(*r.iteration_scheme))));
    if(r.maximum_similar_patches)
      return run(NLP::combine(common, NLP::maximum_similar_patches(*r.maximum_similar_patches)));
    if(r.descriptor_frame)
      return run(NLP::combine(common, NLP::descriptor_frame(*r.descriptor_frame)));
    // An empty move fraction is the library's choice from the data.
    const auto improved = NLP::combine(common, NLP::sheet_following(r.sheet_following.value_or(Sheet_following::FROM_DATA)),
                                       NLP::move_fraction(r.move_fraction));
    return with_optional(r.number_of_neighbors, k, improved, [&](const auto& with_k) {
      return with_optional(r.peer_window_size, [](unsigned int v) { return NLP::peer_window_size(v); }, with_k,
                           [&](const auto& with_window) {
        return with_optional(r.wide_fit_size, [](unsigned int v) { return NLP::wide_fit_size(v); }, with_window, run);
      });
    });
  }

  if(r.peer_window_size)
    return run(NLP::combine(common, NLP::peer_window_size(*r.peer_window_size)));
  if(r.sheet_following)
    return run(NLP::combine(common, NLP::sheet_following(*r.sheet_following)));
  if(r.wide_fit_size)
    return run(NLP::combine(common, NLP::wide_fit_size(*r.wide_fit_size)));
  if(r.move_fraction)
    return run(NLP::combine(common, NLP::move_fraction(*r.move_fraction)));
  // Any int is a value of Iteration_scheme's underlying type; the library rejects unknown ones.
  const auto paper = NLP::combine(
    common,
    NLP::similarity_threshold(r.similarity_threshold.value_or(default_similarity_threshold)),
    NLP::iteration_scheme(Iteration_scheme(r.iteration_scheme.value_or(int(Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES)))),
    NLP::maximum_similar_patches(r.maximum_similar_patches.value_or(std::size_t(0))),
    NLP::descriptor_frame(r.descriptor_frame.value_or(Descriptor_frame::PRINCIPAL_AXES)));
  return with_optional(r.number_of_neighbors, k, paper, run);
}

#define CGAL_NONLOCAL_SMOOTHING_PYTHON_INSTANTIATE(TAG)                                              \
  template Statistics smooth_rows<TAG, double>(double*, std::size_t, const Request&,                 \
                                               const std::function<bool(double)>&);                 \
  template Statistics smooth_rows<TAG, float>(float*, std::size_t, const Request&,                   \
                                              const std::function<bool(double)>&);

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_PYTHON_SMOOTH_ROWS_IMPL_H
