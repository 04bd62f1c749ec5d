// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// Point sets read from and written to PLY, XYZ, PWN and OFF files with CGAL's readers and
// writers, after the checks that CGAL 5.5's readers need on untrusted input. Every function may be
// called from several threads at once on different files.

#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_POINT_SET_IO_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_POINT_SET_IO_H

#include <CGAL/Nonlocal_smoothing/support/io/atomic_file.h>
#include <CGAL/Nonlocal_smoothing/support/io/io_error.h>
#include <CGAL/Nonlocal_smoothing/support/io/point_set.h>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {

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

// Writes `points` to `path` as write_point_set_stream() does, through write_file_atomically()
// (atomic_file.h): `path` keeps its old content or gets the complete new one.
void write_point_set_file_atomically(const std::string& path, const Point_set& points, File_format format,
                                     bool ply_binary, const std::string& ply_comments,
                                     const std::function<bool()>& cancelled = {},
                                     Temporary_file_registry* registry = nullptr);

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

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_SUPPORT_IO_POINT_SET_IO_H
