// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Repeated timing: one warm-up pass, then timed passes, the median reported. Shared by every method of the
// report so that all of them are timed the same way.
#ifndef STAIRCAST_APPS_REPORT_TIMING_H
#define STAIRCAST_APPS_REPORT_TIMING_H

#include <staircast/kernel/internal/Stopwatch.h>

#include <algorithm>
#include <vector>

namespace staircast_app {

struct Pass_timing {
  double median_seconds = 0;
  int passes = 0;
};

using staircast::internal::Stopwatch;

// The median of timings (the upper middle one of an even count). Precondition: t is not empty.
inline double median_of(std::vector<double> t)
{
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

template <class F>
double time_once(F f)
{
  const Stopwatch clock;
  f();
  return clock.seconds();
}

// `first` runs once (the warm-up, which may also record answers); `pass` runs `reps` more times unless the
// warm-up took longer than `budget` seconds, in which case the warm-up is the measurement.
template <class First, class Pass>
Pass_timing time_passes(int reps, double budget, First first, Pass pass)
{
  const double warm = time_once(first);
  if (warm > budget || reps <= 0) return {warm, 1};
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) t.push_back(time_once(pass));
  return {median_of(t), reps};
}


}  // namespace staircast_app

#endif
