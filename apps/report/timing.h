// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Repeated timing: one warm-up pass, then timed passes, the median reported. Shared by every method of the
// report so that all of them are timed the same way.
#ifndef STAIRCAST_APPS_REPORT_TIMING_H
#define STAIRCAST_APPS_REPORT_TIMING_H

#include <algorithm>
#include <chrono>
#include <vector>

namespace staircast_app {

struct Pass_timing {
  double median_seconds = 0;
  int passes = 0;
};

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The median of timings (the upper middle one of an even count). Precondition: t is not empty.
inline double median_of(std::vector<double> t)
{
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// `first` runs once (the warm-up, which may also record answers); `pass` runs `reps` more times unless the
// warm-up took longer than `budget` seconds, in which case the warm-up is the measurement.
template <class First, class Pass>
Pass_timing time_passes(int reps, double budget, First first, Pass pass)
{
  auto start = std::chrono::steady_clock::now();
  first();
  const double warm = seconds_since(start);
  if (warm > budget || reps <= 0) return {warm, 1};
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    start = std::chrono::steady_clock::now();
    pass();
    t.push_back(seconds_since(start));
  }
  return {median_of(t), reps};
}

template <class F>
double time_once(F f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return seconds_since(start);
}

}  // namespace staircast_app

#endif
