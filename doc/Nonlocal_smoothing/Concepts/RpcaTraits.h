/*!
\ingroup PkgNonlocalSmoothingConcepts
\cgalConcept

The concept `RpcaTraits` describes the robust principal component analysis used by
`CGAL::nonlocal_position_smooth_point_set()` to compute patch descriptors: the decomposition of a
centred \f$3 \times K\f$ patch \f$M\f$ (one point per column) into a low-rank part \f$L\f$ and a sparse
part \f$S\f$ with \f$M = L + S\f$ (Principal Component Pursuit,
\f$\min \|L\|_* + \lambda \|S\|_1\f$), and the singular values of \f$L\f$, which form the descriptor.

A model is passed with the named parameter
`CGAL::Nonlocal_smoothing::parameters::rpca_traits()`. It is copied once per call and used
concurrently from several threads when `CGAL::Parallel_tag` is used: `decompose()` must be `const`
and must not modify shared state. The descriptors, hence the similar sets, are only as deterministic
as `decompose()`.

\cgalHasModel `CGAL::Eigen_rpca_traits`

\sa \ref Nonlocal_smoothing_descriptor
*/
class RpcaTraits
{
public:

/// \name Types
/// @{

/*!
The number type of the matrices and singular values, convertible to `double`.
*/
typedef unspecified_type FT;

/*!
Dense matrix with 3 rows and a dynamic number of columns. The filter writes the centred patch into
it through the interface of `Eigen::Matrix<double, 3, Eigen::Dynamic>` (it must be that type or
assignable from it).
*/
typedef unspecified_type Matrix;

/*!
The result of a decomposition. Only the member `singular_values` is required by the filter;
`CGAL::Eigen_rpca_traits::Result` also returns \f$L\f$, \f$S\f$ and convergence information.
*/
struct Result
{
  /// The three singular values of the low-rank part \f$L\f$, in decreasing order,
  /// accessible with `operator[]` (indices 0, 1, 2) and convertible to `double`.
  std::array<FT, 3> singular_values;
};

/// @}

/// \name Creation
/// @{

/*!
Default constructor: the filter uses it when no `rpca_traits` named parameter is given.
A model must also be copy constructible.
*/
RpcaTraits();

/// @}

/// \name Operations
/// @{

/*!
Decomposes the centred patch `m` (\f$3 \times K\f$, \f$K \geq 3\f$, finite entries, possibly
all zero or rank-deficient) into low-rank and sparse parts. The singular values must be finite and
non-negative for every such input: a zero patch yields zero singular values.
*/
Result decompose(const Matrix& m) const;

/// @}

}; /* end RpcaTraits */
