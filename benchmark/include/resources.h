// Wall time and peak resident memory for benchmark programs (never used by tests).
#ifndef NONLOCAL_BENCHMARK_RESOURCES_H
#define NONLOCAL_BENCHMARK_RESOURCES_H

#include <sys/resource.h>
#include <malloc.h>

#include <chrono>
#include <fstream>
#include <string>

namespace nonlocal_benchmark {

class Timer
{
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
public:
  double seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }
};

// Peak RSS of the whole process so far, in MiB (getrusage; Linux reports KiB).
inline double process_peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

// Resets the kernel's high-water mark (Linux >= 4.0, /proc/self/clear_refs "5") so that
// several methods run in one process get their own peak. Returns false if not supported.
inline bool reset_peak_rss()
{
  malloc_trim(0); // give back what the previous method freed, so it does not hide in the baseline
  std::ofstream f("/proc/self/clear_refs");
  if(!f)
    return false;
  f << "5";
  f.close();
  return bool(f);
}

// A "Vm...:" line of /proc/self/status in MiB, or -1 if absent.
inline double status_mb(const std::string& field)
{
  std::ifstream f("/proc/self/status");
  std::string key;
  while(f >> key)
  {
    if(key == field)
    {
      double kb = 0;
      f >> kb;
      return kb / 1024.;
    }
    std::getline(f, key);
  }
  return -1.;
}

// Resident memory now, in MiB (0 if unavailable).
inline double current_rss_mb()
{
  const double mb = status_mb("VmRSS:");
  return mb < 0 ? 0. : mb;
}

// VmHWM (peak since the last reset) in MiB, or getrusage's process peak if unavailable.
inline double peak_rss_mb()
{
  const double mb = status_mb("VmHWM:");
  return mb < 0 ? process_peak_rss_mb() : mb;
}

} // namespace nonlocal_benchmark

#endif
