// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "interrupt.h"

#include <atomic>
#include <csignal>

#include <unistd.h>

namespace nonlocal_smooth_tool {
namespace {

std::atomic<bool> g_interrupted(false);
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set in a signal handler");
// Constant-initialised (its constructor is constexpr): ready before any signal can arrive.
CGAL::Nonlocal_smoothing::support::io::Temporary_file_registry g_temporary_files;

extern "C" void on_interrupt(int)
{
  if(g_interrupted.exchange(true))
  {
    // Only async-signal-safe calls here.
    if(const char* temp = g_temporary_files.path())
      ::unlink(temp);
    static const char message[] = "\nnonlocal_smooth: interrupted, output not written\n";
    (void)!::write(2, message, sizeof(message) - 1);
    ::_exit(130);
  }
}

} // namespace

void install_interrupt_handler()
{
  struct sigaction action = {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupt_requested() { return g_interrupted.load(); }

CGAL::Nonlocal_smoothing::support::io::Temporary_file_registry& interrupt_temporary_files()
{
  return g_temporary_files;
}

} // namespace nonlocal_smooth_tool
