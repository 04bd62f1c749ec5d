// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_COMMAND_LINE_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_COMMAND_LINE_H

#include <nonlocal_smooth_tool/io.h>
#include <nonlocal_smooth_tool/progress.h>

#include <functional>
#include <iostream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace nonlocal_smooth_tool {

// What differs between the programs that run the tool's command line (the nonlocal_smooth tool,
// `python3 -m cgal_nonlocal_smoothing`): their names, streams, progress display and interrupts.
// Options, checks, file handling, messages and exit codes are the same.
struct Front_end
{
  std::string name = "nonlocal_smooth";        // before every message: "NAME: error: ..."
  std::string usage_name = "nonlocal_smooth";  // as the user types it, in --help
  std::ostream* out = &std::cout;              // --help, --version, the summary
  std::ostream* err = &std::cerr;              // warnings, errors, the progress of a run
  // The progress display of a run; `enabled` is false with --quiet.
  std::function<std::unique_ptr<Progress_display>(bool enabled)> make_progress;
  // True once the user asked to stop (Ctrl-C): the run stops and writes nothing.
  std::function<bool()> interrupt_requested;
  // Called once the arguments are checked, before the input is read (may be empty).
  std::function<void()> install_interrupt_handler;
  // Where the run records its temporary output file while it exists, for the front end's signal
  // handler (the tool's); null: not recorded (the Python module, which handles no signal itself).
  Temporary_file_registry* temporary_files = nullptr;
};

// Runs `nonlocal_smooth ARGS...` (see usage_text()): reads INPUT, smooths, writes OUTPUT atomically
// (a temporary file renamed at the end; INPUT never overwritten but with --in-place). Returns the
// exit code: 0 success, 1 runtime error, 2 usage error, 130 interrupted; messages go to f.err.
int run_command_line(const std::vector<std::string>& args, const Front_end& f);

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_COMMAND_LINE_H
