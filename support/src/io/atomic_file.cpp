// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <CGAL/Nonlocal_smoothing/support/io/atomic_file.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace support {
namespace io {
namespace {

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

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

// The temporary file next to `path`, removed (and its record cleared) unless renamed onto `path`.
class Temporary_file
{
public:
  Temporary_file(const std::string& path, Temporary_file_registry* registry) : m_path(path), m_registry(registry)
  {
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    if(base.empty())
      throw Io_error("cannot write " + in_quotes(path) + ": not a file name");
    const std::string pattern = dir + "/." + base + ".nonlocal-tmp-XXXXXX";
    if(pattern.size() > Temporary_file_registry::max_path_length)
      throw Io_error("cannot write " + in_quotes(path) + ": path too long");
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = ::mkstemp(buffer.data());
    if(fd < 0)
      throw Io_error("cannot write " + in_quotes(path) + ": " + std::strerror(errno));
    m_temp = buffer.data();
    if(m_registry)
      m_registry->record(m_temp);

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
  }
  ~Temporary_file() { remove(); }
  Temporary_file(const Temporary_file&) = delete;
  Temporary_file& operator=(const Temporary_file&) = delete;

  const std::string& path() const { return m_temp; }

  [[noreturn]] void fail(const std::string& why)
  {
    remove();
    throw Io_error("cannot write " + in_quotes(m_path) + ": " + why);
  }

  void remove()
  {
    if(m_temp.empty())
      return;
    if(m_registry)
      m_registry->clear();
    ::unlink(m_temp.c_str());
    m_temp.clear();
  }

  void rename_onto_path()
  {
    if(m_registry)
      m_registry->clear();
    if(::rename(m_temp.c_str(), m_path.c_str()) != 0)
      fail(std::strerror(errno));
    m_temp.clear();
  }

private:
  std::string m_path;
  std::string m_temp;
  Temporary_file_registry* m_registry;
};

} // namespace

bool Temporary_file_registry::record(const std::string& path) noexcept
{
  m_recorded.store(false);
  if(path.size() > max_path_length)
    return false;
  std::memcpy(m_path, path.c_str(), path.size() + 1);
  m_recorded.store(true);
  return true;
}

void write_file_atomically(const std::string& link_path, const std::function<bool(std::ostream&)>& write,
                           const std::function<bool()>& cancelled, Temporary_file_registry* registry)
{
  // Renaming onto a symbolic link would replace the link: write the file it points to instead.
  const std::string path = link_target(link_path);
  Temporary_file temp(path, registry);
  {
    std::ofstream os(temp.path(), std::ios::binary | std::ios::trunc);
    if(!os)
      temp.fail(std::strerror(errno));
    if(!write(os))
      temp.fail("write error");
    os.close();
    if(!os)
      temp.fail("write error");
  }
  const int sync_fd = ::open(temp.path().c_str(), O_RDONLY);
  if(sync_fd < 0 || ::fsync(sync_fd) != 0)
  {
    const std::string why = std::strerror(errno);
    if(sync_fd >= 0)
      ::close(sync_fd);
    temp.fail(why);
  }
  ::close(sync_fd);
  if(cancelled && cancelled())
  {
    temp.remove();
    throw Write_cancelled();
  }
  temp.rename_onto_path();
}

} // namespace io
} // namespace support
} // namespace Nonlocal_smoothing
} // namespace CGAL
