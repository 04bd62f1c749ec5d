// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_PROGRESS_H
#define CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_PROGRESS_H

#include <CGAL/license/Point_set_processing_3.h>

#include <CGAL/tags.h> // before Callback_wrapper.h, which uses the tags without including them
#include <CGAL/Point_set_processing_3/internal/Callback_wrapper.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Nonlocal_smoothing {
namespace internal {

// The user's callback around CGAL's `Callback_wrapper`, counted in units of work (one point of one
// stage), with a stop flag shared by the passes of a pipeline.
//
// The callback is held by value: `Callback_wrapper` keeps a reference to the `std::function` it is
// given, so that function must outlive it (a reference to a temporary obtained from a named
// parameter pack would dangle). The destructor stops and joins the progress thread of
// `Parallel_tag`, so that an exception thrown by the pipeline does not destroy a joinable thread.
// An exception thrown by the callback (on the progress thread of `Parallel_tag`, where it would
// end in `std::terminate`) stops the run like a `false` and is rethrown by `finish()`.
template <typename ConcurrencyTag>
class Progress
{
public:
  Progress(std::function<bool(double)> callback, std::size_t total_work)
    : m_callback(guarded(std::move(callback))), m_total(total_work), m_wrapper(m_callback, total_work)
  {}

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  ~Progress()
  {
    if(m_joined)
      return;
    // The sequential wrapper's `interrupted()` calls the callback; the others only flag the thread.
    if constexpr(!std::is_same<ConcurrencyTag, Sequential_tag>::value)
      m_wrapper.interrupted() = true; // ends the progress thread's loop
    m_wrapper.join();
  }

  // One unit of work done; false once the callback has asked to stop (then every later call too).
  bool advance()
  {
    if(m_stop.load(std::memory_order_relaxed))
      return false;
    if(m_wrapper.interrupted())
    {
      m_stop = true;
      return false;
    }
    ++m_wrapper.advancement();
    return true;
  }

  // Work that a pass skips (a reused search) still counts, so that the progress reaches 1.
  void skip(std::size_t work) { m_wrapper.advancement() += work; }

  bool stopped() const { return m_stop.load(std::memory_order_relaxed); }

  // Reports completion (the progress thread of `Parallel_tag` then reports 1 and ends) and joins;
  // rethrows what the callback threw, if it did.
  void finish()
  {
    if(!stopped())
      m_wrapper.advancement() = m_total;
    m_wrapper.join();
    m_joined = true;
    if(m_error)
      std::rethrow_exception(m_error);
  }

private:
  std::function<bool(double)> guarded(std::function<bool(double)> callback)
  {
    if(!callback)
      return callback;
    return [this, callback](double advancement) -> bool
    {
      try
      {
        if(!callback(advancement))
          return false;
        // CGAL's progress thread of `Parallel_tag` calls back every 10 microseconds: with as many
        // workers as cores it takes a good part of a core from them (runs 10-40% longer at 100k
        // points on 2 cores). A pause of a few milliseconds per call leaves the workers their
        // cores and still stops a run well within a stage.
        if constexpr(!std::is_same<ConcurrencyTag, Sequential_tag>::value)
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        return true;
      }
      catch(...)
      {
        std::lock_guard<std::mutex> lock(m_error_mutex);
        if(!m_error)
          m_error = std::current_exception();
        return false;
      }
    };
  }

  std::mutex m_error_mutex;
  std::exception_ptr m_error;
  const std::function<bool(double)> m_callback;
  const std::size_t m_total;
  Point_set_processing_3::internal::Callback_wrapper<ConcurrencyTag> m_wrapper;
  std::atomic<bool> m_stop{false};
  bool m_joined = false;
};

} // namespace internal
} // namespace Nonlocal_smoothing
} // namespace CGAL
/// \endcond

#endif // CGAL_NONLOCAL_SMOOTHING_INTERNAL_COMMON_PROGRESS_H
