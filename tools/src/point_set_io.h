// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_POINT_SET_IO_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_POINT_SET_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nonlocal_smooth_tool {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point_3, Vector_3>;

// A file that cannot be read, parsed or written: the tool prints the message and exits with code 1.
struct Io_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

enum class File_format { PLY, XYZ, PWN, OFF };

// From the extension, any letter case; empty if unsupported.
std::optional<File_format> format_from_path(const std::string& path);
const char* format_name(File_format f);
// Why `path` cannot be read or written, for an extension format_from_path() does not know.
std::string unsupported_format_message(const std::string& path);

// What was read besides the points, to write the result the same way.
struct Read_info
{
  File_format format = File_format::PLY;
  bool ply_binary = false;
  std::string ply_comments;
  std::vector<std::string> dropped;   // parts of the input that cannot be kept (PLY faces, ...)
};

// Reads any supported format into `points` (which must be empty), with CGAL's readers: PLY
// properties become property maps under their own name and type; XYZ/PWN give points and normals,
// OFF points and normals (colours and faces are reported in Read_info::dropped, as are XYZ columns
// after the normal). Throws Io_error for a missing, unreadable or malformed file and for non-finite
// coordinates.
Read_info read_point_set_file(const std::string& path, Point_set& points);

// Names of the properties of `points` that `format` cannot store (they would be lost).
std::vector<std::string> properties_not_storable(const Point_set& points, File_format format);

// Writes `points` to `os` in `format` with CGAL's writers (XYZ, PWN and OFF store points and
// normals, PLY every numeric property). Doubles are written with 17 significant digits, so text
// round trips are exact. Returns false if the stream failed.
bool write_point_set_stream(std::ostream& os, const Point_set& points, File_format format,
                            bool ply_binary, const std::string& ply_comments);

// Writes to a temporary file in the directory of `path`, then renames it onto `path`, so `path`
// either keeps its old content or gets the complete new one. When `path` is a symbolic link (even
// a dangling one), the file it points to is written that way and the link stays. Throws Io_error on failure, after
// removing the temporary file. If `cancelled` returns true once the file is written, the temporary
// file is removed and Write_cancelled is thrown instead of renaming.
struct Write_cancelled {};
void write_point_set_file_atomically(const std::string& path, const Point_set& points, File_format format,
                                     bool ply_binary, const std::string& ply_comments,
                                     const std::function<bool()>& cancelled = {});

// Writes to `path` as write_point_set_file_atomically() does, the content coming from `write`
// (false: the stream failed).
void write_file_atomically(const std::string& path, const std::function<bool(std::ostream&)>& write,
                           const std::function<bool()>& cancelled = {});

// A PLY file read point by point, for clouds that need not fit in memory: the header is checked as
// read_point_set_file() checks it, and for_each_point() streams the vertices' x, y, z through
// CGAL's reader, as many times as needed.
class Ply_point_stream
{
public:
  // Throws Io_error for a missing, unreadable or malformed file.
  explicit Ply_point_stream(const std::string& path);

  std::uint64_t size() const { return m_size; }
  bool binary() const { return m_binary; }
  // What the file holds besides the vertices' x, y, z (other vertex properties, other elements).
  const std::vector<std::string>& other_contents() const { return m_other; }

  // Calls f(i, p) for the vertices i = 0, 1, ... in order. Throws Io_error on truncated data or a
  // non-finite coordinate.
  void for_each_point(const std::function<void(std::uint64_t, const Point_3&)>& f) const;

private:
  std::string m_path;
  std::uint64_t m_size = 0;
  bool m_binary = false;
  std::vector<std::string> m_other;
};

// The temporary file being written, or empty: lets a signal handler remove it.
const char* temporary_file_being_written();

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_POINT_SET_IO_H
