// Small formatting helpers of the benchmark reports (markdown tables, CSV fields, the run's context).
#ifndef NONLOCAL_BENCHMARK_REPORT_FORMAT_H
#define NONLOCAL_BENCHMARK_REPORT_FORMAT_H

#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace nonlocal_benchmark {

inline std::string fixed(double v, int digits = 2)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

/// `level` (a fraction) as a percentage: 0.005 -> "0.5%".
inline std::string percent(double level)
{
  std::ostringstream s;
  s << level * 100 << "%";
  return s.str();
}

/// A CSV field in double quotes, inner quotes doubled.
inline std::string csv_field(const std::string& s)
{
  std::string q = "\"";
  for(char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// The 1, 5 and 15 minute load averages (timings are only comparable on a quiet machine).
inline std::string load_average()
{
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if(!(in >> one >> five >> fifteen))
    return "unknown";
  return one + " " + five + " " + fifteen;
}

inline std::string utc_now()
{
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

inline std::string command_line_of(int argc, char** argv)
{
  std::string s;
  for(int i = 0; i < argc; ++i)
    s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

} // namespace nonlocal_benchmark

#endif
