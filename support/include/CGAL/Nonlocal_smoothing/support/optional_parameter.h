// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Support code for tools, benchmarks and the Python module (not part of the installed package):
// named parameters passed only when the caller gave a value.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_OPTIONAL_PARAMETER_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_OPTIONAL_PARAMETER_H

#include <CGAL/Nonlocal_smoothing/parameters.h>
#include <CGAL/Nonlocal_smoothing/statistics.h>

#include <optional>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {

// Continues with `np` plus `make(*value)` if the value was given, with `np` alone otherwise: a
// parameter left out gets the library's default, whatever it is (the improved variant chooses K
// from the data, its peer window and its wide patch from K). Each optional parameter doubles the
// instantiations of the (cheap) top-level function, not of the pipelines.
template <typename T, typename Make, typename NP, typename Next>
Statistics with_optional(const std::optional<T>& value, Make make, const NP& np, Next next)
{
  if(value)
    return next(parameters::combine(np, make(*value)));
  return next(np);
}

} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_OPTIONAL_PARAMETER_H
