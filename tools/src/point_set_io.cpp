// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include "point_set_io.h"
#include "ply_header_check.h"

#include <CGAL/IO/PLY.h>
#include <CGAL/Point_set_3/IO/PLY.h>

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
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace nonlocal_smooth_tool {
namespace {

using Index = Point_set::Index;

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

std::vector<std::string> split_whitespace(const std::string& line)
{
  std::vector<std::string> tokens;
  std::istringstream iss(line);
  std::string t;
  while(iss >> t)
    tokens.push_back(t);
  return tokens;
}

void strip_cr(std::string& line)
{
  if(!line.empty() && line.back() == '\r')
    line.pop_back();
}

// strtod also accepts "nan" and "inf", which we want to report as non-finite, not as garbage.
bool parse_number(const std::string& token, double& v)
{
  char* end = nullptr;
  v = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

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

void add_point(Point_set& points, const std::vector<double>& v, bool with_normal)
{
  Index i = *points.insert(Point_3(v[0], v[1], v[2]));
  if(with_normal)
    points.normal(i) = Vector_3(v[3], v[4], v[5]);
}

// ---------------------------------------------------------------- XYZ / PWN
// Lines "x y z [nx ny nz [more...]]"; '#' comments, blank lines and an optional first line holding
// only the point count are skipped, as CGAL's reader does. Unlike CGAL's reader, columns after the
// normal are kept ("column_7", ...), and every line must have as many values as the first one.
constexpr std::size_t max_xyz_columns = 256;

void read_xyz(const std::string& path, const char* format, std::istream& in, Point_set& points)
{
  std::string line;
  std::size_t line_number = 0, columns = 0;
  std::vector<Point_set::Property_map<double> > extra;
  std::vector<double> values;
  bool first_data_line = true;
  while(std::getline(in, line))
  {
    ++line_number;
    strip_cr(line);
    const std::vector<std::string> tokens = split_whitespace(line);
    if(tokens.empty() || tokens[0][0] == '#')
      continue;
    values.resize(tokens.size());
    for(std::size_t t = 0; t < tokens.size(); ++t)
      if(!parse_number(tokens[t], values[t]))
        malformed(path, format, "line " + std::to_string(line_number) + ": " + in_quotes(tokens[t]) + " is not a number");
    if(first_data_line)
    {
      first_data_line = false;
      if(tokens.size() == 1 && tokens[0].find_first_not_of("0123456789") == std::string::npos)
      {
        first_data_line = true;   // the optional point count
        continue;
      }
      columns = tokens.size();
      if(columns < 3 || columns == 4 || columns == 5)
        malformed(path, format, "line " + std::to_string(line_number) + ": " + std::to_string(columns) +
                                " values, expected x y z [nx ny nz [...]]");
      // Each column becomes a property map, found by name in a list: thousands would take hours.
      if(columns > max_xyz_columns)
        malformed(path, format, "line " + std::to_string(line_number) + ": " + std::to_string(columns) +
                                " values, more than the " + std::to_string(max_xyz_columns) + " columns supported");
      if(columns >= 6)
        points.add_normal_map();
      for(std::size_t c = 6; c < columns; ++c)
        extra.push_back(points.add_property_map<double>("column_" + std::to_string(c + 1), 0.).first);
    }
    else if(tokens.size() != columns)
      malformed(path, format, "line " + std::to_string(line_number) + ": " + std::to_string(tokens.size()) +
                              " values, the first point line has " + std::to_string(columns));
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(values[c]))
        throw Io_error("cannot read " + in_quotes(path) + ": line " + std::to_string(line_number) +
                       ": non-finite coordinate " + in_quotes(tokens[c]));
    add_point(points, values, columns >= 6);
    const Index i = *(points.end() - 1);
    for(std::size_t c = 6; c < columns; ++c)
      extra[c - 6][i] = values[c];
  }
  if(in.bad())
    throw Io_error("cannot read " + in_quotes(path) + ": read error");
}

// ---------------------------------------------------------------- OFF
// The vertex part of [C][N]OFF: "x y z [nx ny nz] [r g b [a]]" on one line per vertex.
// Faces are not point data; they are reported as dropped.
void read_off(const std::string& path, std::istream& in, std::uint64_t file_size, Point_set& points, Read_info& info)
{
  std::string line;
  std::size_t line_number = 0;
  auto next_tokens = [&](std::vector<std::string>& tokens) {
    while(std::getline(in, line))
    {
      ++line_number;
      strip_cr(line);
      line = line.substr(0, line.find('#'));
      tokens = split_whitespace(line);
      if(!tokens.empty())
        return true;
    }
    return false;
  };
  auto where = [&] { return "line " + std::to_string(line_number); };

  std::vector<std::string> tokens;
  if(!next_tokens(tokens))
    malformed(path, "OFF", "no header");
  const std::string signature = tokens[0];
  const std::size_t off_pos = signature.rfind("OFF");
  if(off_pos == std::string::npos || off_pos + 3 != signature.size())
    malformed(path, "OFF", where() + ": expected OFF, NOFF, COFF or CNOFF, got " + in_quotes(signature));
  const std::string prefix = signature.substr(0, off_pos);
  if(prefix.find_first_not_of("CN") != std::string::npos)
    throw Io_error("cannot read " + in_quotes(path) + ": unsupported OFF variant " + in_quotes(signature));
  const bool with_normals = prefix.find('N') != std::string::npos;
  const bool with_colours = prefix.find('C') != std::string::npos;

  tokens.erase(tokens.begin());
  if(tokens.empty() && !next_tokens(tokens))
    malformed(path, "OFF", "missing vertex and face counts");
  double counts[3] = {0, 0, 0};
  if(tokens.size() < 2 || tokens.size() > 3)
    malformed(path, "OFF", where() + ": expected 'vertices faces edges'");
  for(std::size_t t = 0; t < tokens.size(); ++t)
    if(!parse_number(tokens[t], counts[t]) || counts[t] < 0 || counts[t] != std::floor(counts[t]) || counts[t] > 1e12)
      malformed(path, "OFF", where() + ": " + in_quotes(tokens[t]) + " is not a count");
  const std::size_t nv = static_cast<std::size_t>(counts[0]);
  const std::size_t nf = static_cast<std::size_t>(counts[1]);
  const std::size_t base = with_normals ? 6 : 3;
  // A vertex line holds at least `base` values of one digit and a separator each: a count the file
  // cannot hold is refused before anything is reserved for it.
  const std::uint64_t left = bytes_left(in, file_size);
  if(nv > 0 && (nv - 1) > left / (2 * base))
    malformed(path, "OFF", "the header announces " + std::to_string(nv) + " vertices, more than the " +
                           std::to_string(left) + " bytes after it can hold");

  if(with_normals)
    points.add_normal_map();
  std::size_t colours = 0;
  std::vector<Point_set::Property_map<double> > colour_maps;
  points.reserve(nv);
  std::vector<double> values;
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(!next_tokens(tokens))
      malformed(path, "OFF", "the header announces " + std::to_string(nv) + " vertices, the file has " + std::to_string(v));
    values.resize(tokens.size());
    for(std::size_t t = 0; t < tokens.size(); ++t)
      if(!parse_number(tokens[t], values[t]))
        malformed(path, "OFF", where() + ": " + in_quotes(tokens[t]) + " is not a number");
    if(v == 0 && with_colours)
    {
      colours = tokens.size() > base ? tokens.size() - base : 0;
      if(colours != 3 && colours != 4)
        malformed(path, "OFF", where() + ": expected 3 or 4 colour values");
      const char* names[4] = {"red", "green", "blue", "alpha"};
      for(std::size_t c = 0; c < colours; ++c)
        colour_maps.push_back(points.add_property_map<double>(names[c], 0.).first);
    }
    if(tokens.size() != base + colours)
      malformed(path, "OFF", where() + ": " + std::to_string(tokens.size()) + " values, expected " +
                             std::to_string(base + colours));
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(values[c]))
        throw Io_error("cannot read " + in_quotes(path) + ": " + where() + ": non-finite coordinate " + in_quotes(tokens[c]));
    add_point(points, values, with_normals);
    const Index i = *(points.end() - 1);
    for(std::size_t c = 0; c < colours; ++c)
      colour_maps[c][i] = values[base + c];
  }
  if(nf > 0)
    info.dropped.push_back(std::to_string(nf) + " faces");
  if(in.bad())
    throw Io_error("cannot read " + in_quotes(path) + ": read error");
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
  std::size_t n = 0;
  for(Index i : points)
  {
    const Point_3& p = points.point(i);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Io_error("cannot read " + in_quotes(path) + ": vertex " + std::to_string(n) + " has a non-finite coordinate");
    ++n;
  }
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

// The "column_7", "column_8", ... properties, in order, as long as they are contiguous.
std::vector<std::string> xyz_columns(const Point_set& points)
{
  std::vector<std::string> columns;
  if(!points.has_normal_map())
    return columns;
  const std::vector<std::string> extra = extra_properties(points);
  for(std::size_t c = 7;; ++c)
  {
    const std::string name = "column_" + std::to_string(c);
    if(std::find(extra.begin(), extra.end(), name) == extra.end() || !numeric_property(points, name))
      return columns;
    columns.push_back(name);
  }
}

std::vector<std::string> off_colours(const Point_set& points)
{
  std::vector<std::string> colours;
  for(const char* name : {"red", "green", "blue", "alpha"})
  {
    if(!numeric_property(points, name))
      break;
    colours.push_back(name);
  }
  if(colours.size() < 3)
    colours.clear();
  return colours;
}

void write_text_values(std::ostream& os, const Point_set& points, Index i,
                       const std::vector<std::function<double(Index)> >& extra)
{
  const Point_3& p = points.point(i);
  os << p.x() << ' ' << p.y() << ' ' << p.z();
  if(points.has_normal_map())
  {
    const Vector_3& n = points.normal(i);
    os << ' ' << n.x() << ' ' << n.y() << ' ' << n.z();
  }
  for(const auto& f : extra)
    os << ' ' << f(i);
  os << '\n';
}

std::vector<std::function<double(Index)> > getters(const Point_set& points, const std::vector<std::string>& names)
{
  std::vector<std::function<double(Index)> > g;
  for(const std::string& n : names)
    g.push_back(numeric_property(points, n));
  return g;
}

char g_temporary_path[4096] = {0};

// The file that `path` names once symbolic links are followed, existing or not (a dangling link
// names the file it would create). Throws Io_error on a loop.
std::string link_target(std::string path)
{
  for(int hops = 0; hops < 40; ++hops)
  {
    struct stat st;
    if(::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode))
      return path;
    std::vector<char> buffer(std::size_t(st.st_size > 0 ? st.st_size : 255) + 1);
    const ssize_t n = ::readlink(path.c_str(), buffer.data(), buffer.size());
    if(n < 0 || std::size_t(n) >= buffer.size())
      throw Io_error("cannot write " + in_quotes(path) + ": cannot read the symbolic link");
    const std::string target(buffer.data(), std::size_t(n));
    const std::size_t slash = path.find_last_of('/');
    path = target[0] == '/' || slash == std::string::npos ? target : path.substr(0, slash + 1) + target;
  }
  throw Io_error("cannot write " + in_quotes(path) + ": too many levels of symbolic links");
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
    case File_format::XYZ: read_xyz(path, "XYZ", in, points); break;
    case File_format::PWN: read_xyz(path, "PWN", in, points); break;
    case File_format::OFF: read_off(path, in, size, points, info); break;
  }
  return info;
}

std::vector<std::string> properties_not_storable(const Point_set& points, File_format format)
{
  std::vector<std::string> kept;
  if(format == File_format::PLY)
  {
    for(const std::string& p : extra_properties(points))
      if(numeric_property(points, p))
        kept.push_back(p);
  }
  else if(format == File_format::OFF)
    kept = off_colours(points);
  else
    kept = xyz_columns(points);
  std::vector<std::string> lost;
  for(const std::string& p : extra_properties(points))
    if(std::find(kept.begin(), kept.end(), p) == kept.end())
      lost.push_back(p);
  return lost;
}

bool write_point_set_stream(std::ostream& os, const Point_set& points, File_format format,
                            bool ply_binary, const std::string& ply_comments)
{
  os.precision(17);
  if(format == File_format::PLY)
  {
    CGAL::IO::set_mode(os, ply_binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
    // CGAL prints to std::cerr only when the stream is already bad; it stays quiet this way.
    if(!os || !CGAL::IO::write_PLY(os, points, ply_comments, CGAL::parameters::stream_precision(17)))
      return false;
  }
  else if(format == File_format::OFF)
  {
    const std::vector<std::string> colours = off_colours(points);
    os << (colours.empty() ? "" : "C") << (points.has_normal_map() ? "N" : "") << "OFF\n"
       << points.size() << " 0 0\n";
    const auto g = getters(points, colours);
    for(Index i : points)
      write_text_values(os, points, i, g);
  }
  else
  {
    const auto g = getters(points, xyz_columns(points));
    for(Index i : points)
      write_text_values(os, points, i, g);
  }
  os.flush();
  return bool(os);
}

void write_point_set_file_atomically(const std::string& link_path, const Point_set& points, File_format format,
                                     bool ply_binary, const std::string& ply_comments,
                                     const std::function<bool()>& cancelled)
{
  // Renaming onto a symbolic link would replace the link: write the file it points to instead.
  const std::string path = link_target(link_path);
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if(base.empty())
    throw Io_error("cannot write " + in_quotes(path) + ": not a file name");
  std::string temp = dir + "/." + base + ".nonlocal-tmp-XXXXXX";
  if(temp.size() >= sizeof(g_temporary_path))
    throw Io_error("cannot write " + in_quotes(path) + ": path too long");
  std::vector<char> buffer(temp.begin(), temp.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  if(fd < 0)
    throw Io_error("cannot write " + in_quotes(path) + ": " + std::strerror(errno));
  temp = buffer.data();
  std::strcpy(g_temporary_path, temp.c_str());
  auto fail = [&](const std::string& why) {
    ::unlink(temp.c_str());
    g_temporary_path[0] = '\0';
    throw Io_error("cannot write " + in_quotes(path) + ": " + why);
  };

  // mkstemp creates the file 0600; give it the mode a plain new file (or the replaced one) would have.
  struct stat st;
  mode_t mode;
  if(::stat(path.c_str(), &st) == 0)
    mode = st.st_mode & 07777;
  else
  {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  ::close(fd);

  {
    std::ofstream os(temp, std::ios::binary | std::ios::trunc);
    if(!os)
      fail(std::strerror(errno));
    if(!write_point_set_stream(os, points, format, ply_binary, ply_comments))
      fail("write error");
    os.close();
    if(!os)
      fail("write error");
  }
  const int sync_fd = ::open(temp.c_str(), O_RDONLY);
  if(sync_fd < 0 || ::fsync(sync_fd) != 0)
  {
    const std::string why = std::strerror(errno);
    if(sync_fd >= 0)
      ::close(sync_fd);
    fail(why);
  }
  ::close(sync_fd);
  if(cancelled && cancelled())
  {
    ::unlink(temp.c_str());
    g_temporary_path[0] = '\0';
    throw Write_cancelled();
  }
  if(::rename(temp.c_str(), path.c_str()) != 0)
    fail(std::strerror(errno));
  g_temporary_path[0] = '\0';
}

const char* temporary_file_being_written() { return g_temporary_path; }

} // namespace nonlocal_smooth_tool
