// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// Unit tests of the tool's parts that do not run the algorithm: file formats and property
// preservation, atomic writing, option parsing, progress output. Usage: test_tool_units WORKDIR

#include <nonlocal_smooth_tool/options.h>
#include <nonlocal_smooth_tool/io.h>
#include <nonlocal_smooth_tool/progress.h>
#include "test_support.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace T = nonlocal_smooth_tool;

// The largest single allocation since the last reset: a reader given a lying header must refuse it
// before reserving memory for it, not after.
static std::size_t g_largest_allocation = 0;

void* operator new(std::size_t n)
{
  if(n > g_largest_allocation)
    g_largest_allocation = n;
  if(void* p = std::malloc(n ? n : 1))
    return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

std::string g_dir;

std::string path(const std::string& name) { return g_dir + "/" + name; }

void write_text(const std::string& p, const std::string& content)
{
  std::ofstream os(p, std::ios::binary);
  os << content;
}

std::string read_text(const std::string& p)
{
  std::ifstream is(p, std::ios::binary);
  std::ostringstream s;
  s << is.rdbuf();
  return s.str();
}

bool exists(const std::string& p)
{
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

std::vector<std::string> list_dir(const std::string& d)
{
  std::vector<std::string> names;
  if(DIR* dir = ::opendir(d.c_str()))
  {
    while(dirent* e = ::readdir(dir))
      if(std::string(e->d_name) != "." && std::string(e->d_name) != "..")
        names.push_back(e->d_name);
    ::closedir(dir);
  }
  return names;
}

// Message of the Io_error thrown by reading `p`, or "" if none.
std::string read_error(const std::string& p)
{
  T::Point_set ps;
  try
  {
    T::read_point_set_file(p, ps);
  }
  catch(const T::Io_error& e)
  {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Coordinates with many significant digits, to check that text formats round trip exactly.
T::Point_set make_points(std::size_t n, bool normals)
{
  T::Point_set ps;
  if(normals)
    ps.add_normal_map();
  for(std::size_t i = 0; i < n; ++i)
  {
    const double t = 0.1 + 0.731 * double(i);
    auto it = ps.insert(T::Point_3(std::cos(t) / 3., std::sin(t) * 1e-7 + 1. / 7., 1e5 * t / 3.));
    if(normals)
      ps.normal(*it) = T::Vector_3(std::sin(t), -std::cos(t), 1. / 3.);
  }
  return ps;
}

bool same_points_and_normals(const T::Point_set& a, const T::Point_set& b)
{
  if(a.size() != b.size() || a.has_normal_map() != b.has_normal_map())
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    if(a.point(*(a.begin() + i)) != b.point(*(b.begin() + i)))
      return false;
    if(a.has_normal_map() && a.normal(*(a.begin() + i)) != b.normal(*(b.begin() + i)))
      return false;
  }
  return true;
}

template <typename V>
bool same_property(const T::Point_set& a, const T::Point_set& b, const std::string& name)
{
  auto pa = a.property_map<V>(name);
  auto pb = b.property_map<V>(name);
  if(!pa.second || !pb.second)
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(pa.first[*(a.begin() + i)] != pb.first[*(b.begin() + i)])
      return false;
  return true;
}

T::Point_set write_and_read(const T::Point_set& ps, const std::string& name, T::File_format f, bool binary,
                            T::Read_info* info = nullptr)
{
  T::write_point_set_file_atomically(path(name), ps, f, binary, "a comment\nanother one");
  T::Point_set back;
  T::Read_info i = T::read_point_set_file(path(name), back);
  if(info)
    *info = i;
  return back;
}

void test_ply_round_trip()
{
  for(bool binary : {false, true})
  {
    T::Point_set ps = make_points(300, true);
    auto red = ps.add_property_map<std::uint8_t>("red", 0).first;
    auto label = ps.add_property_map<std::int32_t>("label", 0).first;
    auto intensity = ps.add_property_map<float>("intensity", 0).first;
    auto weight = ps.add_property_map<double>("weight", 0).first;
    auto small = ps.add_property_map<std::int16_t>("small", 0).first;
    auto big = ps.add_property_map<std::uint32_t>("big", 0).first;
    auto tiny = ps.add_property_map<std::int8_t>("tiny", 0).first;
    auto medium = ps.add_property_map<std::uint16_t>("medium", 0).first;
    std::size_t j = 0;
    for(T::Point_set::Index i : ps)
    {
      red[i] = std::uint8_t(j * 7 % 256);
      label[i] = std::int32_t(j) * 1000 - 150000;
      intensity[i] = float(j) / 3.f;
      weight[i] = 1. / (1. + double(j));
      small[i] = std::int16_t(-int(j));
      big[i] = std::uint32_t(4000000000u - j);
      tiny[i] = std::int8_t(int(j % 200) - 100);
      medium[i] = std::uint16_t(60000 - j);
      ++j;
    }
    T::Read_info info;
    const T::Point_set back = write_and_read(ps, binary ? "props_binary.ply" : "props_ascii.ply", T::File_format::PLY,
                                             binary, &info);
    NL_CHECK(info.format == T::File_format::PLY);
    NL_CHECK(info.ply_binary == binary);
    NL_CHECK(contains(info.ply_comments, "another one"));
    NL_CHECK(info.dropped.empty());
    NL_CHECK(same_points_and_normals(ps, back));
    NL_CHECK(same_property<std::uint8_t>(ps, back, "red"));
    NL_CHECK(same_property<std::int32_t>(ps, back, "label"));
    NL_CHECK(same_property<float>(ps, back, "intensity"));
    NL_CHECK(same_property<double>(ps, back, "weight"));
    NL_CHECK(same_property<std::int16_t>(ps, back, "small"));
    NL_CHECK(same_property<std::uint32_t>(ps, back, "big"));
    NL_CHECK(same_property<std::int8_t>(ps, back, "tiny"));
    NL_CHECK(same_property<std::uint16_t>(ps, back, "medium"));
    NL_CHECK(T::properties_not_storable(back, T::File_format::PLY).empty());
    // Text formats cannot hold them: the tool warns about exactly these.
    NL_CHECK(T::properties_not_storable(back, T::File_format::XYZ).size() == 8);
  }
}

void test_ply_inputs()
{
  // Float coordinates, a face element (dropped, reported) and a list property (dropped, reported).
  write_text(path("float.ply"),
             "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nproperty uchar red\nproperty list uchar int ids\nelement face 1\n"
             "property list uchar int vertex_indices\nend_header\n"
             "0.5 1.25 -2 10 1 7\n1 2 3 20 0\n-1 0.125 4 30 2 1 2\n3 0 1 2\n");
  T::Point_set ps;
  const T::Read_info info = T::read_point_set_file(path("float.ply"), ps);
  NL_CHECK(ps.size() == 3);
  NL_CHECK(ps.point(*ps.begin()) == T::Point_3(0.5, 1.25, -2));
  NL_CHECK(ps.property_map<std::uint8_t>("red").second);
  NL_CHECK(info.dropped.size() == 2);

  NL_CHECK(contains(read_error(path("nonexistent.ply")), "No such file"));
  ::mkdir(path("adir.ply").c_str(), 0755);
  NL_CHECK(contains(read_error(path("adir.ply")), "is a directory"));
  write_text(path("empty.ply"), "");
  NL_CHECK(contains(read_error(path("empty.ply")), "empty"));
  write_text(path("nomagic.ply"), "plx\nformat ascii 1.0\nend_header\n");
  NL_CHECK(contains(read_error(path("nomagic.ply")), "malformed PLY"));
  write_text(path("noend.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  NL_CHECK(contains(read_error(path("noend.ply")), "end_header"));
  write_text(path("noxyz.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
  NL_CHECK(contains(read_error(path("noxyz.ply")), "no x, y, z"));
  write_text(path("short.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n1 2 3\n4 5 6\n");
  NL_CHECK(contains(read_error(path("short.ply")), "malformed PLY"));
  write_text(path("garbage.ply"), "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                  "property float z\nend_header\n1 2 3\n4 five 6\n");
  NL_CHECK(contains(read_error(path("garbage.ply")), "malformed PLY"));

  // Truncated binary file.
  T::Point_set big = make_points(300, false);
  T::write_point_set_file_atomically(path("full.ply"), big, T::File_format::PLY, true, "");
  const std::string full = read_text(path("full.ply"));
  write_text(path("truncated.ply"), full.substr(0, full.size() - 100));
  NL_CHECK(contains(read_error(path("truncated.ply")), "malformed PLY"));

  // NaN coordinates in a binary file (text files cannot even spell them for CGAL's reader).
  T::Point_set with_nan = make_points(10, false);
  with_nan.point(*(with_nan.begin() + 4)) = T::Point_3(1, std::numeric_limits<double>::quiet_NaN(), 0);
  T::write_point_set_file_atomically(path("nan.ply"), with_nan, T::File_format::PLY, true, "");
  NL_CHECK(contains(read_error(path("nan.ply")), "point 4 has a non-finite coordinate"));
}

void test_xyz_and_pwn()
{
  for(T::File_format f : {T::File_format::XYZ, T::File_format::PWN})
  {
    const std::string ext = f == T::File_format::XYZ ? ".xyz" : ".pwn";
    const T::Point_set plain = make_points(300, false);
    NL_CHECK(same_points_and_normals(plain, write_and_read(plain, "plain" + ext, f, false)));
    const T::Point_set normals = make_points(300, true);
    NL_CHECK(same_points_and_normals(normals, write_and_read(normals, "normals" + ext, f, false)));
  }
  // CGAL's XYZ holds x y z [nx ny nz]: further columns are reported as not kept.
  write_text(path("extra.xyz"), "3\n# a comment\n1 2 3 0 0 1 255 0.5\n4 5 6 0 1 0 128 0.25\n\n7 8 9 1 0 0 0 1e-3\n");
  T::Point_set ps;
  const T::Read_info info = T::read_point_set_file(path("extra.xyz"), ps);
  NL_CHECK(ps.size() == 3 && ps.has_normal_map());
  NL_CHECK(ps.point(*(ps.begin() + 2)) == T::Point_3(7, 8, 9) && ps.normal(*(ps.begin() + 1)) == T::Vector_3(0, 1, 0));
  NL_CHECK(info.dropped.size() == 1 && contains(info.dropped[0], "columns 7 to 8"));
  // Lines without a normal among lines with one read as a null normal.
  write_text(path("ragged.xyz"), "1 2 3\n1 2 3 0 0 1\n");
  T::Point_set ragged;
  T::read_point_set_file(path("ragged.xyz"), ragged);
  NL_CHECK(ragged.size() == 2 && ragged.has_normal_map() && ragged.normal(*ragged.begin()) == CGAL::NULL_VECTOR);

  // Windows line ends, blank lines among them.
  write_text(path("crlf.xyz"), "1 2 3\r\n\r\n# c\r\n4 5 6 0 0 1\r\n");
  T::Point_set crlf;
  T::read_point_set_file(path("crlf.xyz"), crlf);
  NL_CHECK(crlf.size() == 2 && crlf.point(*(crlf.begin() + 1)) == T::Point_3(4, 5, 6));
  NL_CHECK(crlf.has_normal_map() && crlf.normal(*(crlf.begin() + 1)) == T::Vector_3(0, 0, 1));

  // CGAL's reader names the line it stopped at.
  write_text(path("word.xyz"), "1 2 3\n1 two 3\n");
  NL_CHECK(contains(read_error(path("word.xyz")), "malformed XYZ file (line 2 of file (expected point coordinates))"));
  write_text(path("four.xyz"), "1 2 3 4\n");
  NL_CHECK(contains(read_error(path("four.xyz")), "line 1 of file (incomplete normal coordinates)"));
  write_text(path("nan.xyz"), "1 2 3\nnan 2 3\n");
  NL_CHECK(contains(read_error(path("nan.xyz")), "line 2 of file"));
  write_text(path("inf.pwn"), "1 2 3 0 0 1\n1 -inf 3 0 0 1\n");
  NL_CHECK(contains(read_error(path("inf.pwn")), "malformed PWN file (line 2"));
  write_text(path("huge.xyz"), "1 2 3\n1 1e999 3\n");
  NL_CHECK(contains(read_error(path("huge.xyz")), "line 2"));
  std::string wide = "1 2 3 0 0 1";
  for(int c = 0; c < 300; ++c)
    wide += " 7";
  write_text(path("wide.xyz"), wide + "\n" + wide + "\n");
  T::Point_set wide_points;
  NL_CHECK(contains(T::read_point_set_file(path("wide.xyz"), wide_points).dropped.at(0), "columns 7 to 306"));
  write_text(path("bin.xyz"), std::string("\x01\x02\x03\x00\xff", 5));
  NL_CHECK(contains(read_error(path("bin.xyz")), "malformed XYZ"));
}

// Big-endian 32-bit words of a binary OFF file.
std::string big_endian(std::uint32_t v)
{
  return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}
std::string big_endian(float f)
{
  std::uint32_t v;
  std::memcpy(&v, &f, 4);
  return big_endian(v);
}

void test_off()
{
  const T::Point_set plain = make_points(300, false);
  NL_CHECK(same_points_and_normals(plain, write_and_read(plain, "plain.off", T::File_format::OFF, false)));
  const T::Point_set normals = make_points(300, true);
  NL_CHECK(same_points_and_normals(normals, write_and_read(normals, "normals.off", T::File_format::OFF, false)));
  NL_CHECK(read_text(path("normals.off")).compare(0, 5, "NOFF\n") == 0);

  // Colours and faces are reported as not kept; counts may share the signature's line.
  write_text(path("colour.off"), "COFF 3 1 0\n# comment\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 128\n3 0 1 2\n");
  T::Point_set ps;
  const T::Read_info info = T::read_point_set_file(path("colour.off"), ps);
  NL_CHECK(ps.size() == 3 && ps.point(*(ps.begin() + 1)) == T::Point_3(1, 0, 0));
  NL_CHECK(info.dropped.size() == 2 && info.dropped[0] == "vertex colours" && info.dropped[1] == "1 faces");
  write_text(path("cn.off"), "CNOFF\n2 0 0\n0 0 0 0 0 1 1 2 3\n1 0 0 0 1 0 4 5 6\n");
  T::Point_set cn;
  T::read_point_set_file(path("cn.off"), cn);
  NL_CHECK(cn.size() == 2 && cn.has_normal_map() && cn.normal(*(cn.begin() + 1)) == T::Vector_3(0, 1, 0));
  // Homogeneous coordinates are divided by w.
  write_text(path("4d.off"), "4OFF\n1 0 0\n2 4 6 2\n");
  T::Point_set homogeneous;
  T::read_point_set_file(path("4d.off"), homogeneous);
  NL_CHECK(homogeneous.size() == 1 && homogeneous.point(*homogeneous.begin()) == T::Point_3(1, 2, 3));
  // Binary OFF: big-endian counts and floats.
  std::string binary = "OFF BINARY\n" + big_endian(2u) + big_endian(0u) + big_endian(0u);
  for(float v : {1.f, 2.f, 3.f, -4.f, 0.5f, 6.f})
    binary += big_endian(v);
  write_text(path("binary.off"), binary);
  T::Point_set from_binary;
  T::read_point_set_file(path("binary.off"), from_binary);
  NL_CHECK(from_binary.size() == 2 && from_binary.point(*(from_binary.begin() + 1)) == T::Point_3(-4, 0.5, 6));
  write_text(path("short_binary.off"), binary.substr(0, binary.size() - 4));
  NL_CHECK(contains(read_error(path("short_binary.off")), "vertex 1 is missing"));

  write_text(path("sig.off"), "OFFX\n1 0 0\n0 0 0\n");
  NL_CHECK(contains(read_error(path("sig.off")), "malformed OFF"));
  write_text(path("5d.off"), "nOFF\n5\n1 0 0\n0 0 0 0 0\n");
  NL_CHECK(contains(read_error(path("5d.off")), "5-dimensional OFF"));
  write_text(path("few.off"), "OFF\n3 0 0\n0 0 0\n1 1 1\n");
  NL_CHECK(contains(read_error(path("few.off")), "announces 3 vertices, vertex 2 is missing"));
  write_text(path("counts.off"), "OFF\nthree 0 0\n");
  NL_CHECK(contains(read_error(path("counts.off")), "malformed OFF"));
  write_text(path("word.off"), "OFF\n2 0 0\n0 0 0\n0 nan 0\n");
  NL_CHECK(contains(read_error(path("word.off")), "vertex 1 is missing or not a number"));
  // Edge counts CGAL's header reader would overflow on, in text and binary files.
  write_text(path("edges.off"), "COFF 1 0 -2147483648\n0 0 0 1 2 3\n");
  NL_CHECK(contains(read_error(path("edges.off")), "edge count -2147483648 out of range"));
  write_text(path("edges_binary.off"), "OFF BINARY\n" + big_endian(1u) + big_endian(0u) + big_endian(0x7fffffffu) +
                                       big_endian(1.f) + big_endian(2.f) + big_endian(3.f));
  NL_CHECK(contains(read_error(path("edges_binary.off")), "edge count 2147483647 out of range"));
  write_text(path("w0.off"), "4OFF\n1 0 0\n1 2 3 0\n");
  NL_CHECK(contains(read_error(path("w0.off")), "point 0 has a non-finite coordinate"));
}

// Headers that claim more than the file could hold fail at once, with a message, and before any
// allocation of that size (CGAL's PLY reader reserves the vertex count it reads).
void test_lying_counts()
{
  const char* claims[] = {"1000000000000", "2147483648"};
  for(const char* claim : claims)
  {
    const std::string n = claim;
    const std::string ascii_header = "ply\nformat ascii 1.0\nelement vertex " + n +
                                     "\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
    write_text(path("huge_ascii.ply"), ascii_header + "1 2 3\n4 5 6\n");
    std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex " + n +
                         "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    binary += std::string(24, '\0');
    write_text(path("huge_binary.ply"), binary);
    write_text(path("huge_faces.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face " + n + "\nend_header\n1 2 3\n");
    for(const char* f : {"huge_ascii.ply", "huge_binary.ply", "huge_faces.ply"})
    {
      g_largest_allocation = 0;
      const std::string e = read_error(path(f));
      NL_CHECK(contains(e, "announces " + n));
      NL_CHECK(contains(e, "more than the"));
      NL_CHECK(g_largest_allocation < (1u << 20));
      if(!contains(e, "more than the"))
        std::cerr << "  " << f << ": '" << e << "'" << std::endl;
    }
  }

  // OFF counts are 32-bit signed integers in CGAL's scanner: larger ones are a malformed header,
  // the largest one a count the file cannot hold.
  for(const std::string n : {"1000000000000", "2147483648", "2147483647"})
  {
    write_text(path("huge.off"), "OFF\n" + n + " 0 0\n0 0 0\n1 1 1\n");
    g_largest_allocation = 0;
    const std::string e = read_error(path("huge.off"));
    NL_CHECK(contains(e, n == "2147483647" ? "announces 2147483647 vertices, more than the" : "malformed OFF"));
    NL_CHECK(g_largest_allocation < (1u << 20));
  }

  // A list length of 2^31 - 1 in a binary file of a few bytes: CGAL would resize the list to it.
  std::string lists = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  lists += std::string(36, '\0');
  lists += std::string("\xff\xff\xff\x7f", 4) + std::string(12, '\0');
  write_text(path("long_list.ply"), lists);
  g_largest_allocation = 0;
  NL_CHECK(contains(read_error(path("long_list.ply")), "list 'vertex_indices' has length 2147483647, more than the file holds"));
  NL_CHECK(g_largest_allocation < (1u << 20));
  // ... and a length cut by the end of the file would be read from uninitialised bytes.
  std::string cut = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 2\nproperty list int int vertex_indices\nend_header\n";
  cut += std::string(36, '\0') + std::string("\x03\0\0\0", 4) + std::string(12, '\0') + std::string("\x03\0", 2);
  write_text(path("cut_list.ply"), cut);
  g_largest_allocation = 0;
  NL_CHECK(contains(read_error(path("cut_list.ply")), "truncated"));
  NL_CHECK(g_largest_allocation < (1u << 20));
  write_text(path("negative_list.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                        "property float z\nelement face 1\nproperty list int int vertex_indices\n"
                                        "end_header\n1 2 3\n-1 0\n");
  g_largest_allocation = 0;
  NL_CHECK(contains(read_error(path("negative_list.ply")), "has length '-1'"));
  NL_CHECK(g_largest_allocation < (1u << 20));
}

// PLY headers on which CGAL's reader misreads the data or dereferences a null pointer.
void test_ply_headers_cgal_trusts()
{
  const std::string v = "ply\nformat ascii 1.0\nelement vertex 2\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string data = "end_header\n1 2 3\n4 5 6\n";
  const std::pair<std::string, std::string> cases[] = {
    {"ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\n" + xyz + "end_header\n1 2 3\n", "property before any element"},
    {v + "property float x\nproperty double y\nproperty float z\n" + data, "all float or all double"},
    {v + "property int x\nproperty int y\nproperty int z\n" + data, "all float or all double"},
    {v + xyz + "property int64 t\n" + data, "unsupported property type 'int64'"},
    {v + xyz + "property list float int t\n" + data, "unsupported list length type 'float'"},
    {v + xyz + "property uchar red\nproperty float red\n" + data, "two vertex properties are named 'red'"},
    {v + xyz + "property int point\n" + data, "'point' is not supported"},
    {v + xyz + "property int normal\nproperty float nx\nproperty float ny\nproperty float nz\n" + data, "'normal' is not supported"},
    {v + xyz + "property int nx\nproperty int ny\nproperty int nz\n" + data, "normals nx, ny, nz"},
    {v + xyz + "property list uchar float x2\nproperty list uchar float nx\n" + data, "'nx' is a list"},
    {v + xyz + "element vertices 1\n" + xyz + data, "more than one vertex element"},
    {"ply\ncomment before the format\nformat ascii 1.0\nelement vertex 1\n" + xyz + "end_header\n1 2 3\n", "format"},
    {v + xyz + "\n" + data, "empty line"},
    {v + "element vertex -1\n" + xyz + data, "bad element count '-1'"},
  };
  int k = 0;
  for(const auto& c : cases)
  {
    const std::string f = path("header_" + std::to_string(k++) + ".ply");
    write_text(f, c.first);
    const std::string e = read_error(f);
    NL_CHECK(contains(e, "malformed PLY") && contains(e, c.second));
    if(!contains(e, c.second))
      std::cerr << "  case " << k - 1 << ": '" << e << "', expected '" << c.second << "'" << std::endl;
  }
  // Only part of a normal: kept by nobody, so reported.
  write_text(path("half_normal.ply"), v + xyz + "property float nx\n" + "end_header\n1 2 3 0\n4 5 6 1\n");
  T::Point_set ps;
  const T::Read_info info = T::read_point_set_file(path("half_normal.ply"), ps);
  NL_CHECK(ps.size() == 2 && !ps.has_normal_map() && info.dropped.size() == 1);
}

// A UTF-8 byte order mark, as Windows editors write it, is skipped in every format.
void test_byte_order_mark()
{
  const std::string bom = "\xEF\xBB\xBF";
  write_text(path("bom.xyz"), bom + "1 2 3\n4 5 6\n");
  write_text(path("bom.off"), bom + "OFF\n2 0 0\n1 2 3\n4 5 6\n");
  write_text(path("bom.ply"), bom + "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                    "property float z\nend_header\n1 2 3\n4 5 6\n");
  T::Point_set binary = make_points(5, true);
  T::write_point_set_file_atomically(path("bom_binary_src.ply"), binary, T::File_format::PLY, true, "");
  write_text(path("bom_binary.ply"), bom + read_text(path("bom_binary_src.ply")));
  for(const char* f : {"bom.xyz", "bom.off", "bom.ply"})
  {
    T::Point_set ps;
    try { T::read_point_set_file(path(f), ps); } catch(const T::Io_error& e) { std::cerr << "  " << e.what() << std::endl; }
    NL_CHECK(ps.size() == 2 && ps.point(*(ps.begin() + 1)) == T::Point_3(4, 5, 6));
  }
  T::Point_set back;
  try { T::read_point_set_file(path("bom_binary.ply"), back); } catch(const T::Io_error& e) { std::cerr << "  " << e.what() << std::endl; }
  NL_CHECK(same_points_and_normals(binary, back));
}

// Writing through a symbolic link writes the file it points to, atomically, and keeps the link.
void test_write_through_links()
{
  const T::Point_set ps = make_points(20, false);
  const std::string d = path("links");
  ::mkdir(d.c_str(), 0755);
  ::mkdir((d + "/sub").c_str(), 0755);
  write_text(d + "/sub/target.xyz", "old\n");
  NL_CHECK(::symlink("sub/target.xyz", (d + "/link.xyz").c_str()) == 0);
  NL_CHECK(::symlink("link.xyz", (d + "/link_to_link.xyz").c_str()) == 0);
  T::write_point_set_file_atomically(d + "/link_to_link.xyz", ps, T::File_format::XYZ, false, "");
  struct stat st;
  NL_CHECK(::lstat((d + "/link.xyz").c_str(), &st) == 0 && S_ISLNK(st.st_mode));
  NL_CHECK(::lstat((d + "/link_to_link.xyz").c_str(), &st) == 0 && S_ISLNK(st.st_mode));
  T::Point_set back;
  T::read_point_set_file(d + "/sub/target.xyz", back);
  NL_CHECK(same_points_and_normals(ps, back));
  NL_CHECK(list_dir(d + "/sub").size() == 1);   // the temporary file was next to the target

  // A dangling link: the file it names is created.
  NL_CHECK(::symlink("sub/new.xyz", (d + "/dangling.xyz").c_str()) == 0);
  T::write_point_set_file_atomically(d + "/dangling.xyz", ps, T::File_format::XYZ, false, "");
  NL_CHECK(::lstat((d + "/dangling.xyz").c_str(), &st) == 0 && S_ISLNK(st.st_mode));
  NL_CHECK(exists(d + "/sub/new.xyz"));

  // A loop is an error, not a hang.
  NL_CHECK(::symlink("loop_b.xyz", (d + "/loop_a.xyz").c_str()) == 0);
  NL_CHECK(::symlink("loop_a.xyz", (d + "/loop_b.xyz").c_str()) == 0);
  bool thrown = false;
  try { T::write_point_set_file_atomically(d + "/loop_a.xyz", ps, T::File_format::XYZ, false, ""); }
  catch(const T::Io_error& e) { thrown = contains(e.what(), "symbolic links"); }
  NL_CHECK(thrown);
}

void test_extension()
{
  NL_CHECK(T::format_from_path("a/b.PLY") == T::File_format::PLY);
  NL_CHECK(T::format_from_path("x.Xyz") == T::File_format::XYZ);
  NL_CHECK(T::format_from_path("x.pwn") == T::File_format::PWN);
  NL_CHECK(T::format_from_path("x.off") == T::File_format::OFF);
  NL_CHECK(!T::format_from_path("x.obj"));
  NL_CHECK(!T::format_from_path("dir.ply/x"));
  write_text(path("points.txt"), "1 2 3\n");
  NL_CHECK(contains(read_error(path("points.txt")), "unsupported extension"));
  write_text(path("scan.LAZ"), "LASF");
  NL_CHECK(contains(read_error(path("scan.LAZ")), "LAS/LAZ files are not supported"));
  NL_CHECK(contains(T::unsupported_format_message("a.las"), "LASlib"));
  NL_CHECK(contains(T::unsupported_format_message("a.obj"), "use .ply, .xyz, .pwn or .off"));
}

void test_atomic_write()
{
  const T::Point_set ps = make_points(300, true);
  const std::string d = path("atomic");
  ::mkdir(d.c_str(), 0755);

  // Failure at rename: the target is a directory. Nothing is left behind.
  ::mkdir((d + "/target.xyz").c_str(), 0755);
  bool thrown = false;
  try { T::write_point_set_file_atomically(d + "/target.xyz", ps, T::File_format::XYZ, false, ""); }
  catch(const T::Io_error&) { thrown = true; }
  NL_CHECK(thrown);
  NL_CHECK(list_dir(d).size() == 1);

  // Missing directory.
  thrown = false;
  try { T::write_point_set_file_atomically(d + "/missing/out.xyz", ps, T::File_format::XYZ, false, ""); }
  catch(const T::Io_error&) { thrown = true; }
  NL_CHECK(thrown);

  // Cancelled after writing: the old file keeps its content, no temporary file stays. While it
  // exists, the temporary file is recorded in the registry given, and only then.
  write_text(d + "/old.ply", "precious");
  T::Temporary_file_registry registry;
  std::string recorded;
  thrown = false;
  try
  {
    T::write_point_set_file_atomically(d + "/old.ply", ps, T::File_format::PLY, true, "", [&] {
      if(registry.path() && ::access(registry.path(), F_OK) == 0)
        recorded = registry.path();
      return true;
    }, &registry);
  }
  catch(const T::Write_cancelled&) { thrown = true; }
  NL_CHECK(thrown);
  NL_CHECK(recorded.compare(0, d.size() + 10, d + "/.old.ply.") == 0);
  NL_CHECK(read_text(d + "/old.ply") == "precious");
  NL_CHECK(list_dir(d).size() == 2);
  NL_CHECK(registry.path() == nullptr);

  // Success replaces the file and keeps its permissions.
  ::chmod((d + "/old.ply").c_str(), 0640);
  T::write_point_set_file_atomically(d + "/old.ply", ps, T::File_format::PLY, true, "");
  struct stat st;
  NL_CHECK(::stat((d + "/old.ply").c_str(), &st) == 0 && (st.st_mode & 0777) == 0640);
  NL_CHECK(read_text(d + "/old.ply").compare(0, 4, "ply\n") == 0);
  NL_CHECK(list_dir(d).size() == 2);
}

std::string usage_error(const std::vector<std::string>& args)
{
  try
  {
    T::parse_options(args);
  }
  catch(const T::Usage_error& e)
  {
    return e.what();
  }
  return "";
}

void test_options()
{
  namespace NL = CGAL::Nonlocal_smoothing;
  T::Options o = T::parse_options({"in.ply", "out.ply"});
  NL_CHECK(o.input == "in.ply" && o.output == "out.ply" && !o.smoothing.neighbors && !o.smoothing.threshold &&
           !o.smoothing.variant && o.smoothing.chosen_variant() == NL::default_variant);
  o = T::parse_options({"-k", "30", "--theta=0.05", "in.xyz", "--iterations", "2", "--scheme", "2", "out.off",
                        "--max-similar", "100", "--threads", "2", "--variant", "paper", "--ascii", "--force", "-q",
                        "--radius", "0.5", "--descriptor-frame", "input-axes"});
  const CGAL::Nonlocal_smoothing::support::Smoothing_options& s = o.smoothing;
  NL_CHECK(s.neighbors == 30u && s.threshold == 0.05 && s.iterations == 2u &&
           s.scheme == NL::Iteration_scheme::REUSE_FIRST_SEARCH);
  NL_CHECK(s.max_similar == std::size_t(100) && s.threads == 2u && s.variant == NL::Variant::PAPER);
  NL_CHECK(s.descriptor_frame == NL::Descriptor_frame::INPUT_AXES && s.radius == 0.5 && !s.sequential);
  NL_CHECK(o.ply_encoding == T::Ply_encoding::ASCII && o.force && o.quiet);
  o = T::parse_options({"a.ply", "b.ply", "--variant=improved", "--peer-window", "40", "-n3", "-k", "8", "-k", "10"});
  NL_CHECK(o.smoothing.variant == NL::Variant::IMPROVED && o.smoothing.peer_window == 40u &&
           o.smoothing.iterations == 3u && o.smoothing.neighbors == 10u);   // the last -k wins
  NL_CHECK(!T::parse_options({"a.ply", "b.ply", "--variant", "paper", "--variant", "default"}).smoothing.variant);
  NL_CHECK(T::parse_options({"a.ply", "b.ply", "--sequential", "-qk", "12"}).smoothing.neighbors == 12u);
  o = T::parse_options({"--in-place", "in.ply"});
  NL_CHECK(o.in_place && o.output == "in.ply");
  NL_CHECK(T::parse_options({"--help"}).help && T::parse_options({"-V"}).version);
  NL_CHECK(T::parse_options({"--", "-odd.ply", "out.ply"}).input == "-odd.ply");
  NL_CHECK(T::parse_options({"-", "out.ply"}).input == "-");

  NL_CHECK(contains(usage_error({}), "missing INPUT"));
  NL_CHECK(contains(usage_error({"in.ply"}), "missing OUTPUT"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "c.ply"}), "too many"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--bogus"}), "unknown option '--bogus'"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--bogus=1"}), "unknown option '--bogus' (see --help)"));
  // Removed options, and no abbreviation that would turn one into another (--descriptor-frame).
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--descriptor", "rpca"}), "unknown option '--descriptor'"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--frame", "mst"}), "unknown option '--frame'"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--update", "normal-height"}), "unknown option '--update'"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--neighb", "30"}), "unknown option '--neighb'"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k"}), "-k: missing value"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--neighbors"}), "--neighbors: missing value"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-qk"}), "-k: missing value"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--theta="}), "--theta: missing value"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k", "abc"}), "-k: expected an integer"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k", "-5"}), "expected an integer"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k", "2"}), "expected an integer in [3,"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k", "99999999999999999999999"}), "expected an integer"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--neighbors=2"}), "--neighbors: expected an integer in [3,"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--theta", "0"}), "--theta: expected a number > 0"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--theta", "nan"}), "expected a number"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--theta", "0.1x"}), "expected a number"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--threshold=-1"}), "--threshold: expected a number > 0"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--radius", "-1"}), "--radius: expected a number >= 0"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--iterations", "0"}), "--iterations: expected an integer in [1, 100]"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--scheme", "3"}), "--scheme"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--peer-window", "x"}), "--peer-window: expected an integer"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--variant", "best"}), "--variant: expected one of improved|paper|default, got 'best'"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--descriptor-frame", "z"}), "one of principal-axes|input-axes"));

  // An option of the other variant: the library would throw; the tool says so before reading.
  const std::string not_improved = "applies to the paper's variant only, not to the improved one";
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--theta", "0.1"}), "--theta " + not_improved + " (the default)"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--variant", "improved", "--threshold", "0.1"}),
                    "--threshold " + not_improved));
  NL_CHECK(!contains(usage_error({"a.ply", "b.ply", "--variant", "improved", "--theta", "0.1"}), "(the default)"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--variant", "default", "--scheme", "2"}), "--scheme " + not_improved));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--max-similar", "5"}), "--max-similar " + not_improved));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--descriptor-frame=input-axes"}), "--descriptor-frame " + not_improved));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--variant", "paper", "--peer-window", "50"}),
                    "--peer-window applies to the improved variant only, not to the paper's"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k", "20", "--peer-window", "19"}), "must hold at least the K = 20"));
  NL_CHECK(T::parse_options({"a.ply", "b.ply", "-k", "20", "--peer-window", "20"}).smoothing.peer_window == 20u);
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--variant", "paper", "--wide-fit-size", "50"}),
                    "--wide-fit-size applies to the improved variant only, not to the paper's"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "-k", "12", "--wide-fit-size", "12"}),
                    "--wide-fit-size: the wide patch (12) must be larger than K = 12, or 0 for none"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--radius", "0.1", "--wide-fit-size", "40"}),
                    "--wide-fit-size is for k-nearest patches, not with --radius"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--wide-fit-size", "many"}), "--wide-fit-size: expected an integer"));
  NL_CHECK(T::parse_options({"a.ply", "b.ply", "-k", "12", "--wide-fit-size", "13"}).smoothing.wide_fit_size == 13u);
  // 0 switches the wide fits off, with any K and with a radius.
  NL_CHECK(T::parse_options({"a.ply", "b.ply", "-k", "12", "--radius", "0.1", "--wide-fit-size", "0"})
             .smoothing.wide_fit_size == 0u);
  NL_CHECK(!T::parse_options({"a.ply", "b.ply"}).smoothing.wide_fit_size);
  NL_CHECK(T::parse_options({"--help", "--theta", "1"}).help);   // --help answers before the checks

  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--threads", "0"}), "--threads"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--threads", "2", "--sequential"}), "exclude"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--binary", "--ascii"}), "exclude"));
  NL_CHECK(T::parse_options({"a.ply", "b.ply", "--binary", "--binary"}).ply_encoding == T::Ply_encoding::BINARY);
  NL_CHECK(contains(usage_error({"a.ply", "--in-place", "--force"}), "exclude"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--force=yes"}), "--force takes no value"));
  NL_CHECK(contains(usage_error({"a.ply", "b.ply", "--sequential=1"}), "--sequential takes no value"));

  // --help: the default (improved) algorithm and its options first, then the paper's.
  const std::string help = T::usage_text();
  for(const char* option : {"--neighbors", "--iterations", "--radius", "--variant", "--peer-window",
                            "--sheet-fits", "--wide-fit-size", "--theta",
                            "--threshold", "--scheme", "--max-similar", "--descriptor-frame", "--threads",
                            "--sequential", "--binary", "--ascii", "--force", "--in-place", "--quiet", "--help",
                            "--version"})
    NL_CHECK(contains(help, option));
  NL_CHECK(!contains(help, "--descriptor ") && !contains(help, "--frame") && !contains(help, "--update"));
  NL_CHECK(help.find("The default, improved, algorithm") < help.find("--variant paper selects"));
  NL_CHECK(help.find("Improved variant (the default)") < help.find("Paper's variant (--variant paper)"));
  NL_CHECK(help.find("Improved variant (the default)") < help.find("--peer-window") &&
           help.find("--peer-window") < help.find("Paper's variant (--variant paper)") &&
           help.find("Paper's variant (--variant paper)") < help.find("--theta"));
  NL_CHECK(contains(T::version_text(), "nonlocal_smooth"));
}

void test_progress()
{
  std::ostringstream os;
  {
    T::Progress_reporter p(os, true, false);
    p.begin("smoothing");
    for(int i = 0; i <= 1000; ++i)
      p.update(i / 1000.);
    p.end();
  }
  const std::string s = os.str();
  NL_CHECK(s.compare(0, 14, "smoothing 10%\n") == 0);
  for(int pc = 10; pc <= 90; pc += 10)
    NL_CHECK(contains(s, "smoothing " + std::to_string(pc) + "%\n"));
  NL_CHECK(contains(s, "smoothing done, "));
  NL_CHECK(s.find('\r') == std::string::npos);
  std::size_t lines = 0;
  for(char c : s)
    lines += c == '\n';
  NL_CHECK(lines == 10);

  // No percentage, no line: errors are then the only output of a non-terminal run.
  std::ostringstream silent;
  {
    T::Progress_reporter p(silent, true, false);
    p.begin("reading");
    p.end();
    p.begin("writing");
  }
  NL_CHECK(silent.str().empty());

  std::ostringstream tty;
  {
    T::Progress_reporter p(tty, true, true);
    p.begin("smoothing");
    p.update(0.5);
    p.update(0.5);     // same percentage: not redrawn
    p.end(false);
  }
  NL_CHECK(contains(tty.str(), "\rsmoothing  [###############...............]  50%"));
  NL_CHECK(contains(tty.str(), "interrupted"));
  std::size_t redraws = 0;
  for(char c : tty.str())
    redraws += c == '\r';
  NL_CHECK(redraws == 2);

  std::ostringstream quiet;
  {
    T::Progress_reporter p(quiet, false, false);
    p.begin("reading");
    p.update(0.5);
    p.end();
  }
  NL_CHECK(quiet.str().empty());
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::cerr << "usage: test_tool_units WORKDIR" << std::endl;
    return 2;
  }
  g_dir = argv[1];
  ::mkdir(g_dir.c_str(), 0755);
  test_ply_round_trip();
  test_ply_inputs();
  test_xyz_and_pwn();
  test_off();
  test_lying_counts();
  test_ply_headers_cgal_trusts();
  test_byte_order_mark();
  test_write_through_links();
  test_extension();
  test_atomic_write();
  test_options();
  test_progress();
  return nonlocal_test_result();
}
