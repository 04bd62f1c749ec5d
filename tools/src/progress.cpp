// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#include <nonlocal_smooth_tool/progress.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <unistd.h>

namespace nonlocal_smooth_tool {

Progress_reporter::Progress_reporter(std::ostream& os, bool enabled, bool terminal)
  : m_os(os), m_enabled(enabled), m_terminal(terminal)
{}

Progress_reporter::~Progress_reporter()
{
  abandon();
}

void Progress_reporter::abandon()
{
  std::lock_guard<std::mutex> lock(m_mutex);
  if(!m_active)
    return;
  m_active = false;
  if(m_enabled && m_terminal)
    m_os << "\r\033[K" << std::flush;
}

bool Progress_reporter::is_terminal(int fd) { return ::isatty(fd) == 1; }

void Progress_reporter::begin(const std::string& stage)
{
  std::lock_guard<std::mutex> lock(m_mutex);
  m_stage = stage;
  m_last_percent = -1;
  m_active = true;
  m_start = std::chrono::steady_clock::now();
  if(!m_enabled)
    return;
  if(m_terminal)
  {
    draw(0);
    m_last_percent = 0;
  }
}

void Progress_reporter::update(double fraction)
{
  std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
  if(!lock.owns_lock() || !m_enabled || !m_active || !std::isfinite(fraction))
    return;
  const int percent = static_cast<int>(std::floor(100 * std::clamp(fraction, 0., 1.)));
  if(m_terminal)
  {
    if(percent != m_last_percent)
      draw(percent);
  }
  else if(percent / 10 > m_last_percent / 10 && percent > 0 && percent < 100)
  {
    m_os << m_stage << ' ' << percent / 10 * 10 << '%' << std::endl;
  }
  m_last_percent = std::max(m_last_percent, percent);
}

void Progress_reporter::draw(int percent)
{
  constexpr int width = 30;
  const int filled = percent * width / 100;
  std::ostringstream line;
  line << '\r' << std::left << std::setw(10) << m_stage << " ["
       << std::string(filled, '#') << std::string(width - filled, '.') << "] "
       << std::right << std::setw(3) << percent << "%\033[K";
  m_os << line.str() << std::flush;
}

void Progress_reporter::end(bool ok)
{
  std::lock_guard<std::mutex> lock(m_mutex);
  if(!m_active)
    return;
  m_active = false;
  if(!m_enabled)
    return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << seconds << " s";
  if(m_terminal)
  {
    if(ok)
      draw(100);
    m_os << (ok ? "  " : "  interrupted ") << s.str() << std::endl;
  }
  else if(m_last_percent >= 0)
    m_os << m_stage << (ok ? " done, " : " interrupted, ") << s.str() << std::endl;
}

} // namespace nonlocal_smooth_tool
