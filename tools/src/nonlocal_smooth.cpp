// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// nonlocal_smooth INPUT OUTPUT [options]: the command-line front end of
// CGAL::nonlocal_position_smooth_point_set(). See `nonlocal_smooth --help` and tools/README.md.

#include <nonlocal_smooth_tool/command_line.h>
#include "interrupt.h"
#include <nonlocal_smooth_tool/progress.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace T = nonlocal_smooth_tool;

int main(int argc, char** argv)
{
  T::Front_end f;
  f.make_progress = [](bool enabled) -> std::unique_ptr<T::Progress_display> {
    return std::make_unique<T::Progress_reporter>(std::cerr, enabled, T::Progress_reporter::is_terminal(2));
  };
  f.interrupt_requested = T::interrupt_requested;
  f.install_interrupt_handler = T::install_interrupt_handler;
  f.temporary_files = &T::interrupt_temporary_files();
  return T::run_command_line(std::vector<std::string>(argv + 1, argv + argc), f);
}
