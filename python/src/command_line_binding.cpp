// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The nonlocal_smooth tool's command line (nonlocal_command_line,
// nonlocal_smooth_tool/command_line.h) in the Python module: the same parser, checks, files,
// messages and exit codes, with Python's streams, a progress display written in Python (the
// package's tqdm bar) and Python's Ctrl-C. The run goes on a worker thread; the calling thread
// waits without the GIL and takes it every 50 ms to check for signals, which Python delivers on the
// main thread only.

#include "command_line_binding.h"
#include "watched_run.h"

#include <nonlocal_smooth_tool/command_line.h>

#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {
namespace {

namespace T = nonlocal_smooth_tool;

// Writes to sys.stdout or sys.stderr (looked up at each write, as print() does) on every flush,
// so that the lines keep their order with what Python itself writes there.
class Python_stream_buffer : public std::streambuf
{
public:
  explicit Python_stream_buffer(const char* name) : m_name(name) {}
  ~Python_stream_buffer() override { sync(); }

protected:
  int_type overflow(int_type c) override
  {
    if(c != traits_type::eof())
      m_pending.push_back(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override
  {
    m_pending.append(s, std::size_t(n));
    return n;
  }
  int sync() override
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    if(m_pending.empty())
      return 0;
    py::gil_scoped_acquire gil;
    try
    {
      const py::object stream = py::module_::import("sys").attr(m_name);
      if(!stream.is_none())
      {
        const py::object text = py::reinterpret_steal<py::object>(
          PyUnicode_DecodeUTF8(m_pending.data(), Py_ssize_t(m_pending.size()), "replace"));
        if(!text)
          throw py::error_already_set();
        stream.attr("write")(text);
        stream.attr("flush")();
      }
    }
    catch(py::error_already_set& e)
    {
      e.discard_as_unraisable(m_name);
    }
    m_pending.clear();
    return 0;
  }

private:
  const char* m_name;
  std::string m_pending;
  std::mutex m_mutex;
};

// A progress display written in Python: an object with begin(stage), update(fraction), end(ok) and
// abandon(). Updates reach it when the percentage changes, so that the filter's frequent callbacks
// take the GIL at most a hundred times a stage.
class Python_progress : public T::Progress_display
{
public:
  explicit Python_progress(py::object display) : m_display(std::move(display)) {}
  ~Python_progress() override
  {
    py::gil_scoped_acquire gil;
    m_display = py::object();
  }

  void begin(const std::string& stage) override
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_percent = -1;
    call("begin", stage);
  }
  void update(double fraction) override
  {
    std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
    if(!lock.owns_lock() || !std::isfinite(fraction))
      return;
    const int percent = int(std::floor(100 * std::min(std::max(fraction, 0.), 1.)));
    if(percent <= m_percent)
      return;
    m_percent = percent;
    call("update", fraction);
  }
  void end(bool ok) override
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    call("end", ok);
  }
  void abandon() override
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    call("abandon");
  }

private:
  // C++ arguments, made Python objects here, with the GIL.
  template <typename... Args>
  void call(const char* method, const Args&... args)
  {
    py::gil_scoped_acquire gil;
    try
    {
      m_display.attr(method)(args...);
    }
    catch(py::error_already_set& e)
    {
      // A broken display must not cost the user the run.
      e.discard_as_unraisable(method);
    }
  }

  py::object m_display;
  std::mutex m_mutex;
  int m_percent = -1;
};

int run_command_line(const std::vector<std::string>& args, const std::string& name, const std::string& usage_name,
                     const py::object& progress, bool stderr_is_terminal)
{
  Python_stream_buffer out_buffer("stdout"), err_buffer("stderr");
  std::ostream out(&out_buffer), err(&err_buffer);
  std::atomic<bool> interrupted{false};

  T::Front_end f;
  f.name = name;
  f.usage_name = usage_name;
  f.out = &out;
  f.err = &err;
  f.interrupt_requested = [&interrupted] { return interrupted.load(); };
  f.make_progress = [&](bool enabled) -> std::unique_ptr<T::Progress_display> {
    if(enabled && !progress.is_none())
    {
      py::gil_scoped_acquire gil;
      return std::make_unique<Python_progress>(progress);
    }
    return std::make_unique<T::Progress_reporter>(err, enabled, stderr_is_terminal);
  };

  int code = 0;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  {
    py::gil_scoped_release no_gil;
    std::thread worker([&] {
      code = T::run_command_line(args, f);
      out.flush();
      err.flush();
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while(!finished.wait_for(lock, poll_interval, [&] { return done; }))
    {
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        // Ctrl-C: the run stops as the tool's does, with its message and exit code; a second one
        // changes nothing, the run is already stopping.
        if(PyErr_CheckSignals() != 0)
        {
          if(PyErr_ExceptionMatches(PyExc_KeyboardInterrupt))
          {
            PyErr_Clear();
            interrupted = true;
          }
          else
          {
            PyErr_WriteUnraisable(nullptr);
            interrupted = true;
          }
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  return code;
}

} // namespace

void bind_command_line(py::module_& m)
{
  m.def("_run_command_line", &run_command_line, py::arg("args"), py::arg("name"), py::arg("usage_name"),
        py::arg("progress"), py::arg("stderr_is_terminal"),
        "Runs the nonlocal_smooth tool's command line `args` (without the program) and returns its exit "
        "code; `progress`: None (the tool's own display on sys.stderr) or an object with begin(stage), "
        "update(fraction), end(ok) and abandon().");
}

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL
