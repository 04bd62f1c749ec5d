// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// Mutation test of the tool's readers: from small valid files of every supported format, makes
// damaged ones (truncation, flipped bytes, huge or negative counts, wrong property types, list
// properties, NaN/inf text, CRLF, byte order marks, very long lines...) with a fixed-seed generator,
// and reads each in a child process with a time and a memory limit. Every file must give either a
// valid point set (finite coordinates) or an Io_error with a one-line message, and nothing on
// stdout or stderr: a crash, a hang, any other exception (std::bad_alloc under the memory limit
// means an allocation the file did not justify) or a sanitizer report fails the test.
//
//   reader_mutation_test WORKDIR [--mutants N] [--seed S] [--time-limit SECONDS]
//                        [--memory-limit-mb MB] [--report FILE]
//   reader_mutation_test --read FILE      (one file: prints "ok N points" or the error)

#include <CGAL/Nonlocal_smoothing/support/io/point_set_io.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#  define NONLOCAL_UNDER_ASAN 1
#elif defined(__has_feature)
#  if __has_feature(address_sanitizer)
#    define NONLOCAL_UNDER_ASAN 1
#  endif
#endif

namespace IO = CGAL::Nonlocal_smoothing::support::io;

namespace {

// Exit codes of a child; a sanitizer report exits with 1, a signal is a crash.
constexpr int child_valid = 0;
constexpr int child_clean_error = 10;
constexpr int child_bad_message = 11;
constexpr int child_out_of_memory = 12;
constexpr int child_other_exception = 13;
constexpr int child_non_finite = 14;

// splitmix64: the same sequence on every platform, unlike std::uniform_int_distribution.
struct Random
{
  std::uint64_t state;
  std::uint64_t next()
  {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::size_t(next() % n); }
  template <typename C> const typename C::value_type& pick(const C& c) { return c[below(c.size())]; }
};

struct Seed
{
  std::string name, extension, content;
};

// ---------------------------------------------------------------- seed files
template <typename V>
void put(std::string& s, V v, bool big_endian)
{
  char b[sizeof(V)];
  std::memcpy(b, &v, sizeof(V));
  if(big_endian)
    for(std::size_t i = 0; i < sizeof(V) / 2; ++i)
      std::swap(b[i], b[sizeof(V) - 1 - i]);
  s.append(b, sizeof(V));
}

double coordinate(int i, int c) { return std::sin(1.7 * i + 2.3 * c) * (c + 1.5); }

std::vector<Seed> make_seeds()
{
  const int n = 12;
  std::vector<Seed> seeds;
  std::ostringstream a;
  a.precision(17);
  a << "ply\nformat ascii 1.0\ncomment seed\nelement vertex " << n << "\nproperty double x\nproperty double y\n"
    << "property double z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
    << "property uchar green\nproperty uchar blue\nproperty float intensity\nproperty int label\n"
    << "property list uchar int ids\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  for(int i = 0; i < n; ++i)
    a << coordinate(i, 0) << ' ' << coordinate(i, 1) << ' ' << coordinate(i, 2) << " 0 0 1 " << (i * 20) % 256 << ' '
      << (i * 7) % 256 << ' ' << (i * 3) % 256 << ' ' << i / 3. << ' ' << i * 1000 - 5000 << " 2 " << i << ' ' << i + 1
      << '\n';
  a << "3 0 1 2\n4 3 4 5 6\n";
  seeds.push_back({"ascii", "ply", a.str()});

  for(bool big : {false, true})
  {
    std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex " + std::to_string(n) + "\n";
    if(big)
      b += "property double x\nproperty double y\nproperty double z\nproperty float nx\nproperty float ny\n"
           "property float nz\nproperty list uint uchar tags\n";
    else
      b += "property float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty short s\n"
           "property uint big\nproperty double w\n";
    b += "element face 2\nproperty list int int vertex_indices\nend_header\n";
    for(int i = 0; i < n; ++i)
    {
      if(big)
      {
        for(int c = 0; c < 3; ++c)
          put(b, coordinate(i, c), true);
        for(float v : {0.f, 1.f, 0.f})
          put(b, v, true);
        put(b, std::uint32_t(i % 3), true);
        for(int k = 0; k < i % 3; ++k)
          put(b, std::uint8_t(k + i), true);
      }
      else
      {
        for(int c = 0; c < 3; ++c)
          put(b, float(coordinate(i, c)), false);
        put(b, std::uint8_t(i * 9), false);
        put(b, std::int16_t(-i * 100), false);
        put(b, std::uint32_t(4000000000u - i), false);
        put(b, 1. / (i + 1), false);
      }
    }
    for(int f = 0; f < 2; ++f)
    {
      put(b, std::int32_t(3), big);
      for(int k = 0; k < 3; ++k)
        put(b, std::int32_t(f + k), big);
    }
    seeds.push_back({big ? "binary_be" : "binary_le", "ply", b});
  }

  std::ostringstream xyz, extra, pwn, off, coff, cnoff;
  for(std::ostringstream* s : {&xyz, &extra, &pwn, &off, &coff, &cnoff})
    s->precision(17);
  xyz << n << "\n# seed\n";   // a point count is only recognised on the first line
  off << "OFF\n" << n << " 2 0\n";
  coff << "COFF " << n << " 1 0\n# colours with alpha\n";
  cnoff << "CNOFF\n" << n << " 0 0\n";
  for(int i = 0; i < n; ++i)
  {
    const std::string p = std::to_string(coordinate(i, 0)) + ' ' + std::to_string(coordinate(i, 1)) + ' ' +
                          std::to_string(coordinate(i, 2));
    xyz << p << '\n';
    extra << p << " 0 0 1 " << i << ' ' << i * 0.25 << '\n';
    pwn << p << " 1 0 0\n";
    off << p << '\n';
    coff << p << ' ' << (i * 20) % 256 << " 10 20 255\n";
    cnoff << p << " 0 1 0 0.5 0.25 1\n";
  }
  off << "3 0 1 2\n3 1 2 3\n";
  coff << "3 0 1 2\n";
  seeds.push_back({"plain", "xyz", xyz.str()});
  seeds.push_back({"extra", "xyz", extra.str()});
  seeds.push_back({"normals", "pwn", pwn.str()});
  seeds.push_back({"mesh", "off", off.str()});
  seeds.push_back({"colours", "off", coff.str()});
  seeds.push_back({"normals_colours", "off", cnoff.str()});
  return seeds;
}

// ---------------------------------------------------------------- mutations
struct Span
{
  std::size_t begin, end;
};

// Runs of characters of `set` in s[0, limit).
std::vector<Span> runs(const std::string& s, const char* set, std::size_t limit)
{
  std::vector<Span> r;
  limit = std::min(limit, s.size());
  for(std::size_t i = 0; i < limit;)
  {
    if(std::strchr(set, s[i]) && s[i] != '\0')
    {
      std::size_t j = i;
      while(j < limit && s[j] != '\0' && std::strchr(set, s[j]))
        ++j;
      r.push_back({i, j});
      i = j;
    }
    else
      ++i;
  }
  return r;
}

std::size_t header_end(const std::string& s)
{
  const std::size_t e = s.find("end_header\n");
  if(e != std::string::npos)
    return e + 11;
  // OFF: the signature and the counts; XYZ: everything.
  return s.compare(0, 3, "OFF") == 0 || s.find("OFF") < 4 ? std::min(s.size(), s.find('\n', s.find('\n') + 1) + 1)
                                                           : s.size();
}

void replace_span(std::string& s, Span sp, const std::string& with) { s.replace(sp.begin, sp.end - sp.begin, with); }

std::vector<std::size_t> line_starts(const std::string& s)
{
  std::vector<std::size_t> starts{0};
  for(std::size_t i = 0; i + 1 < s.size(); ++i)
    if(s[i] == '\n')
      starts.push_back(i + 1);
  return starts;
}

const std::vector<std::string> huge_counts = {"1000000000000", "2147483648", "2147483647", "4294967296", "4294967295",
                                              "-1", "0", "99999999999999999999", "18446744073709551615",
                                              "-2147483648", "1e12", "3.5", "1", "0x10", "+5", "007"};
const std::vector<std::string> ply_types = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                            "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32",
                                            "float64", "int64", "uint64", "string", "list uchar int",
                                            "list int float", "list uint double", "list float int", "list", ""};
const std::vector<std::string> bad_numbers = {"nan", "-nan", "inf", "-inf", "NaN", "Infinity", "1e999", "-1e999",
                                              "0x1p3", "1e-400", "+", "-", ".", "1,5", "1e", "--1", "0.5.5", "\t"};
const std::vector<std::string> header_lines = {
  "property list uint int junk\n", "property list int uchar junk\n", "property float x\n", "property double nx\n",
  "property int point\n", "property float normal\n", "element vertex 4294967296\n", "element vertex -1\n",
  "element face 1000000000000\n", "element empty 1000000000000\n", "comment\n", "\n", "format ascii 1.0\n",
  "end_header\n", "property list uchar float x\n", "obj_info x\n", "property uchar red\n"};

std::string mutate_once(std::string s, Random& r)
{
  if(s.empty())
    return s;
  const std::size_t head = header_end(s);
  switch(r.below(17))
  {
    case 0:   // truncation
      s.resize(r.below(s.size()));
      break;
    case 1:   // random bytes
      for(std::size_t k = 1 + r.below(8); k > 0; --k)
        s[r.below(s.size())] = char(r.below(256));
      break;
    case 2:   // bit flips
      for(std::size_t k = 1 + r.below(4); k > 0; --k)
        s[r.below(s.size())] ^= char(1u << r.below(8));
      break;
    case 3:   // a count of the header (or any number of a text file)
    {
      const std::vector<Span> numbers = runs(s, "0123456789", head);
      if(!numbers.empty())
        replace_span(s, r.pick(numbers), r.pick(huge_counts));
      break;
    }
    case 4:   // a property type
    {
      std::vector<Span> types;
      for(std::size_t p = s.find("property "); p != std::string::npos && p < head; p = s.find("property ", p + 1))
      {
        const std::size_t b = p + 9, e = s.find(' ', b);
        if(e != std::string::npos && e < head)
          types.push_back({b, e});
      }
      if(!types.empty())
        replace_span(s, r.pick(types), r.pick(ply_types));
      break;
    }
    case 5:   // a header line inserted somewhere in the header
    {
      const std::vector<std::size_t> starts = line_starts(s.substr(0, head));
      s.insert(r.pick(starts), r.pick(header_lines));
      break;
    }
    case 6:   // a number spelled as something that is not a finite number
    {
      const std::vector<Span> numbers = runs(s, "0123456789.-e", s.size());
      if(!numbers.empty())
        replace_span(s, r.pick(numbers), r.pick(bad_numbers));
      break;
    }
    case 7:   // CRLF line ends
    {
      std::string t;
      for(char c : s)
        t += c == '\n' ? std::string("\r\n") : std::string(1, c);
      s = t;
      break;
    }
    case 8:   // byte order mark
      s.insert(0, "\xEF\xBB\xBF");
      break;
    case 9:   // a very long line
    {
      const char* fills[] = {"1 ", "x", " ", "9", "0.5 "};
      const std::string fill = fills[r.below(5)];
      std::string line;
      for(std::size_t k = 0; k < 150000 / fill.size(); ++k)
        line += fill;
      s.insert(r.pick(line_starts(s)), line + (r.below(2) ? "\n" : ""));
      break;
    }
    case 10:  // a line removed
    {
      const std::vector<std::size_t> starts = line_starts(s);
      const std::size_t b = r.pick(starts), e = s.find('\n', b);
      s.erase(b, e == std::string::npos ? std::string::npos : e + 1 - b);
      break;
    }
    case 11:  // a line repeated
    {
      const std::vector<std::size_t> starts = line_starts(s);
      const std::size_t b = r.pick(starts), e = s.find('\n', b);
      const std::string line = s.substr(b, e == std::string::npos ? std::string::npos : e + 1 - b);
      for(std::size_t k = 1 + r.below(3); k > 0; --k)
        s.insert(b, line);
      break;
    }
    case 12:  // bytes inserted
    {
      std::string junk;
      for(std::size_t k = 1 + r.below(16); k > 0; --k)
        junk += char(r.below(256));
      s.insert(r.below(s.size() + 1), junk);
      break;
    }
    case 13:  // two lines swapped
    {
      std::vector<std::string> lines;
      std::istringstream in(s);
      std::string l;
      while(std::getline(in, l))
        lines.push_back(l);
      if(lines.size() >= 2)
        std::swap(lines[r.below(lines.size())], lines[r.below(lines.size())]);
      s.clear();
      for(const std::string& x : lines)
        s += x + "\n";
      break;
    }
    case 14:  // the data of a binary file set to huge values (list lengths, counts)
    {
      if(head < s.size())
      {
        const std::size_t at = head + r.below(s.size() - head);
        const char* patterns[] = {"\xff\xff\xff\x7f", "\x7f\xff\xff\xff", "\xff\xff\xff\xff", "\x00\x00\x00\x80"};
        s.replace(at, std::min<std::size_t>(4, s.size() - at), patterns[r.below(4)], 4);
      }
      break;
    }
    case 15:  // a tab or carriage return in place of a space
    {
      const std::vector<Span> spaces = runs(s, " ", s.size());
      if(!spaces.empty())
        replace_span(s, r.pick(spaces), r.below(2) ? "\t" : "\r");
      break;
    }
    default:  // garbage appended
      for(std::size_t k = 1 + r.below(64); k > 0; --k)
        s += char(r.below(256));
      break;
  }
  return s;
}

std::string mutate(const std::string& seed, Random& r)
{
  std::string s = mutate_once(seed, r);
  // A third of the files get two or three mutations.
  for(std::size_t extra = r.below(3) == 0 ? 1 + r.below(2) : 0; extra > 0; --extra)
    s = mutate_once(s, r);
  return s;
}

// ---------------------------------------------------------------- reading in a child
[[noreturn]] void read_in_child(const std::string& path)
{
  try
  {
    IO::Point_set points;
    IO::read_point_set_file(path, points);
    for(IO::Point_set::Index i : points)
    {
      const IO::Point_3& p = points.point(i);
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        std::_Exit(child_non_finite);
    }
    std::fflush(nullptr);
    std::_Exit(child_valid);
  }
  catch(const IO::Io_error& e)
  {
    const std::string m = e.what();
    std::_Exit(m.empty() || m.find('\n') != std::string::npos ? child_bad_message : child_clean_error);
  }
  catch(const std::bad_alloc&)
  {
    std::_Exit(child_out_of_memory);
  }
  catch(...)
  {
    std::_Exit(child_other_exception);
  }
}

std::uint64_t virtual_memory_bytes()
{
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

struct Outcome
{
  std::string kind;   // valid, clean, crash, hang, noisy, out of memory, ...
  long peak_kb = 0;
};

Outcome run_child(const std::string& path, const std::string& output_path, unsigned time_limit, std::uint64_t memory_limit)
{
  const pid_t pid = ::fork();
  if(pid < 0)
  {
    std::perror("fork");
    std::exit(2);
  }
  if(pid == 0)
  {
    const int fd = ::open(output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if(fd >= 0)
    {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    if(memory_limit > 0)
    {
      rlimit limit{rlim_t(memory_limit), rlim_t(memory_limit)};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    ::alarm(time_limit);
    read_in_child(path);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Outcome o;
  o.peak_kb = usage.ru_maxrss;
  struct stat st;
  const bool printed = ::stat(output_path.c_str(), &st) == 0 && st.st_size > 0;
  if(WIFSIGNALED(status))
    o.kind = WTERMSIG(status) == SIGALRM ? "hang" : "crash (signal " + std::to_string(WTERMSIG(status)) + ")";
  else if(printed)
    o.kind = "printed to stdout or stderr";
  else
    switch(WEXITSTATUS(status))
    {
      case child_valid: o.kind = "valid"; break;
      case child_clean_error: o.kind = "clean"; break;
      case child_bad_message: o.kind = "error without a one-line message"; break;
      case child_out_of_memory: o.kind = "out of memory under the limit"; break;
      case child_other_exception: o.kind = "exception other than Io_error"; break;
      case child_non_finite: o.kind = "non-finite coordinates read"; break;
      default: o.kind = "exit code " + std::to_string(WEXITSTATUS(status)); break;
    }
  return o;
}

int read_one(const std::string& path)
{
  try
  {
    IO::Point_set points;
    IO::read_point_set_file(path, points);
    std::cout << "ok " << points.size() << " points" << std::endl;
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cout << "error: " << e.what() << std::endl;
    return 1;
  }
}

} // namespace

int main(int argc, char** argv)
{
  if(argc == 3 && std::string(argv[1]) == "--read")
    return read_one(argv[2]);
  if(argc < 2)
  {
    std::cerr << "usage: reader_mutation_test WORKDIR [--mutants N] [--seed S] [--time-limit SECONDS] "
                 "[--memory-limit-mb MB] [--report FILE]\n       reader_mutation_test --read FILE" << std::endl;
    return 2;
  }
  const std::string dir = argv[1];
  std::size_t mutants = 400;
  std::uint64_t seed = 20261215;
  unsigned time_limit = 5;
  std::uint64_t memory_limit_mb = 64;
  std::string report;
  for(int i = 2; i + 1 < argc; i += 2)
  {
    const std::string o = argv[i], v = argv[i + 1];
    if(o == "--mutants") mutants = std::stoul(v);
    else if(o == "--seed") seed = std::stoull(v);
    else if(o == "--time-limit") time_limit = unsigned(std::stoul(v));
    else if(o == "--memory-limit-mb") memory_limit_mb = std::stoull(v);
    else if(o == "--report") report = v;
    else
    {
      std::cerr << "unknown option " << o << std::endl;
      return 2;
    }
  }
  ::mkdir(dir.c_str(), 0755);
#ifdef NONLOCAL_UNDER_ASAN
  // AddressSanitizer reserves terabytes of address space: no RLIMIT_AS. Its allocator refuses
  // allocations above its own maximum and reports them, which fails the file all the same.
  const std::uint64_t memory_limit = 0;
  time_limit *= 4;
#else
  const std::uint64_t memory_limit = memory_limit_mb > 0 ? virtual_memory_bytes() + (memory_limit_mb << 20) : 0;
#endif

  const std::vector<Seed> seeds = make_seeds();
  std::size_t tried = 0, valid = 0, clean = 0, crashes = 0, hangs = 0, other = 0;
  long worst_kb = 0, seed_worst_kb = 0;
  std::string worst_file;
  std::vector<std::string> failures;
  std::set<std::string> kept;
  // Files are named relative to WORKDIR in the report.
  auto record = [&](const std::string& path, Outcome o, bool is_seed) {
    const std::string file = path.substr(dir.size() + 1);
    if(is_seed)
    {
      seed_worst_kb = std::max(seed_worst_kb, o.peak_kb);
      if(o.kind != "valid")
        failures.push_back(file + ": seed file not read (" + o.kind + ")");
      return;
    }
    ++tried;
    // Under AddressSanitizer there is no address-space limit: the peak shows what was allocated.
    if((o.kind == "valid" || o.kind == "clean") && o.peak_kb > seed_worst_kb + long(memory_limit_mb << 10))
      o.kind = "used " + std::to_string(o.peak_kb >> 10) + " MB";
    if(o.peak_kb > worst_kb)
    {
      worst_kb = o.peak_kb;
      worst_file = file;
    }
    if(o.kind == "valid") ++valid;
    else if(o.kind == "clean") ++clean;
    else
    {
      if(o.kind == "hang") ++hangs;
      else if(o.kind.compare(0, 5, "crash") == 0) ++crashes;
      else ++other;
      failures.push_back(file + ": " + o.kind);
    }
  };
  const std::string output = dir + "/child_output.txt";
  for(const Seed& s : seeds)
  {
    const std::string file = dir + "/seed_" + s.name + "." + s.extension;
    std::ofstream(file, std::ios::binary) << s.content;
    record(file, run_child(file, output, time_limit, memory_limit), true);
  }
  for(std::size_t i = 0; i < mutants; ++i)
  {
    const Seed& s = seeds[i % seeds.size()];
    Random r{seed ^ (0x2545F4914F6CDD1Dull * (i + 1))};
    const std::string file = dir + "/mutant_" + std::to_string(i) + "_" + s.name + "." + s.extension;
    std::ofstream(file, std::ios::binary) << mutate(s.content, r);
    const std::size_t failures_before = failures.size();
    const std::string worst_before = worst_file;
    record(file, run_child(file, output, time_limit, memory_limit), false);
    // Failing files and the one that took the most memory are kept for `--read`.
    if(worst_file != worst_before && !worst_before.empty() && !kept.count(worst_before))
      std::remove((dir + "/" + worst_before).c_str());
    if(failures.size() != failures_before)
      kept.insert(file.substr(dir.size() + 1));
    else if(dir + "/" + worst_file != file)
      std::remove(file.c_str());
  }

  std::ostringstream summary;
  summary << "files tried " << tried << ", clean errors " << clean << ", valid reads " << valid << ", crashes "
          << crashes << ", hangs " << hangs << ", other failures " << other << "\n"
          << "peak memory: worst mutant " << worst_kb << " KB (" << worst_file << "), worst seed " << seed_worst_kb
          << " KB\n"
          << "seed " << seed << ", " << seeds.size() << " seed files, time limit " << time_limit << " s, memory limit "
          << (memory_limit ? std::to_string(memory_limit_mb) + " MB above the parent's address space" : std::string("none"))
          << "\n";
  std::cout << summary.str();
  for(const std::string& f : failures)
    std::cout << "FAIL " << f << "\n";
  if(!report.empty())
  {
    std::ofstream r(report);
    r << summary.str();
    for(const std::string& f : failures)
      r << "FAIL " << f << "\n";
  }
  return failures.empty() ? 0 : 1;
}
