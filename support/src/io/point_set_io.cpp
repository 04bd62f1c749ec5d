// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>
#include <CGAL/Nonlocal_smoothing/support/io/ply_header_check.h>

#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/read_ply_points.h>
#include <CGAL/Point_set_3/IO/OFF.h>
#include <CGAL/Point_set_3/IO/PLY.h>
#include <CGAL/Point_set_3/IO/XYZ.h>

#include <boost/function_output_iterator.hpp>
#include <boost/iostreams/filter/newline.hpp>
#include <boost/iostreams/filtering_stream.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>

#include <sys/stat.h>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {
namespace {

// The output iterator's function of Ply_point_stream::for_each_point(): a named type, so that CGAL's
// reader can be told the type of the values it receives (below).
struct Point_visitor
{
  std::function<void(const Point_3&)> f;
  void operator()(const Point_3& p) const { f(p); }
};

using Index = Point_set::Index;

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

[[noreturn]] void malformed(const std::string& path, const char* format, const std::string& what)
{
  throw Io_error("cannot read " + in_quotes(path) + ": malformed " + format + " file (" + what + ")");
}

// Opens for reading, with messages for the usual reasons it cannot be done; `size` gets the file's size.
std::ifstream open_input(const std::string& path, std::uint64_t& size)
{
  struct stat st;
  if(::stat(path.c_str(), &st) != 0)
    throw Io_error("cannot read " + in_quotes(path) + ": " + std::strerror(errno));
  if(S_ISDIR(st.st_mode))
    throw Io_error("cannot read " + in_quotes(path) + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Io_error("cannot read " + in_quotes(path) + ": " + std::strerror(errno));
  if(st.st_size == 0)
    throw Io_error("cannot read " + in_quotes(path) + ": the file is empty");
  size = std::uint64_t(st.st_size);
  return in;
}

// Editors on Windows start UTF-8 text with a byte order mark, which no reader expects: skip it.
// Kept on every CGAL version: CGAL 5.5's readers take the mark for data, and skipping it first is
// harmless to a reader that would skip it itself.
void skip_utf8_bom(std::istream& in)
{
  char bom[3] = {0, 0, 0};
  if(!in.read(bom, 3) || std::memcmp(bom, "\xEF\xBB\xBF", 3) != 0)
  {
    in.clear();
    in.seekg(0);
  }
}

// Bytes from the current position of `in` to the end of a file of `size` bytes.
std::uint64_t bytes_left(std::istream& in, std::uint64_t size)
{
  const std::streamoff pos = in.tellg();
  return pos < 0 || std::uint64_t(pos) > size ? 0 : size - std::uint64_t(pos);
}

// Every coordinate finite: CGAL's readers take what the stream gives.
void check_finite(const std::string& path, const Point_set& points)
{
  std::size_t n = 0;
  for(Index i : points)
  {
    const Point_3& p = points.point(i);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Io_error("cannot read " + in_quotes(path) + ": point " + std::to_string(n) + " has a non-finite coordinate");
    ++n;
  }
}

// CGAL's read_XYZ() says why it stopped on std::cerr only, always (in 5.5 it takes no verbose
// parameter, nor in the upstream versions found), and that message goes into the error. The
// only reader whose message is captured: CGAL's other readers print nothing once this library's
// checks have passed. Swapping std::cerr's buffer is process-wide, hence the mutex.
class Cerr_capture
{
public:
  Cerr_capture() : m_lock(mutex()), m_old(std::cerr.rdbuf(m_text.rdbuf())) {}
  ~Cerr_capture() { std::cerr.rdbuf(m_old); }
  Cerr_capture(const Cerr_capture&) = delete;
  Cerr_capture& operator=(const Cerr_capture&) = delete;
  std::string text() const
  {
    std::string t = m_text.str();
    while(!t.empty() && std::isspace(static_cast<unsigned char>(t.back())))
      t.pop_back();
    return t.compare(0, 6, "Error ") == 0 ? t.substr(6) : t;
  }

private:
  static std::mutex& mutex()
  {
    static std::mutex m;
    return m;
  }

  std::lock_guard<std::mutex> m_lock;
  std::ostringstream m_text;
  std::streambuf* m_old;
};

// ---------------------------------------------------------------- XYZ / PWN
// CGAL's reader ("x y z [nx ny nz]" per line, '#' comments, an optional point count first). It
// ignores values after the normal; the first point line tells whether there are any, so that the
// tool can say they are not kept.
std::size_t values_on_first_point_line(std::istream& in)
{
  const std::streamoff start = in.tellg();
  std::string line;
  std::size_t values = 0;
  for(bool first = true; values == 0 && std::getline(in, line); first = false)
  {
    std::istringstream iss(line);
    std::string t;
    while(iss >> t && t[0] != '#')
      ++values;
    if(first && values == 1)
      values = 0;   // the optional point count
  }
  in.clear();
  in.seekg(start);
  return values;
}

void read_xyz(const std::string& path, const char* format, std::istream& in, Point_set& points, Read_info& info)
{
  const std::size_t values = values_on_first_point_line(in);
  // CGAL 5.5's reader trims spaces only, so it takes the '\r' of a Windows line end for a value on
  // a blank line: lines are read through Boost's newline filter. Known in 5.5, no upstream fix
  // found: recheck on upgrade (the filter is harmless to a reader that handles '\r' itself).
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(5, 6, 0)
#pragma message("CGAL newer than 5.5: recheck whether read_XYZ() still needs the newline filter (point_set_io.cpp)")
#endif
  boost::iostreams::filtering_istream lines;
  lines.push(boost::iostreams::newline_filter(boost::iostreams::newline::posix));
  lines.push(in);
  bool ok = false;
  std::string why;
  {
    Cerr_capture capture;
    ok = CGAL::IO::read_XYZ(lines, points);
    why = capture.text();
  }
  if(!ok || lines.bad() || in.bad())
    malformed(path, format, why.empty() ? "read error" : why);
  if(values > 6)
    info.dropped.push_back("columns 7 to " + std::to_string(values) + " (" + format + " holds x y z [nx ny nz])");
  check_finite(path, points);
}

// ---------------------------------------------------------------- OFF
// CGAL's OFF scanner (every variant of the header, ASCII and binary), vertices and normals only.
// Faces are not point data and vertex colours are not read: CGAL 5.5's scan_color() indexes past
// the values of an ASCII line holding fewer colour values than the header implies (upstream's
// Stream_support/include/CGAL/IO/OFF/File_scanner_OFF.h indexes them unchecked still). Both are
// reported as dropped. Counts the file cannot hold are refused before anything is reserved.
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(5, 6, 0)
#pragma message("CGAL newer than 5.5: recheck whether File_scanner_OFF::scan_color() checks its values (point_set_io.cpp)")
#endif
// CGAL 5.5's OFF header reader doubles the edge count in an int (a signed overflow, undefined
// behaviour, for counts beyond 2^30 in magnitude). The count is not point data: one that large is
// refused before the header reaches CGAL. Kept on every CGAL version: no point file needs such a
// count, and the refusal is the tool's message.
void check_off_edge_count(const std::string& path, std::istream& in)
{
  const std::streamoff start = in.tellg();
  std::vector<std::string> tokens;   // keyword, [dimension], vertices, faces, edges
  std::string line;
  bool binary = false;
  while(tokens.size() < 5 && !binary && std::getline(in, line))
  {
    std::istringstream iss(line.substr(0, line.find('#')));
    for(std::string t; tokens.size() < 5 && iss >> t;)
      tokens.push_back(t);
    binary = tokens.size() >= 2 && tokens[1] == "BINARY";
  }
  const bool skeleton = !tokens.empty() && tokens[0].size() >= 4 &&
                        tokens[0].compare(tokens[0].size() - 4, 4, "SKEL") == 0;
  const std::size_t dimension = !tokens.empty() && tokens[0].find('n') != std::string::npos ? 1 : 0;
  long long edges = 0;
  if(binary && !skeleton)
  {
    // Big-endian 32-bit counts right after the header line: [dimension] vertices faces edges.
    unsigned char bytes[16];
    if(in.read(reinterpret_cast<char*>(bytes), std::streamsize(4 * (3 + dimension))))
    {
      const unsigned char* e = bytes + 4 * (2 + dimension);
      edges = std::int32_t((std::uint32_t(e[0]) << 24) | (std::uint32_t(e[1]) << 16) |
                           (std::uint32_t(e[2]) << 8) | std::uint32_t(e[3]));
    }
  }
  else if(!binary && !skeleton && tokens.size() > 3 + dimension)
    edges = std::strtoll(tokens[3 + dimension].c_str(), nullptr, 10);
  in.clear();
  in.seekg(start);
  if(edges > (1LL << 30) || edges < -(1LL << 30))
    malformed(path, "OFF", "edge count " + std::to_string(edges) + " out of range");
}

void read_off(const std::string& path, std::istream& in, std::uint64_t file_size, Point_set& points, Read_info& info)
{
  check_off_edge_count(path, in);
  CGAL::File_scanner_OFF scanner(in, false);
  if(!in)
    malformed(path, "OFF", "no [ST][C][N][4][n]OFF header with vertex, face and edge counts");
  if(scanner.n_dimensional() && scanner.dimension() != 3)
    throw Io_error("cannot read " + in_quotes(path) + ": " + std::to_string(scanner.dimension()) +
                   "-dimensional OFF, only 3 dimensions are supported");
  const std::size_t nv = scanner.size_of_vertices();
  const std::size_t values = 3 + (scanner.is_homogeneous() ? 1 : 0);
  const std::size_t per_vertex = scanner.binary() ? 4 * values * (scanner.has_normals() ? 2 : 1)
                                                  : 2 * values;
  const std::uint64_t left = bytes_left(in, file_size);
  if(nv > 0 && (nv - 1) > left / per_vertex)
    malformed(path, "OFF", "the header announces " + std::to_string(nv) + " vertices, more than the " +
                           std::to_string(left) + " bytes after it can hold");
  if(scanner.has_normals())
    points.add_normal_map();
  points.reserve(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    double x, y, z, w, nx = 0, ny = 0, nz = 0, nw = 1;
    scanner.scan_vertex(x, y, z, w);
    if(scanner.has_normals() && in)
      scanner.scan_normal(nx, ny, nz, nw);
    if(scanner.binary() && in)
    {
      unsigned char r, g, b;
      double u, t, tw;
      if(scanner.has_colors())
        scanner.scan_color(r, g, b);
      scanner.scan_texture(u, t, tw);
    }
    if(!in)
      malformed(path, "OFF", "the header announces " + std::to_string(nv) + " vertices, vertex " +
                             std::to_string(v) + " is missing or not a number");
    const Index i = *points.insert(Point_3(x / w, y / w, z / w));
    if(scanner.has_normals())
      points.normal(i) = Vector_3(nx / nw, ny / nw, nz / nw);
  }
  if(scanner.has_colors())
    info.dropped.push_back("vertex colours");
  if(scanner.size_of_facets() > 0)
    info.dropped.push_back(std::to_string(scanner.size_of_facets()) + " faces");
  check_finite(path, points);
}

// ---------------------------------------------------------------- PLY
// CGAL's reader, after the checks of ply_header_check.h (which say why they are needed).
void read_ply(const std::string& path, std::istream& in, std::uint64_t file_size, Point_set& points, Read_info& info)
{
  const std::streamoff start = in.tellg();
  ply_check::Header h;
  try
  {
    h = ply_check::read_header(in);
    const std::uint64_t data_start = file_size - bytes_left(in, file_size);
    ply_check::check_counts(h, file_size - data_start);
    if(ply_check::has_long_lists(h))
    {
      // The walk reads in the file's encoding; text mode changes nothing on POSIX systems.
      ply_check::check_list_lengths(h, in, file_size);
    }
  }
  catch(const ply_check::Error& e)
  {
    malformed(path, "PLY", e.what);
  }
  info.ply_binary = h.binary;
  info.dropped.insert(info.dropped.end(), h.dropped.begin(), h.dropped.end());

  in.clear();
  in.seekg(start);
  CGAL::IO::set_mode(in, h.binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
  if(!CGAL::IO::read_PLY(in, points, info.ply_comments))
  {
    const std::string what = h.binary ? "truncated data" : "truncated data or a value that is not a finite number";
    if(points.size() < h.vertex_count)
      malformed(path, "PLY", "vertex " + std::to_string(points.size()) + ": " + what);
    malformed(path, "PLY", what + " after the vertices");
  }
  info.ply_comments.erase(std::remove(info.ply_comments.begin(), info.ply_comments.end(), '\r'),
                          info.ply_comments.end());
  if(points.size() != h.vertex_count)
    malformed(path, "PLY", "the header announces " + std::to_string(h.vertex_count) + " vertices, read " +
                           std::to_string(points.size()));
  check_finite(path, points);
}

// ---------------------------------------------------------------- writing helpers
// Any numeric property, read as double, for the text formats.
std::function<double(Index)> numeric_property(const Point_set& points, const std::string& name)
{
  std::function<double(Index)> f;
  auto attempt = [&](auto tag) {
    using T = decltype(tag);
    if(f)
      return;
    auto r = points.property_map<T>(name);
    if(r.second)
    {
      auto map = r.first;
      f = [map](Index i) { return static_cast<double>(map[i]); };
    }
  };
  attempt(std::int8_t()); attempt(std::uint8_t()); attempt(std::int16_t()); attempt(std::uint16_t());
  attempt(std::int32_t()); attempt(std::uint32_t()); attempt(std::int64_t()); attempt(std::uint64_t());
  attempt(float()); attempt(double());
  return f;
}

std::vector<std::string> extra_properties(const Point_set& points)
{
  std::vector<std::string> names;
  for(const std::string& p : points.properties())
    if(p != "index" && p != "point" && p != "normal")
      names.push_back(p);
  return names;
}


} // namespace

std::optional<File_format> format_from_path(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  if(dot == std::string::npos)
    return std::nullopt;
  std::string ext = base.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if(ext == "ply") return File_format::PLY;
  if(ext == "xyz") return File_format::XYZ;
  if(ext == "pwn") return File_format::PWN;
  if(ext == "off") return File_format::OFF;
  return std::nullopt;
}

std::string unsupported_format_message(const std::string& path)
{
  const std::size_t dot = path.find_last_of("./");
  std::string ext = dot == std::string::npos || path[dot] == '/' ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  // CGAL reads LAS only when built with LASlib, which Debian does not package.
  if(ext == "las" || ext == "laz")
    return "LAS/LAZ files are not supported (CGAL reads them only with LASlib); convert to .ply first";
  return "unsupported extension (use .ply, .xyz, .pwn or .off)";
}

const char* format_name(File_format f)
{
  switch(f)
  {
    case File_format::PLY: return "PLY";
    case File_format::XYZ: return "XYZ";
    case File_format::PWN: return "PWN";
    case File_format::OFF: return "OFF";
  }
  return "?";
}

Read_info read_point_set_file(const std::string& path, Point_set& points)
{
  const std::optional<File_format> format = format_from_path(path);
  if(!format)
    throw Io_error("cannot read " + in_quotes(path) + ": " + unsupported_format_message(path));
  std::uint64_t size = 0;
  std::ifstream in = open_input(path, size);
  skip_utf8_bom(in);
  Read_info info;
  info.format = *format;
  switch(*format)
  {
    case File_format::PLY: read_ply(path, in, size, points, info); break;
    case File_format::XYZ: read_xyz(path, "XYZ", in, points, info); break;
    case File_format::PWN: read_xyz(path, "PWN", in, points, info); break;
    case File_format::OFF: read_off(path, in, size, points, info); break;
  }
  return info;
}

std::vector<std::string> properties_not_storable(const Point_set& points, File_format format)
{
  // CGAL's XYZ, PWN and OFF writers store the points and their normals, PLY every numeric property.
  std::vector<std::string> lost;
  for(const std::string& p : extra_properties(points))
    if(format != File_format::PLY || !numeric_property(points, p))
      lost.push_back(p);
  return lost;
}

bool write_point_set_stream(std::ostream& os, const Point_set& points, File_format format,
                            bool ply_binary, const std::string& ply_comments)
{
  // CGAL prints to std::cerr only when the stream is already bad; it stays quiet this way.
  if(!os)
    return false;
  os.precision(17);   // text round trips are exact; CGAL's writers keep the stream's precision
  bool ok = false;
  switch(format)
  {
    case File_format::PLY:
      CGAL::IO::set_mode(os, ply_binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
      ok = CGAL::IO::write_PLY(os, points, ply_comments);
      break;
    case File_format::XYZ:
    case File_format::PWN:
#if CGAL_VERSION_NR < CGAL_VERSION_NUMBER(5, 6, 0)
      // CGAL 5.5's write_XYZ() of a Point_set_3 without normals reads its missing normal map (a
      // null dereference; fixed by https://github.com/CGAL/cgal/pull/6984, merged after 5.5.1):
      // such a set is written as the range of its points, the same bytes.
      ok = points.has_normal_map() ? CGAL::IO::write_XYZ(os, points) : CGAL::IO::write_XYZ(os, points.points());
#else
      ok = CGAL::IO::write_XYZ(os, points);
#endif
      break;
    case File_format::OFF: ok = CGAL::IO::write_OFF(os, points); break;
  }
  os.flush();
  return ok && bool(os);
}

void write_point_set_file_atomically(const std::string& path, const Point_set& points, File_format format,
                                     bool ply_binary, const std::string& ply_comments,
                                     const std::function<bool()>& cancelled, Temporary_file_registry* registry)
{
  write_file_atomically(path, [&](std::ostream& os) {
    return write_point_set_stream(os, points, format, ply_binary, ply_comments);
  }, cancelled, registry);
}

namespace {

// The checks of read_ply() on the PLY file `path`, open in `in` at its start.
ply_check::Header checked_ply_header(const std::string& path, std::istream& in, std::uint64_t file_size)
{
  try
  {
    const ply_check::Header h = ply_check::read_header(in);
    ply_check::check_counts(h, bytes_left(in, file_size));
    if(ply_check::has_long_lists(h))
      ply_check::check_list_lengths(h, in, file_size);
    return h;
  }
  catch(const ply_check::Error& e)
  {
    malformed(path, "PLY", e.what);
  }
}

} // namespace

Ply_point_stream::Ply_point_stream(const std::string& path) : m_path(path)
{
  std::uint64_t file_size = 0;
  std::ifstream in = open_input(path, file_size);
  const ply_check::Header h = checked_ply_header(path, in, file_size);
  m_size = h.vertex_count;
  m_binary = h.binary;
  for(const ply_check::Element& e : h.elements)
  {
    if(!e.is_vertex())
      m_other.push_back(std::to_string(e.count) + " " + e.name + (e.count == 1 ? "" : " elements"));
    else
      for(const ply_check::Property& p : e.properties)
        if(p.name != "x" && p.name != "y" && p.name != "z")
          m_other.push_back("vertex property " + p.name);
  }
}

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL

// CGAL's PLY reader builds a value of its output iterator's value type, which a function output
// iterator does not declare.
namespace CGAL {
template <>
struct value_type_traits<boost::iterators::function_output_iterator<Nonlocal_smoothing::support::io::Point_visitor>>
{
  typedef Nonlocal_smoothing::support::io::Point_3 type;
};

namespace Nonlocal_smoothing {
namespace support {
namespace io {

void Ply_point_stream::for_each_point(const std::function<void(std::uint64_t, const Point_3&)>& f) const
{
  std::uint64_t file_size = 0;
  std::ifstream in = open_input(m_path, file_size);
  // Checked again on every pass, so that CGAL's reader, which prints to std::cerr on a header it
  // cannot parse, never sees one, even if the file was replaced since.
  const ply_check::Header h = checked_ply_header(m_path, in, file_size);
  if(h.vertex_count != m_size || h.binary != m_binary)
    throw Io_error("cannot read " + in_quotes(m_path) + ": the file changed while it was read");
  in.clear();
  in.seekg(0);
  CGAL::IO::set_mode(in, m_binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
  std::uint64_t i = 0;
  const Point_visitor visit{[&](const Point_3& p) {
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Io_error("cannot read " + in_quotes(m_path) + ": point " + std::to_string(i) + " has a non-finite coordinate");
    f(i++, p);
  }};
  const bool read = CGAL::IO::read_PLY_with_properties(in, boost::make_function_output_iterator(visit),
                                                       CGAL::IO::make_ply_point_reader(CGAL::Identity_property_map<Point_3>()));
  if(i < m_size)
    malformed(m_path, "PLY", "vertex " + std::to_string(i) + ": " +
                             (m_binary ? "truncated data" : "truncated data or a value that is not a finite number"));
  if(!read)
    malformed(m_path, "PLY", m_binary ? "truncated data after the vertices"
                                      : "truncated data or a value that is not a finite number after the vertices");
}

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL
