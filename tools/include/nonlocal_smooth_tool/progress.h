// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_NONLOCAL_SMOOTH_TOOL_PROGRESS_H
#define CGAL_NONLOCAL_SMOOTH_TOOL_PROGRESS_H

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace nonlocal_smooth_tool {

// What a run reports of its stages ("reading", "smoothing", "writing", "tiles"...) as they go:
// the tool's Progress_reporter, or a front end's own display (the Python package's progress bar).
class Progress_display
{
public:
  virtual ~Progress_display() = default;
  virtual void begin(const std::string& stage) = 0;
  // Thread-safe: called from the algorithm's threads.
  virtual void update(double fraction) = 0;
  // Ends the current stage; `ok` = false: interrupted.
  virtual void end(bool ok = true) = 0;
  // Ends the current stage without a word (an error message follows).
  virtual void abandon() = 0;
};

// Stage name and percentage on one stream. On a terminal one line is redrawn in place; otherwise
// (a log file, a pipe) a plain line is printed every 10%, so logs stay short and readable, and
// stages without percentages (reading, writing) print nothing: an error is then the only line.
class Progress_reporter : public Progress_display
{
public:
  Progress_reporter(std::ostream& os, bool enabled, bool terminal);
  ~Progress_reporter() override;

  void begin(const std::string& stage) override;
  // Thread-safe; a call that finds another one in progress is skipped (the next one redraws).
  void update(double fraction) override;
  // Ends the current stage line; `ok` = false leaves it as it was ("smoothing  42% interrupted").
  void end(bool ok = true) override;
  // Ends the current stage without a word (an error message follows); also done by the destructor.
  void abandon() override;

  static bool is_terminal(int fd);

private:
  void draw(int percent);

  std::ostream& m_os;
  bool m_enabled;
  bool m_terminal;
  bool m_active = false;
  std::string m_stage;
  int m_last_percent = -1;
  std::chrono::steady_clock::time_point m_start;
  std::mutex m_mutex;
};

} // namespace nonlocal_smooth_tool

#endif // CGAL_NONLOCAL_SMOOTH_TOOL_PROGRESS_H
