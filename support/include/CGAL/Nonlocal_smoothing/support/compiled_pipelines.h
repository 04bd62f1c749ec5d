// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_COMPILED_PIPELINES_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_COMPILED_PIPELINES_H

// The public functions, for the project's own programs (tests, tool, Python module, benchmarks).
// A program linked with the library nonlocal_compiled_pipelines (support/src/pipelines/,
// cmake/NonlocalCompiledPipelines.cmake, which defines CGAL_NONLOCAL_SMOOTHING_COMPILED_PIPELINES)
// takes the two pipelines and the default's choices from it: compiled once, not once in every
// translation unit that calls a public function. The declarations below stop the implicit
// instantiation. Without the macro this header only includes the public headers, and the package is
// header-only, as it is for its users.
//
// Only the templates whose parameters do not depend on the caller's types: the public function
// reads the caller's points into Eigen vectors before it hands them over, so its instantiations
// for each point range, property map and set of named parameters stay in the caller.

#include <CGAL/nonlocal_position_smooth_point_set.h>
#include <CGAL/nonlocal_position_smooth_point_set_in_tiles.h>

// One list of the instantiations, for the declarations here and the definitions in the library:
// CGAL_NONLOCAL_SMOOTHING_PIPELINES(EXTERN, TAG) expands to `EXTERN template ...;` for each template.
#define CGAL_NONLOCAL_SMOOTHING_PIPELINES(EXTERN, TAG)                                                     \
  EXTERN template bool CGAL::Nonlocal_smoothing::internal::improved_pipeline<TAG>(                         \
    std::vector<Eigen::Vector3d>&, const CGAL::Nonlocal_smoothing::internal::Improved_settings&,           \
    CGAL::Nonlocal_smoothing::internal::Progress<TAG>&,                                                    \
    const CGAL::Nonlocal_smoothing::internal::Normalized_frame&, CGAL::Nonlocal_smoothing::Statistics&,     \
    std::unique_ptr<const CGAL::Nonlocal_smoothing::internal::Neighbor_index>, std::vector<float>*);       \
  EXTERN template bool CGAL::Nonlocal_smoothing::internal::paper_pipeline<TAG, CGAL::Eigen_rpca_traits>(   \
    std::vector<Eigen::Vector3d>&, const CGAL::Nonlocal_smoothing::internal::Paper_settings&,              \
    const CGAL::Eigen_rpca_traits&, CGAL::Nonlocal_smoothing::internal::Progress<TAG>&,                     \
    const CGAL::Nonlocal_smoothing::internal::Normalized_frame&, CGAL::Nonlocal_smoothing::Statistics&);    \
  EXTERN template CGAL::Nonlocal_smoothing::internal::Improved_choice                                      \
  CGAL::Nonlocal_smoothing::internal::choose_improved_settings<TAG>(                                       \
    const CGAL::Nonlocal_smoothing::internal::Given_parameters&, double, const std::vector<Eigen::Vector3d>&, \
    const CGAL::Nonlocal_smoothing::internal::Neighbor_index&, std::size_t);                               \
  EXTERN template CGAL::Nonlocal_smoothing::internal::Tile_settings                                        \
  CGAL::Nonlocal_smoothing::internal::measure_tile_settings<TAG>(                                          \
    const std::vector<Eigen::Vector3d>&, std::size_t, unsigned int, unsigned int, unsigned int,            \
    CGAL::Nonlocal_smoothing::Sheet_following, double, std::optional<unsigned int>, std::optional<double>);

#ifdef CGAL_NONLOCAL_SMOOTHING_COMPILED_PIPELINES
CGAL_NONLOCAL_SMOOTHING_PIPELINES(extern, CGAL::Sequential_tag)
#ifdef CGAL_LINKED_WITH_TBB
CGAL_NONLOCAL_SMOOTHING_PIPELINES(extern, CGAL::Parallel_tag)
#endif
#endif

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_COMPILED_PIPELINES_H
