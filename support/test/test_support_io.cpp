// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// The IO library (support/io/) has no process-wide state: two threads write and read different
// files at once, each with its own record of its temporary file or with none, and each gets its
// own points back and its own readers' messages, the same as alone; std::cerr is left as it was.

#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>

#include "test_support.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <stdlib.h>
#include <unistd.h>

namespace IO = CGAL::Nonlocal_smoothing::support::io;

namespace {

constexpr int rounds = 40;
constexpr int reads_per_round = 50;   // of the malformed files: quick, so that the threads' reads overlap

IO::Point_set make_points(std::size_t n, double shift)
{
  IO::Point_set ps;
  ps.add_normal_map();
  for(std::size_t i = 0; i < n; ++i)
  {
    const double t = double(i) / double(n);
    auto it = ps.insert(IO::Point_3(t + shift, t * t / 3., 1. / (t + 7.)));
    ps.normal(*it) = IO::Vector_3(0., shift, 1.);
  }
  return ps;
}

bool same_points(const IO::Point_set& a, const IO::Point_set& b)
{
  if(a.size() != b.size())
    return false;
  auto j = b.begin();
  for(IO::Point_set::Index i : a)
  {
    if(a.point(i) != b.point(*j))
      return false;
    ++j;
  }
  return true;
}

std::string read_error(const std::string& path)
{
  try
  {
    IO::Point_set ps;
    IO::read_point_set_file(path, ps);
  }
  catch(const IO::Io_error& e)
  {
    return e.what();
  }
  return "";
}

void write_text(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

// What one thread does, `rounds` times: writes its points atomically and reads them back, reads
// its malformed files and streams its PLY file. Returns the number of failed checks.
struct Worker
{
  std::string dir;
  IO::File_format format;
  const char* extension;
  double shift;
  int bad_line;                      // the line of its malformed XYZ file CGAL's reader stops at
  IO::Temporary_file_registry* registry;

  int run() const
  {
    int failures = 0;
    auto check = [&](bool ok, const char* what) {
      if(!ok)
      {
        ++failures;
        std::cerr << dir << ": check failed: " << what << std::endl;
      }
    };
    const IO::Point_set points = make_points(500, shift);
    const std::string out = dir + "/points." + extension;
    std::string bad_xyz_text = "0 0 0\n";
    for(int l = 2; l < bad_line; ++l)
      bad_xyz_text += "1 2 3\n";
    bad_xyz_text += "word 1 2\n";
    write_text(dir + "/bad.xyz", bad_xyz_text);
    write_text(dir + "/bad.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n");
    const std::string xyz_message = "cannot read '" + dir + "/bad.xyz': malformed XYZ file (line " +
                                    std::to_string(bad_line) + " of file (expected point coordinates))";
    const std::string ply_message = "cannot read '" + dir + "/bad.ply': malformed PLY file (the vertices have no x, y, z properties)";
    for(int r = 0; r < rounds; ++r)
    {
      bool recorded = registry == nullptr;
      IO::write_point_set_file_atomically(out, points, format, true, "", [&] {
        if(registry)
          recorded = registry->path() != nullptr && ::access(registry->path(), F_OK) == 0 &&
                     std::string(registry->path()).compare(0, dir.size() + 9, dir + "/.points.") == 0;
        return false;
      }, registry);
      check(recorded, "the registry names the thread's own temporary file");
      check(registry == nullptr || registry->path() == nullptr, "the registry is cleared once the file is renamed");
      IO::Point_set back;
      const IO::Read_info info = IO::read_point_set_file(out, back);
      check(info.format == format && same_points(points, back), "the thread's own points are read back");
      for(int k = 0; k < reads_per_round; ++k)
      {
        check(read_error(dir + "/bad.xyz") == xyz_message, "the XYZ reader's message is the thread's own");
        check(read_error(dir + "/bad.ply") == ply_message, "the PLY header's message");
      }
      if(format == IO::File_format::PLY)
      {
        const IO::Ply_point_stream stream(out);
        std::uint64_t n = 0;
        bool same = stream.size() == points.size();
        auto j = points.begin();
        stream.for_each_point([&](std::uint64_t, const IO::Point_3& p) {
          same = same && p == points.point(*j++);
          ++n;
        });
        check(same && n == points.size(), "the PLY file streamed point by point");
      }
    }
    return failures;
  }
};

} // namespace

int main()
{
  char pattern[] = "test_support_io-XXXXXX";
  if(::mkdtemp(pattern) == nullptr)
  {
    std::cerr << "cannot create a scratch directory" << std::endl;
    return 1;
  }
  const std::string root = pattern;
  std::filesystem::create_directory(root + "/a");
  std::filesystem::create_directory(root + "/b");
  std::streambuf* const cerr_buffer = std::cerr.rdbuf();

  // Alone first: the messages the threads must get.
  IO::Temporary_file_registry registry_a;
  const Worker a{root + "/a", IO::File_format::PLY, "ply", 0., 3, &registry_a};
  const Worker b{root + "/b", IO::File_format::XYZ, "xyz", 10., 7, nullptr};
  NL_CHECK(a.run() == 0);
  NL_CHECK(b.run() == 0);

  // Then at once, several times.
  for(int repeat = 0; repeat < 3; ++repeat)
  {
    int failures_a = 0, failures_b = 0;
    std::thread ta([&] { failures_a = a.run(); });
    std::thread tb([&] { failures_b = b.run(); });
    ta.join();
    tb.join();
    NL_CHECK(failures_a == 0);
    NL_CHECK(failures_b == 0);
  }
  NL_CHECK(std::cerr.rdbuf() == cerr_buffer);
  NL_CHECK(std::distance(std::filesystem::directory_iterator(root + "/a"), std::filesystem::directory_iterator()) == 3);
  NL_CHECK(std::distance(std::filesystem::directory_iterator(root + "/b"), std::filesystem::directory_iterator()) == 3);

  if(nonlocal_test_failures() == 0)
    std::filesystem::remove_all(root);
  return nonlocal_test_result();
}
