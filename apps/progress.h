// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// One status line on a terminal, rewritten in place (stderr, only when it is a terminal), at most four times
// a second; cleared before anything else is printed and when it goes out of scope (also when an error
// unwinds past it, so that the error line stands alone).
#ifndef STAIRCAST_APPS_PROGRESS_H
#define STAIRCAST_APPS_PROGRESS_H

#include <staircast/kernel/internal/Stopwatch.h>

#include <cstdio>
#include <string>

#include <unistd.h>

namespace staircast_app {

class Progress_line {
 public:
  Progress_line() : enabled_(::isatty(STDERR_FILENO) == 1) {}
  Progress_line(const Progress_line&) = delete;
  Progress_line& operator=(const Progress_line&) = delete;
  ~Progress_line() { clear(); }

  bool enabled() const { return enabled_; }
  // Shows `what` (with the seconds since the line was made), unless the last one was shown less than a
  // quarter of a second ago; `now` shows it in any case.
  void show(const std::string& what, bool now = false)
  {
    if (!enabled_) return;
    const double t = clock_.seconds();
    if (!now && shown_ && t - last_ < 0.25) return;
    std::fprintf(stderr, "\r\033[K[%.0f s] %s", t, what.c_str());
    std::fflush(stderr);
    last_ = t;
    shown_ = true;
  }
  void clear()
  {
    if (!shown_) return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    shown_ = false;
  }
  // "45%" of `done` out of `total` (nothing when the total is unknown).
  static std::string percent(std::size_t done, std::size_t total)
  {
    return total == 0 ? std::string() : " " + std::to_string(static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total))) + "%";
  }

 private:
  bool enabled_;
  bool shown_ = false;
  double last_ = 0;
  staircast::internal::Stopwatch clock_;
};

}  // namespace staircast_app

#endif
