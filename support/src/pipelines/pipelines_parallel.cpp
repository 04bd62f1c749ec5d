// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// The parallel pipelines, compiled once for the project's programs (compiled_pipelines.h).

#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>

// Without TBB the parallel pipelines do not compile (CGAL::for_each needs TBB for Parallel_tag);
// the programs then run sequentially only.
#ifdef CGAL_LINKED_WITH_TBB
CGAL_NONLOCAL_SMOOTHING_PIPELINES(, CGAL::Parallel_tag)
#endif
