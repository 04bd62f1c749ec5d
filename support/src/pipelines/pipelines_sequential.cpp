// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// The sequential pipelines, compiled once for the project's programs (compiled_pipelines.h).

#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>

CGAL_NONLOCAL_SMOOTHING_PIPELINES(, CGAL::Sequential_tag)
