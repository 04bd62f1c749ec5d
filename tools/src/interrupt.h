// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_INTERRUPT_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_INTERRUPT_H

#include <CGAL/Nonlocal_smoothing/support/io/atomic_file.h>

namespace nonlocal_smooth_tool {

// Ctrl-C (SIGINT) and SIGTERM only set a flag the first time, so that the algorithm's callback can
// stop it and the tool can exit cleanly; a second signal removes the temporary output file
// recorded in interrupt_temporary_files(), if any, and exits at once with code 130.
void install_interrupt_handler();
bool interrupt_requested();

// The tool's one record of the temporary file it is writing, read by the signal handler.
CGAL::Nonlocal_smoothing::support::io::Temporary_file_registry& interrupt_temporary_files();

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_INTERRUPT_H
