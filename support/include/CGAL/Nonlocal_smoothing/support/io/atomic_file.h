// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// Files written in full or not at all: the content goes to a temporary file next to the
// destination, which is renamed onto it once complete. No process-wide state: a program that
// wants to remove the temporary file from a signal handler passes a Temporary_file_registry of its
// own, other callers (the Python module, several threads at once) pass none.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_ATOMIC_FILE_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_ATOMIC_FILE_H

#include <CGAL/Nonlocal_smoothing/support/io/io_error.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {

// Thrown by write_file_atomically() when its `cancelled` returns true: nothing was written.
struct Write_cancelled {};

// Where a writer records the temporary file it is writing, while the file exists, so that a signal
// handler can remove it: path() is async-signal-safe. One writer at a time per registry; the
// constructor is constexpr, so a registry of static storage needs no dynamic initialisation.
class Temporary_file_registry
{
public:
  static constexpr std::size_t max_path_length = 4095;

  constexpr Temporary_file_registry() = default;
  Temporary_file_registry(const Temporary_file_registry&) = delete;
  Temporary_file_registry& operator=(const Temporary_file_registry&) = delete;

  // The temporary file being written, or nullptr.
  const char* path() const noexcept { return m_recorded.load() ? m_path : nullptr; }

  // Records `path` (at most max_path_length characters; false if longer: nothing recorded).
  bool record(const std::string& path) noexcept;
  void clear() noexcept { m_recorded.store(false); }

private:
  static_assert(std::atomic<bool>::is_always_lock_free, "path() is read in signal handlers");
  char m_path[max_path_length + 1] = {};
  std::atomic<bool> m_recorded{false};
};

// Writes to a temporary file in the directory of `path`, then renames it onto `path`, so `path`
// either keeps its old content or gets the complete new one; `write` writes the content (false:
// the stream failed). When `path` is a symbolic link (even a dangling one), the file it points to
// is written that way and the link stays. The temporary file gets the mode of the file it
// replaces, or that of a new file. Throws Io_error on failure, after removing the temporary file.
// If `cancelled` returns true once the file is written, the temporary file is removed and
// Write_cancelled is thrown instead of renaming. `registry`, if given, holds the temporary file's
// path while it exists.
void write_file_atomically(const std::string& path, const std::function<bool(std::ostream&)>& write,
                           const std::function<bool()>& cancelled = {},
                           Temporary_file_registry* registry = nullptr);

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_ATOMIC_FILE_H
