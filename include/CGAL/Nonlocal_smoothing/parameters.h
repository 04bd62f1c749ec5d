// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_PARAMETERS_H
#define CGAL_NONLOCAL_SMOOTHING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <cstddef>

namespace CGAL {
namespace Nonlocal_smoothing {

/// \ingroup PkgNonlocalSmoothingRef
/// How similar-patch sets evolve over iterations (Section "Iteration Schemes" of the paper).
enum class Iteration_scheme
{
  /// Scheme 1: descriptors and similar sets are recomputed on the updated points at every iteration.
  RECOMPUTE_SIMILAR_PATCHES = 1,
  /// Scheme 2: the similar sets found in the first iteration are reused by the later ones
  /// (patches, canonical frames and flips are still recomputed on the updated points).
  REUSE_FIRST_SEARCH = 2
};

/// \ingroup PkgNonlocalSmoothingRef
/// The axes in which a patch is written before its robust PCA. The \f$\ell_1\f$ norm of RPCA's sparse
/// part depends on the axes, so descriptors computed on the input's axes change when the input is
/// rotated; in the patch's own principal axes they do not.
enum class Descriptor_frame
{
  /// The patch's principal axes (eigenvectors of its covariance): rotation-invariant descriptors.
  PRINCIPAL_AXES,
  /// The input's coordinate axes, as the paper's description and the reference implementation.
  INPUT_AXES
};

/// \ingroup PkgNonlocalSmoothingRef
/// Which filter `CGAL::nonlocal_position_smooth_point_set()` runs.
enum class Variant
{
  /// The default: patches' PCA frames oriented by minimum-spanning-tree propagation, sign-aware
  /// height-ring descriptors, a local quadric fit corrected by the similarity-weighted mean residual
  /// of peer patches from a window of nearby points, moves along the normal only; the noise level is
  /// estimated from the data, so no threshold is needed.
  IMPROVED,
  /// The paper's filter: RPCA singular-value descriptors, similar patches within \f$\theta\f$, octant
  /// flips, the mean of the aligned central points in canonical space.
  PAPER
};

/// \ingroup PkgNonlocalSmoothingRef
/// Whether the improved variant's quadric fits follow each point's own sheet (weights on the
/// residuals that leave out the other side of a wall thinner than the patch) or fit every patch
/// point alike.
enum class Sheet_following
{
  /// The default: chosen from the data. The fits follow the sheets unless the noise measured on
  /// the cloud is well above the point spacing (`doc/design_notes.md`, "Noise above the spacing"):
  /// there the two sides of a wall cannot be told apart, and weights of the residuals only add
  /// variance. A cloud made mostly of parts thinner or sharper than a few noise sigmas keeps them
  /// even there: its plain fits over the default patch would mix the parts.
  FROM_DATA,
  /// Always follow the point's own sheet.
  ALWAYS,
  /// Never: the plain least-squares quadric of the whole patch.
  NEVER
};

/// \ingroup PkgNonlocalSmoothingRef
/// The default patch size \f$K\f$ for `n` points, from the paper's guidance (Experimental Setup and
/// its parameter table): \f$K \in [50, 150]\f$, larger for larger clouds; the table uses 80 around
/// 30k points, 100 around 50k, 120 above 60k-100k.
inline unsigned int default_number_of_neighbors(std::size_t n)
{
  if(n < 20000) return 50;
  if(n < 40000) return 80;
  if(n < 80000) return 100;
  return 120;
}

/// \ingroup PkgNonlocalSmoothingRef
/// The default similarity threshold \f$\theta\f$, in the frame where the input's bounding box has unit
/// diagonal: about 700 to 1000 similar patches per point on 10k-point CAD and scanned models with
/// \f$K = 50\f$ (measured by `test/test_quality_real_data.cpp`).
constexpr double default_similarity_threshold = 0.01;

/// \ingroup PkgNonlocalSmoothingRef
/// The default variant.
constexpr Variant default_variant = Variant::IMPROVED;

/// \ingroup PkgNonlocalSmoothingRef
/// The default number of iterations of a variant: 2 for the improved one (a second iteration still
/// helps, a third is flat), 1 for the paper's (a second iteration of scheme 1 makes it worse).
inline unsigned int default_number_of_iterations(Variant variant)
{
  return variant == Variant::IMPROVED ? 2u : 1u;
}

/// \ingroup PkgNonlocalSmoothingRef
/// The default peer window of the improved variant for patches of \f$K\f$ points: the \f$5K\f$ nearest
/// points (the patch's own \f$K\f$ among them, which are not used as peers). The prototype used
/// \f$2K\f$; every benchmark result of the improved variant was measured with \f$5K\f$
/// (`doc/design_notes.md` lists what is known and what is not about this choice).
inline unsigned int default_peer_window_size(unsigned int k)
{
  return 5u * k;
}

/// \cond SKIP_IN_MANUAL
namespace internal_np {

// One enum type per tag, as CGAL does in `CGAL::internal_np`: the enum type is the lookup key.
enum number_of_neighbors_t { number_of_neighbors };
enum similarity_threshold_t { similarity_threshold };
enum iteration_scheme_t { iteration_scheme };
enum rpca_traits_t { rpca_traits };
enum maximum_similar_patches_t { maximum_similar_patches };
enum variant_t { variant };
enum peer_window_size_t { peer_window_size };
enum descriptor_frame_t { descriptor_frame };
enum sheet_following_t { sheet_following };
enum wide_fit_size_t { wide_fit_size };
enum move_fraction_t { move_fraction };

} // namespace internal_np
/// \endcond

namespace parameters {

/// \cond SKIP_IN_MANUAL
namespace detail {

// Appends every parameter of `b` on top of `a`, keeping `b`'s order. A parameter pack is a chain
// `Named_function_parameters<T, Tag, Base>` whose innermost `Base` is `internal_np::No_property`.
template <typename A, typename T, typename Tag>
Named_function_parameters<T, Tag, A>
append(const A& a, const Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& b)
{
  return Named_function_parameters<T, Tag, A>(b.v, a);
}

template <typename A, typename T, typename Tag, typename Base>
auto append(const A& a, const Named_function_parameters<T, Tag, Base>& b)
{
  auto inner = append(a, static_cast<const Base&>(b));
  return Named_function_parameters<T, Tag, decltype(inner)>(b.v, inner);
}

} // namespace detail
/// \endcond

/// \ingroup PkgNonlocalSmoothingRef
/// Concatenates named-parameter packs, so that this package's parameters (which CGAL 5.5's
/// `Named_function_parameters` cannot chain as members) combine with CGAL's:
/// `combine(CGAL::parameters::point_map(pm).number_of_iterations(2), similarity_threshold(0.02))`.
template <typename NP>
const NP& combine(const NP& np) { return np; }

template <typename NP1, typename NP2, typename... NPs>
auto combine(const NP1& np1, const NP2& np2, const NPs&... nps)
{
  return combine(detail::append(np1, np2), nps...);
}

#define CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(TAG)                                          \
  template <typename T>                                                                      \
  Named_function_parameters<T, internal_np::TAG##_t> TAG(const T& t)                         \
  {                                                                                          \
    return Named_function_parameters<T, internal_np::TAG##_t>(t);                            \
  }                                                                                          \
  template <typename T, typename NP_T, typename NP_Tag, typename NP_Base>                    \
  Named_function_parameters<T, internal_np::TAG##_t, Named_function_parameters<NP_T, NP_Tag, NP_Base> > \
  TAG(const T& t, const Named_function_parameters<NP_T, NP_Tag, NP_Base>& base)              \
  {                                                                                          \
    return Named_function_parameters<T, internal_np::TAG##_t,                                \
                                     Named_function_parameters<NP_T, NP_Tag, NP_Base> >(t, base); \
  }

/// \name Parameters of this package
/// Each function has a second overload taking an existing pack as last argument and appending
/// to it; the result can then be chained with CGAL's member functions, e.g.
/// `similarity_threshold(0.02).number_of_iterations(2).point_map(pm)`.
/// @{
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(number_of_neighbors)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(similarity_threshold)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(iteration_scheme)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(rpca_traits)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(maximum_similar_patches)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(variant)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(peer_window_size)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(descriptor_frame)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(sheet_following)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(wide_fit_size)
CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER(move_fraction)
/// @}

#undef CGAL_NONLOCAL_SMOOTHING_ADD_PARAMETER

} // namespace parameters
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_PARAMETERS_H
