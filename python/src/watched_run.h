// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Runs the filter on a worker thread while the calling Python thread waits without the GIL and,
// every poll interval, takes the GIL to check for signals (Ctrl-C) and to call the progress
// callable. The library's own callback, called from the worker (Sequential_tag) or from CGAL's
// progress thread (Parallel_tag), only stores the advancement and reads the stop flag: it never
// touches Python, so it costs nothing, and signals are checked on the thread Python requires
// (PyErr_CheckSignals does nothing on other threads).

#ifndef CGAL_NONLOCAL_SMOOTHING_PYTHON_WATCHED_RUN_H
#define CGAL_NONLOCAL_SMOOTHING_PYTHON_WATCHED_RUN_H

#include <CGAL/Nonlocal_smoothing/statistics.h>

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace CGAL {
namespace Nonlocal_smoothing {
namespace python {

// The progress callable returned a false value: the run stopped, nothing is returned.
struct Cancelled : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

constexpr std::chrono::milliseconds poll_interval(50);

// `work(callback)` returns the Statistics of the library's call made with `callback`.
// Rethrows what the work threw; raises the Python exception of a signal handler (KeyboardInterrupt)
// or of the progress callable, or Cancelled if the callable returned a false value other than None.
template <typename Work>
Statistics watched_run(const Work& work, const pybind11::object& progress)
{
  namespace py = pybind11;
  std::atomic<double> advancement{0.};
  std::atomic<bool> stop{false};
  const std::function<bool(double)> callback = [&](double a) {
    // With Parallel_tag this runs on CGAL's progress thread, which the library itself paces (a
    // few milliseconds between calls), so that it does not take a core from the workers.
    advancement.store(a, std::memory_order_relaxed);
    return !stop.load(std::memory_order_relaxed);
  };

  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  Statistics stats;
  std::exception_ptr work_error;
  std::optional<py::error_already_set> python_error;
  bool cancelled = false;

  // Called with the GIL: false once the run must stop.
  auto poll = [&](double& reported) {
    if(PyErr_CheckSignals() != 0)
    {
      python_error.emplace();
      return false;
    }
    const double a = advancement.load(std::memory_order_relaxed);
    if(progress.is_none() || a == reported)
      return true;
    reported = a;
    try
    {
      const py::object answer = progress(a);
      if(!answer.is_none() && !py::bool_(answer))
      {
        cancelled = true;
        return false;
      }
    }
    catch(py::error_already_set& e)
    {
      python_error.emplace(std::move(e));
      return false;
    }
    return true;
  };

  {
    py::gil_scoped_release no_gil;
    std::thread worker([&] {
      try
      {
        stats = work(callback);
      }
      catch(...)
      {
        work_error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    double reported = -1.;
    std::unique_lock<std::mutex> lock(mutex);
    while(!finished.wait_for(lock, poll_interval, [&] { return done; }))
    {
      if(stop)
        continue; // wait for the worker to notice
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if(!poll(reported))
          stop = true;
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }

  if(python_error)
    throw *python_error;
  if(work_error)
    std::rethrow_exception(work_error);
  if(cancelled)
    throw Cancelled("smooth: cancelled by the progress callable; no point was changed");
  return stats;
}

} // namespace python
} // namespace Nonlocal_smoothing
} // namespace CGAL

#endif // CGAL_NONLOCAL_SMOOTHING_PYTHON_WATCHED_RUN_H
